// Test helpers: minimal .vtu and .pvd readers for the output writers' round-trip tests.
#include "support/vtu_reader.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace wcmps::testing {
namespace {

[[noreturn]] void fail(const std::filesystem::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

// The value of attribute `name` inside one tag's text, or `fallback` when absent.
std::string attribute(const std::string& tag, const std::string& name, const std::string& fallback = {}) {
  const std::string key = " " + name + "=\"";
  const std::size_t start = tag.find(key);
  if (start == std::string::npos) return fallback;
  const std::size_t value_start = start + key.size();
  const std::size_t end = tag.find('"', value_start);
  if (end == std::string::npos) return fallback;
  return tag.substr(value_start, end - value_start);
}

std::string xml_unescape(std::string text) {
  const std::pair<const char*, const char*> entities[] = {
      {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}, {"&amp;", "&"}};
  for (const auto& [entity, plain] : entities) {
    for (std::size_t at = text.find(entity); at != std::string::npos; at = text.find(entity, at + 1)) {
      text.replace(at, std::strlen(entity), plain);
    }
  }
  return text;
}

std::size_t element_size(const std::filesystem::path& path, const std::string& type) {
  if (type == "Float64" || type == "Int64" || type == "UInt64") return 8;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "UInt8" || type == "Int8") return 1;
  fail(path, "unknown DataArray type " + type);
}

template <class T>
T load(const char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof value);
  return value;
}

// Decodes the array of `type` at `offset` in the appended block (which starts after the '_').
void decode(const std::filesystem::path& path, const std::string& block, std::uint64_t offset, const std::string& type,
            VtuArray& array) {
  if (offset + 8 > block.size()) fail(path, "array " + array.name + " starts past the end of the file");
  const auto bytes = load<std::uint64_t>(block.data() + offset);
  if (offset + 8 + bytes > block.size()) fail(path, "array " + array.name + " runs past the end of the file");
  const std::size_t size = element_size(path, type);
  if (bytes % size != 0) fail(path, "array " + array.name + " has a byte count that is no multiple of its type");
  const std::size_t count = bytes / size;
  const char* data = block.data() + offset + 8;
  array.values.resize(count);
  array.integers.resize(count);
  for (std::size_t i = 0; i < count; ++i) {
    const char* at = data + i * size;
    if (type == "Float64") {
      array.values[i] = load<double>(at);
      array.integers[i] = static_cast<std::int64_t>(array.values[i]);
    } else {
      std::int64_t v = 0;
      if (type == "Int64")
        v = load<std::int64_t>(at);
      else if (type == "UInt64")
        v = static_cast<std::int64_t>(load<std::uint64_t>(at));
      else if (type == "Int32")
        v = load<std::int32_t>(at);
      else if (type == "UInt32")
        v = load<std::uint32_t>(at);
      else if (type == "Int8")
        v = load<std::int8_t>(at);
      else if (type == "UInt8")
        v = load<std::uint8_t>(at);
      else if (type == "Float32")
        v = static_cast<std::int64_t>(load<float>(at));
      array.integers[i] = v;
      array.values[i] = type == "Float32" ? static_cast<double>(load<float>(at)) : static_cast<double>(v);
    }
  }
}

}  // namespace

std::string read_whole_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

VtuContents read_vtu(const std::filesystem::path& path) {
  const std::string text = read_whole_file(path);
  const std::string appended_tag = "<AppendedData encoding=\"raw\">";
  const std::size_t appended = text.find(appended_tag);
  if (appended == std::string::npos) fail(path, "no raw AppendedData");
  const std::size_t underscore = text.find('_', appended + appended_tag.size());
  if (underscore == std::string::npos) fail(path, "no '_' opening the appended data");
  for (std::size_t i = appended + appended_tag.size(); i < underscore; ++i) {
    if (text[i] != ' ' && text[i] != '\n') fail(path, "text between AppendedData and '_'");
  }
  const std::string header = text.substr(0, appended);
  const std::string block = text.substr(underscore + 1);
  const std::string closing = "\n  </AppendedData>\n</VTKFile>\n";
  if (text.size() < closing.size() || text.compare(text.size() - closing.size(), closing.size(), closing) != 0) {
    fail(path, "the file does not end with </AppendedData></VTKFile>");
  }

  VtuContents contents;
  const std::size_t file_tag_start = header.find("<VTKFile");
  if (file_tag_start == std::string::npos) fail(path, "no VTKFile element");
  const std::string file_tag = header.substr(file_tag_start, header.find('>', file_tag_start) - file_tag_start);
  if (attribute(file_tag, "type") != "UnstructuredGrid") fail(path, "not an UnstructuredGrid");
  contents.byte_order = attribute(file_tag, "byte_order");
  contents.header_type = attribute(file_tag, "header_type");
  if (contents.header_type != "UInt64") fail(path, "header_type is not UInt64");

  const std::size_t piece_start = header.find("<Piece");
  if (piece_start == std::string::npos) fail(path, "no Piece element");
  const std::string piece_tag = header.substr(piece_start, header.find('>', piece_start) - piece_start);
  contents.point_count = std::stoull(attribute(piece_tag, "NumberOfPoints", "x"));
  contents.cell_count = std::stoull(attribute(piece_tag, "NumberOfCells", "x"));

  // The sections, by position: an array belongs to the last section opened before it.
  const std::pair<const char*, const char*> section_tags[] = {{"<FieldData>", "FieldData"},
                                                              {"<PointData", "PointData"},
                                                              {"<CellData", "CellData"},
                                                              {"<Points>", "Points"},
                                                              {"<Cells>", "Cells"}};
  const auto section_of = [&](std::size_t position) {
    std::string section;
    std::size_t best = 0;
    for (const auto& [tag, name] : section_tags) {
      const std::size_t at = header.rfind(tag, position);
      if (at != std::string::npos && (section.empty() || at > best)) {
        best = at;
        section = name;
      }
    }
    return section;
  };

  bool have_time = false;
  bool have_points = false;
  std::uint64_t expected_offset = 0;  // the writer packs arrays back to back, in header order
  for (std::size_t at = header.find("<DataArray"); at != std::string::npos; at = header.find("<DataArray", at + 1)) {
    const std::size_t end = header.find("/>", at);
    if (end == std::string::npos) fail(path, "a DataArray tag is not closed with />");
    const std::string tag = header.substr(at, end - at);
    if (attribute(tag, "format") != "appended") fail(path, "a DataArray is not appended");
    VtuArray array;
    array.name = xml_unescape(attribute(tag, "Name"));
    array.type = attribute(tag, "type");
    array.components = std::stoi(attribute(tag, "NumberOfComponents", "1"));
    const std::uint64_t offset = std::stoull(attribute(tag, "offset", "x"));
    if (offset != expected_offset) fail(path, "array " + array.name + " is not where the previous one ends");
    decode(path, block, offset, array.type, array);
    expected_offset = offset + 8 + array.values.size() * element_size(path, array.type);

    const std::string section = section_of(at);
    if (section == "FieldData") {
      if (array.name != "TimeValue" || array.values.size() != 1 || attribute(tag, "NumberOfTuples") != "1") {
        fail(path, "unexpected FieldData array " + array.name);
      }
      contents.time = array.values[0];
      have_time = true;
    } else if (section == "Points") {
      if (array.type != "Float64" || array.components != 3) fail(path, "Points is not 3 x Float64");
      contents.points = array.values;
      have_points = true;
    } else if (section == "Cells") {
      if (array.name == "connectivity")
        contents.connectivity = array.integers;
      else if (array.name == "offsets")
        contents.offsets = array.integers;
      else if (array.name == "types")
        contents.types = array.integers;
      else
        fail(path, "unexpected Cells array " + array.name);
    } else if (section == "PointData") {
      if (array.values.size() != contents.point_count * static_cast<std::size_t>(array.components)) {
        fail(path, "PointData array " + array.name + " has the wrong length");
      }
      contents.point_array_order.push_back(array.name);
      if (!contents.point_arrays.emplace(array.name, array).second) fail(path, "two arrays named " + array.name);
    } else {
      fail(path, "a DataArray in section '" + section + "'");
    }
  }
  if (expected_offset != block.size() - closing.size()) fail(path, "bytes after the last array");
  if (!have_time) fail(path, "no TimeValue");
  if (!have_points) fail(path, "no Points");
  if (contents.points.size() != 3 * contents.point_count) fail(path, "Points has the wrong length");
  return contents;
}

std::vector<PvdDataSet> read_pvd(const std::filesystem::path& path) {
  const std::string text = read_whole_file(path);
  if (text.find("<VTKFile type=\"Collection\"") == std::string::npos) fail(path, "not a VTK collection");
  if (text.find("</Collection>") == std::string::npos || text.find("</VTKFile>") == std::string::npos) {
    fail(path, "the collection is not closed");
  }
  std::vector<PvdDataSet> entries;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos; at = text.find("<DataSet", at + 1)) {
    const std::size_t end = text.find("/>", at);
    if (end == std::string::npos) fail(path, "a DataSet tag is not closed with />");
    const std::string tag = text.substr(at, end - at);
    const std::string timestep = attribute(tag, "timestep");
    if (timestep.empty()) fail(path, "a DataSet without timestep");
    PvdDataSet entry;
    char* number_end = nullptr;  // strtod, not stod: stod refuses subnormal values
    entry.timestep = std::strtod(timestep.c_str(), &number_end);
    if (number_end != timestep.c_str() + timestep.size()) fail(path, "timestep '" + timestep + "' is not a number");
    entry.file = xml_unescape(attribute(tag, "file"));
    entries.push_back(entry);
  }
  return entries;
}

}  // namespace wcmps::testing
