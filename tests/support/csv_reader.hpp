#pragma once
// A small CSV reader for the tests: the files wcmps writes (front.csv, deposit.csv, snapshots,
// diagnostics, sweep.csv) have a header row; a cell is quoted only where it holds a comma or a quote.
#include <doctest/doctest.h>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace wcmps::testing {

/// A simple CSV file: header and rows of cells.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  /// Index of a column; fails the test if absent.
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    FAIL("no column " << name);
    return 0;
  }
};

/// The cells of one line; a cell in double quotes may hold commas and doubled quotes (RFC 4180),
/// as sweep.csv's reasons and overrides do.
inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (quoted) {
      if (c == '"' && k + 1 < line.size() && line[k + 1] == '"') {
        cell += '"';
        ++k;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"' && cell.empty()) {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else {
      cell += c;
    }
  }
  if (!line.empty()) cells.push_back(cell);
  return cells;
}

inline Csv read_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in.good(), "cannot open " << path.string());
  Csv csv;
  std::string line;
  REQUIRE(std::getline(in, line));
  csv.header = split_csv_line(line);
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    csv.rows.push_back(split_csv_line(line));
    CHECK(csv.rows.back().size() == csv.header.size());
  }
  return csv;
}

}  // namespace wcmps::testing
