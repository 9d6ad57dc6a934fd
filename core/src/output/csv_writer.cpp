// CSV snapshot and table writers.
#include "wcmps/output/csv_writer.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <iterator>
#include <set>
#include <stdexcept>
#include <utility>

#include "wcmps/output/atomic_file.hpp"

namespace wcmps::output {
namespace {

// The text buffer is handed to the file whenever it grows past this many bytes.
constexpr std::size_t flush_bytes = std::size_t{1} << 20;

// One group of columns of a snapshot: the positions, or one field.
struct ColumnGroup {
  const PointField* field = nullptr;  // nullptr: the positions
};

std::int64_t integer_value(const PointField& field, std::size_t index) {
  switch (field.type) {
    case ScalarType::Int64: return static_cast<const std::int64_t*>(field.data)[index];
    case ScalarType::Int32: return static_cast<const std::int32_t*>(field.data)[index];
    case ScalarType::UInt8: return static_cast<const std::uint8_t*>(field.data)[index];
    case ScalarType::Float64: break;
  }
  return 0;
}

void append_field_value(std::string& out, const PointField& field, std::size_t index) {
  if (field.type == ScalarType::Float64) {
    fmt::format_to(std::back_inserter(out), "{}", static_cast<const double*>(field.data)[index]);
    return;
  }
  const std::int64_t value = integer_value(field, index);
  if (value >= 0 && static_cast<std::uint64_t>(value) < field.labels.size()) {
    out += csv_quote(field.labels[static_cast<std::size_t>(value)]);
  } else {
    fmt::format_to(std::back_inserter(out), "{}", value);
  }
}

void append_header(std::string& out, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ',';
    out += csv_quote(names[i]);
  }
  out += '\n';
}

void check_unique(const std::vector<std::string>& names, const std::string& what) {
  std::set<std::string> seen;
  for (const std::string& name : names) {
    if (!seen.insert(name).second)
      throw std::invalid_argument(fmt::format("{}: column '{}' appears twice", what, name));
  }
}

}  // namespace

std::string csv_quote(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  quoted += '"';
  return quoted;
}

void write_csv_snapshot(const std::filesystem::path& path, const PointCloud& cloud,
                        const std::vector<std::string>& columns_first) {
  check_point_cloud(cloud);
  const std::string what = fmt::format("CSV snapshot '{}'", path.string());

  // The column groups in order: columns_first, then the rest of the fields in cloud order.
  std::vector<ColumnGroup> groups;
  std::set<std::string> placed;               // the names in columns_first
  std::set<const PointField*> placed_fields;  // the fields they name
  bool position_placed = false;
  for (const std::string& name : columns_first) {
    if (!placed.insert(name).second) continue;  // a repeated name keeps its first place
    if (name == "position") {
      groups.push_back(ColumnGroup{nullptr});
      position_placed = true;
      continue;
    }
    const PointField* found = nullptr;
    for (const PointField& field : cloud.fields) {
      if (field.name == name) found = &field;
    }
    if (found == nullptr) continue;  // a preferred column this cloud does not have
    groups.push_back(ColumnGroup{found});
    placed_fields.insert(found);
  }
  if (!position_placed) groups.insert(groups.begin(), ColumnGroup{nullptr});
  for (const PointField& field : cloud.fields) {
    if (placed_fields.count(&field) == 0) groups.push_back(ColumnGroup{&field});
  }

  std::vector<std::string> names;
  for (const ColumnGroup& group : groups) {
    if (group.field == nullptr) {
      const char* axes[] = {"x", "y", "z"};
      for (int d = 0; d < cloud.dimension; ++d) names.emplace_back(axes[d]);
    } else if (!group.field->component_names.empty()) {
      names.insert(names.end(), group.field->component_names.begin(), group.field->component_names.end());
    } else if (group.field->components == 1) {
      names.push_back(group.field->name);
    } else {
      for (int c = 0; c < group.field->components; ++c) names.push_back(fmt::format("{}_{}", group.field->name, c));
    }
  }
  check_unique(names, what);

  AtomicFile file(path);
  std::string buffer;
  append_header(buffer, names);
  for (std::size_t point = 0; point < cloud.count; ++point) {
    bool first = true;
    for (const ColumnGroup& group : groups) {
      const int components = group.field == nullptr ? cloud.dimension : group.field->components;
      for (int c = 0; c < components; ++c) {
        if (!first) buffer += ',';
        first = false;
        const std::size_t index = point * static_cast<std::size_t>(components) + static_cast<std::size_t>(c);
        if (group.field == nullptr) {
          fmt::format_to(std::back_inserter(buffer), "{}", cloud.positions[index]);
        } else {
          append_field_value(buffer, *group.field, index);
        }
      }
    }
    buffer += '\n';
    if (buffer.size() >= flush_bytes) {
      file.write(buffer);
      buffer.clear();
    }
  }
  file.write(buffer);
  file.commit();
}

CsvTable::CsvTable(std::vector<std::string> columns, std::string name)
    : columns_(std::move(columns)), name_(std::move(name)) {
  if (columns_.empty()) throw std::invalid_argument(fmt::format("{}: a table needs at least one column", name_));
  check_unique(columns_, name_);
}

void CsvTable::add_row(std::vector<CsvValue> row) {
  if (row.size() != columns_.size()) {
    throw std::invalid_argument(
        fmt::format("{}: a row of {} values for {} columns", name_, row.size(), columns_.size()));
  }
  rows_.push_back(std::move(row));
}

void CsvTable::write(const std::filesystem::path& path) const {
  std::string text;
  append_header(text, columns_);
  for (const std::vector<CsvValue>& row : rows_) {
    for (std::size_t i = 0; i < row.size(); ++i) {
      if (i > 0) text += ',';
      if (const auto* real = std::get_if<Real>(&row[i])) {
        fmt::format_to(std::back_inserter(text), "{}", *real);
      } else if (const auto* integer = std::get_if<Index>(&row[i])) {
        fmt::format_to(std::back_inserter(text), "{}", *integer);
      } else {
        text += csv_quote(std::get<std::string>(row[i]));
      }
    }
    text += '\n';
  }
  write_file_atomically(path, text);
}

}  // namespace wcmps::output
