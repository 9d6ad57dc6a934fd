#pragma once
// CSV output: per-point snapshots of a PointCloud, and small in-memory tables for the run's logs
// (diagnostics.csv, front.csv). Comma separated, "\n" line ends, a header row, RFC 4180 quoting of
// any text holding a comma, a quote or a line break. Floating-point values are printed as the
// shortest text that reads back to the same double (fmt's "{}"); non-finite ones as nan, inf, -inf.
// Every file is written through AtomicFile.
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "wcmps/base/real.hpp"
#include "wcmps/output/point_cloud.hpp"

namespace wcmps::output {

/// Writes one row per point of `cloud` to `path`, after a header row. Columns: the fields named in
/// `columns_first`, in that order, with the positions (x, y[, z]) where the pseudo-name "position"
/// stands (or first of all when it is not named); then every other field in the cloud's order.
/// A vector field takes one column per component (its component_names, else name_0, name_1, ...);
/// an integer field with labels writes labels[value] (the number where the value has no label).
/// `columns_first` is a preferred order: a name that no field of this cloud has is skipped, a
/// repeated one keeps its first place. Throws std::invalid_argument for two columns of the same
/// name (e.g. a field named "x") or a malformed cloud; IoError when the file cannot be written.
void write_csv_snapshot(const std::filesystem::path& path, const PointCloud& cloud,
                        const std::vector<std::string>& columns_first);

/// One cell of a CsvTable.
using CsvValue = std::variant<Real, Index, std::string>;

/// A small table kept in memory and rewritten whole on each write() (one row per output interval).
class CsvTable {
 public:
  /// A table with these columns; `name` (e.g. "diagnostics") identifies it in error messages.
  /// Throws std::invalid_argument for no columns or a repeated column name.
  explicit CsvTable(std::vector<std::string> columns, std::string name = "csv table");

  /// Appends a row; throws std::invalid_argument naming the table if its length is not columns().size().
  void add_row(std::vector<CsvValue> row);

  /// Writes the header and every row to `path` atomically; throws IoError.
  void write(const std::filesystem::path& path) const;

  /// The column names.
  const std::vector<std::string>& columns() const { return columns_; }
  /// The rows added so far.
  const std::vector<std::vector<CsvValue>>& rows() const { return rows_; }
  /// The table's name, as used in error messages.
  const std::string& name() const { return name_; }

 private:
  std::vector<std::string> columns_;
  std::string name_;
  std::vector<std::vector<CsvValue>> rows_;
};

/// `text` as a CSV cell: unchanged, or quoted (inner quotes doubled) if it holds , " CR or LF.
std::string csv_quote(const std::string& text);

}  // namespace wcmps::output
