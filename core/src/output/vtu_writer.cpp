// VTK XML UnstructuredGrid writer: XML header with appended offsets, then the raw binary block.
#include "wcmps/output/vtu_writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/xml_escape.hpp"

namespace wcmps::output {
namespace {

static_assert(std::endian::native == std::endian::little,
              "the .vtu writer copies memory as it is and declares byte_order=\"LittleEndian\"");
static_assert(std::is_same_v<Real, double>, "positions and TimeValue are written as Float64");

// Points converted or generated per chunk: bounds the writer's extra memory for large clouds.
constexpr std::size_t chunk_points = 16384;

const char* vtk_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::Float64: return "Float64";
    case ScalarType::Int64: return "Int64";
    case ScalarType::Int32: return "Int32";
    case ScalarType::UInt8: return "UInt8";
  }
  return "";
}

// One array of the appended block: `count` rows of `source_components` values of `element_size`
// bytes, written as rows of `written_components` values (the extra ones zero).
struct AppendedArray {
  const void* data;
  std::size_t count;
  int source_components;
  int written_components;
  std::size_t element_size;

  std::uint64_t byte_count() const {
    return static_cast<std::uint64_t>(count) * static_cast<std::uint64_t>(written_components) * element_size;
  }
};

int written_components_of(const PointField& field) { return field.components == 2 ? 3 : field.components; }

void write_byte_count(AtomicFile& file, std::uint64_t bytes) { file.write(&bytes, sizeof bytes); }

void write_array(AtomicFile& file, const AppendedArray& array) {
  write_byte_count(file, array.byte_count());
  if (array.count == 0) return;
  const auto* source = static_cast<const unsigned char*>(array.data);
  const std::size_t source_row = static_cast<std::size_t>(array.source_components) * array.element_size;
  if (array.source_components == array.written_components) {
    file.write(source, array.count * source_row);
    return;
  }
  const std::size_t written_row = static_cast<std::size_t>(array.written_components) * array.element_size;
  std::vector<unsigned char> buffer(std::min(array.count, chunk_points) * written_row, 0);
  for (std::size_t first = 0; first < array.count; first += chunk_points) {
    const std::size_t rows = std::min(chunk_points, array.count - first);
    for (std::size_t row = 0; row < rows; ++row) {
      std::memcpy(buffer.data() + row * written_row, source + (first + row) * source_row, source_row);
    }
    file.write(buffer.data(), rows * written_row);
  }
}

// Writes count values value_of(0), ..., value_of(count - 1) of type T, with the UInt64 header.
template <class T, class ValueOf>
void write_generated_array(AtomicFile& file, std::size_t count, ValueOf value_of) {
  write_byte_count(file, static_cast<std::uint64_t>(count) * sizeof(T));
  std::vector<T> buffer(std::min(count, chunk_points));
  for (std::size_t first = 0; first < count; first += chunk_points) {
    const std::size_t rows = std::min(chunk_points, count - first);
    for (std::size_t row = 0; row < rows; ++row) buffer[row] = value_of(first + row);
    file.write(buffer.data(), rows * sizeof(T));
  }
}

}  // namespace

void write_vtu(const std::filesystem::path& path, const PointCloud& cloud, Real time) {
  check_point_cloud(cloud);
  const std::size_t n = cloud.count;

  // The appended block's order: TimeValue, point fields, Points, connectivity, offsets, types.
  std::uint64_t offset = 0;
  const auto take_offset = [&offset](std::uint64_t bytes) {
    const std::uint64_t here = offset;
    offset += sizeof(std::uint64_t) + bytes;
    return here;
  };

  std::string header;
  header += "<?xml version=\"1.0\"?>\n";
  header += "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n";
  header += "  <UnstructuredGrid>\n";
  header += "    <FieldData>\n";
  header += fmt::format(
      "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"appended\" offset=\"{}\"/>\n",
      take_offset(sizeof(Real)));
  header += "    </FieldData>\n";
  header += fmt::format("    <Piece NumberOfPoints=\"{}\" NumberOfCells=\"{}\">\n", n, n);

  std::vector<AppendedArray> field_arrays;
  header += "      <PointData>\n";
  for (const PointField& field : cloud.fields) {
    const AppendedArray array{field.data, n, field.components, written_components_of(field), scalar_size(field.type)};
    header += fmt::format(
        "        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"appended\" offset=\"{}\"/>\n",
        vtk_type_name(field.type), xml_escape(field.name), array.written_components, take_offset(array.byte_count()));
    field_arrays.push_back(array);
  }
  header += "      </PointData>\n";
  header += "      <CellData>\n      </CellData>\n";

  const AppendedArray points{cloud.positions, n, cloud.dimension, 3, sizeof(Real)};
  header += "      <Points>\n";
  header += fmt::format(
      "        <DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\" format=\"appended\" "
      "offset=\"{}\"/>\n",
      take_offset(points.byte_count()));
  header += "      </Points>\n";
  header += "      <Cells>\n";
  header += fmt::format("        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"{}\"/>\n",
                        take_offset(n * sizeof(std::int64_t)));
  header += fmt::format("        <DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"{}\"/>\n",
                        take_offset(n * sizeof(std::int64_t)));
  header += fmt::format("        <DataArray type=\"UInt8\" Name=\"types\" format=\"appended\" offset=\"{}\"/>\n",
                        take_offset(n * sizeof(std::uint8_t)));
  header += "      </Cells>\n";
  header += "    </Piece>\n";
  header += "  </UnstructuredGrid>\n";
  header += "  <AppendedData encoding=\"raw\">\n   _";

  AtomicFile file(path);
  file.write(header);
  write_byte_count(file, sizeof(Real));
  file.write(&time, sizeof time);
  for (const AppendedArray& array : field_arrays) write_array(file, array);
  write_array(file, points);
  write_generated_array<std::int64_t>(file, n, [](std::size_t i) { return static_cast<std::int64_t>(i); });
  write_generated_array<std::int64_t>(file, n, [](std::size_t i) { return static_cast<std::int64_t>(i + 1); });
  constexpr std::uint8_t vtk_vertex = 1;
  write_generated_array<std::uint8_t>(file, n, [](std::size_t) { return vtk_vertex; });
  file.write(std::string_view("\n  </AppendedData>\n</VTKFile>\n"));
  file.commit();
}

}  // namespace wcmps::output
