// .vtu snapshots: every array, of every type, reads back exactly; cells and time are as specified.
#include <doctest/doctest.h>

#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "support/output_test_folder.hpp"
#include "support/vtu_reader.hpp"
#include "wcmps/output/vtu_writer.hpp"

using wcmps::output::make_field;
using wcmps::output::PointCloud;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_vtu;

namespace {

// make_field views the caller's vector: a temporary one is refused at compile time.
template <class Vector>
concept field_can_view = requires(Vector values) {
  make_field("a", std::move(values));
};
static_assert(!field_can_view<std::vector<double>>);
static_assert(requires(const std::vector<double>& values) { make_field("a", values); });

// Checks the cell arrays of an n-point file: one VTK_VERTEX per point.
void check_vertex_cells(const wcmps::testing::VtuContents& contents, std::size_t n) {
  CHECK(contents.cell_count == n);
  std::vector<std::int64_t> connectivity(n), offsets(n);
  for (std::size_t i = 0; i < n; ++i) {
    connectivity[i] = static_cast<std::int64_t>(i);
    offsets[i] = static_cast<std::int64_t>(i + 1);
  }
  CHECK(contents.connectivity == connectivity);
  CHECK(contents.offsets == offsets);
  CHECK(contents.types == std::vector<std::int64_t>(n, 1));
}

// Values that only an exact binary copy preserves.
std::vector<double> awkward_doubles(std::size_t count, double seed) {
  std::vector<double> values(count);
  for (std::size_t i = 0; i < count; ++i)
    values[i] = seed / (3.0 + static_cast<double>(i)) - 1e-300 * static_cast<double>(i);
  if (count > 0) values[0] = std::numeric_limits<double>::denorm_min();
  return values;
}

}  // namespace

TEST_CASE("a 2-D cloud round-trips through write_vtu with z and third components padded to zero") {
  const OutputTestFolder folder("vtu_2d");
  const std::size_t n = 5;
  const auto positions = awkward_doubles(2 * n, 0.7);
  const auto velocity = awkward_doubles(2 * n, -1.3);
  const auto pressure = awkward_doubles(n, 1e5);
  const std::vector<std::int64_t> ids = {0, 1, std::numeric_limits<std::int64_t>::max(), -4, 1LL << 40};
  const std::vector<std::int32_t> neighbours = {3, -2, 0, std::numeric_limits<std::int32_t>::min(), 17};
  const std::vector<std::uint8_t> phase = {0, 1, 2, 255, 1};

  PointCloud cloud;
  cloud.count = n;
  cloud.dimension = 2;
  cloud.positions = positions.data();
  cloud.fields = {make_field("velocity", velocity, 2, {"vx", "vy"}), make_field("pressure", pressure),
                  make_field("id", ids), make_field("neighbours", neighbours),
                  make_field("phase", phase, 1, {}, {"grain", "water", "wall"})};
  const double time = 0.1 + 0.2;  // not a short decimal
  wcmps::output::write_vtu(folder / "snapshot.vtu", cloud, time);
  CHECK(folder.entries() == std::vector<std::string>{"snapshot.vtu"});

  const auto contents = read_vtu(folder / "snapshot.vtu");
  CHECK(contents.byte_order == "LittleEndian");
  CHECK(contents.header_type == "UInt64");
  CHECK(contents.time == time);
  CHECK(contents.point_count == n);
  REQUIRE(contents.points.size() == 3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(contents.points[3 * i] == positions[2 * i]);
    CHECK(contents.points[3 * i + 1] == positions[2 * i + 1]);
    CHECK(contents.points[3 * i + 2] == 0.0);
  }
  check_vertex_cells(contents, n);

  CHECK(contents.point_array_order == std::vector<std::string>{"velocity", "pressure", "id", "neighbours", "phase"});
  const auto& v = contents.point_arrays.at("velocity");
  CHECK(v.type == "Float64");
  CHECK(v.components == 3);
  for (std::size_t i = 0; i < n; ++i) {
    CHECK(v.values[3 * i] == velocity[2 * i]);
    CHECK(v.values[3 * i + 1] == velocity[2 * i + 1]);
    CHECK(v.values[3 * i + 2] == 0.0);
  }
  const auto& p = contents.point_arrays.at("pressure");
  CHECK(p.type == "Float64");
  CHECK(p.components == 1);
  CHECK(p.values == pressure);
  const auto& id = contents.point_arrays.at("id");
  CHECK(id.type == "Int64");
  CHECK(id.integers == ids);
  const auto& nb = contents.point_arrays.at("neighbours");
  CHECK(nb.type == "Int32");
  CHECK(nb.integers == std::vector<std::int64_t>(neighbours.begin(), neighbours.end()));
  const auto& ph = contents.point_arrays.at("phase");
  CHECK(ph.type == "UInt8");
  CHECK(ph.integers == std::vector<std::int64_t>(phase.begin(), phase.end()));
}

TEST_CASE("a 3-D cloud round-trips through write_vtu") {
  const OutputTestFolder folder("vtu_3d");
  const std::size_t n = 40000;  // more than one internal chunk
  const auto positions = awkward_doubles(3 * n, 2.5);
  const auto velocity = awkward_doubles(3 * n, 9.0);
  const auto density = awkward_doubles(n, 1000.0);
  std::vector<std::int64_t> ids(n);
  std::vector<std::int32_t> counts(n);
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i) {
    ids[i] = static_cast<std::int64_t>(n - i) * 1000003;
    counts[i] = static_cast<std::int32_t>(i % 97) - 40;
    flags[i] = static_cast<std::uint8_t>(i % 256);
  }
  // A 2-component field in 3-D is padded too; a 4-component one is written as it is.
  const auto pair = awkward_doubles(2 * n, 4.0);
  const auto tensor = awkward_doubles(4 * n, -8.0);

  PointCloud cloud;
  cloud.count = n;
  cloud.dimension = 3;
  cloud.positions = positions.data();
  cloud.fields = {make_field("velocity", velocity, 3), make_field("density", density), make_field("id", ids),
                  make_field("count", counts),         make_field("flag", flags),      make_field("pair", pair, 2),
                  make_field("tensor", tensor, 4)};
  wcmps::output::write_vtu(folder / "p.vtu", cloud, 12.5);

  const auto contents = read_vtu(folder / "p.vtu");
  CHECK(contents.time == 12.5);
  CHECK(contents.points == positions);
  check_vertex_cells(contents, n);
  CHECK(contents.point_arrays.at("velocity").components == 3);
  CHECK(contents.point_arrays.at("velocity").values == velocity);
  CHECK(contents.point_arrays.at("density").values == density);
  CHECK(contents.point_arrays.at("id").integers == ids);
  CHECK(contents.point_arrays.at("count").integers == std::vector<std::int64_t>(counts.begin(), counts.end()));
  CHECK(contents.point_arrays.at("flag").integers == std::vector<std::int64_t>(flags.begin(), flags.end()));
  const auto& padded = contents.point_arrays.at("pair");
  REQUIRE(padded.components == 3);
  bool pair_equal = true;
  for (std::size_t i = 0; i < n; ++i) {
    pair_equal = pair_equal && padded.values[3 * i] == pair[2 * i] && padded.values[3 * i + 1] == pair[2 * i + 1] &&
                 padded.values[3 * i + 2] == 0.0;
  }
  CHECK(pair_equal);
  CHECK(contents.point_arrays.at("tensor").components == 4);
  CHECK(contents.point_arrays.at("tensor").values == tensor);
}

TEST_CASE("a zero-point cloud round-trips through write_vtu") {
  const OutputTestFolder folder("vtu_empty");
  PointCloud cloud;
  cloud.dimension = 2;
  cloud.fields = {{"velocity", wcmps::output::ScalarType::Float64, 2, nullptr, {}, {}},
                  {"phase", wcmps::output::ScalarType::UInt8, 1, nullptr, {}, {}}};
  wcmps::output::write_vtu(folder / "empty.vtu", cloud, -0.0);
  const auto contents = read_vtu(folder / "empty.vtu");
  CHECK(contents.point_count == 0);
  CHECK(contents.time == 0.0);
  CHECK(contents.points.empty());
  check_vertex_cells(contents, 0);
  CHECK(contents.point_arrays.at("velocity").components == 3);
  CHECK(contents.point_arrays.at("velocity").values.empty());
  CHECK(contents.point_arrays.at("phase").values.empty());
}

TEST_CASE("field names are escaped in the XML header") {
  const OutputTestFolder folder("vtu_names");
  const std::vector<double> positions = {1.0, 2.0};
  const std::vector<double> value = {3.0};
  PointCloud cloud;
  cloud.count = 1;
  cloud.positions = positions.data();
  cloud.fields = {make_field("a<b & \"c\"", value)};
  wcmps::output::write_vtu(folder / "n.vtu", cloud, 0.0);
  const auto contents = read_vtu(folder / "n.vtu");
  CHECK(contents.point_arrays.at("a<b & \"c\"").values == value);
}

TEST_CASE("write_vtu refuses a malformed cloud before writing anything") {
  const OutputTestFolder folder("vtu_bad");
  const std::vector<double> positions = {1.0, 2.0, 3.0};
  PointCloud cloud;
  cloud.count = 1;
  cloud.dimension = 4;
  cloud.positions = positions.data();
  CHECK_THROWS_AS(wcmps::output::write_vtu(folder / "bad.vtu", cloud, 0.0), std::invalid_argument);
  cloud.dimension = 3;
  cloud.positions = nullptr;
  CHECK_THROWS_AS(wcmps::output::write_vtu(folder / "bad.vtu", cloud, 0.0), std::invalid_argument);
  cloud.positions = positions.data();
  cloud.fields = {{"pressure", wcmps::output::ScalarType::Float64, 1, nullptr, {}, {}}};
  CHECK_THROWS_AS(wcmps::output::write_vtu(folder / "bad.vtu", cloud, 0.0), std::invalid_argument);
  CHECK(folder.entries().empty());
}
