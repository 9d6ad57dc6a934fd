#pragma once
// Test helpers: a reader for exactly the .vtu files that output::write_vtu produces (XML header
// parsed with plain string search, then the raw appended block with its UInt64 byte counts), and
// a reader for the DataSet entries of a .pvd collection. Both throw std::runtime_error on anything
// they do not expect, so a test that reads a malformed file fails loudly.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wcmps::testing {

/// One DataArray of a .vtu file, decoded.
struct VtuArray {
  std::string name;
  std::string type;  // "Float64", "Int64", "Int32", "UInt8"
  int components = 1;
  std::vector<double> values;          // every value, converted to double
  std::vector<std::int64_t> integers;  // every value, converted to int64 (Float64 values truncated)
};

/// The contents of a .vtu file.
struct VtuContents {
  std::string byte_order;
  std::string header_type;
  std::size_t point_count = 0;
  std::size_t cell_count = 0;
  double time = 0;             // FieldData TimeValue
  std::vector<double> points;  // point_count * 3 values
  std::vector<std::int64_t> connectivity;
  std::vector<std::int64_t> offsets;
  std::vector<std::int64_t> types;
  std::map<std::string, VtuArray> point_arrays;  // PointData by name
  std::vector<std::string> point_array_order;    // PointData names in file order
};

/// Reads a .vtu file written by write_vtu; throws std::runtime_error if it is not laid out as expected.
VtuContents read_vtu(const std::filesystem::path& path);

/// One DataSet of a .pvd collection.
struct PvdDataSet {
  double timestep = 0;
  std::string file;
};

/// Reads the DataSet entries of a .pvd file in file order.
std::vector<PvdDataSet> read_pvd(const std::filesystem::path& path);

/// Reads a whole file into a string (binary); throws std::runtime_error if it cannot be opened.
std::string read_whole_file(const std::filesystem::path& path);

}  // namespace wcmps::testing
