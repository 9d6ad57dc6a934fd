// Height maps (geometry/height_map): an ESRI ASCII grid is read with its rows from the north, the
// surface is bilinear between cell centres and exact on a plane, its normal the plane's; holes,
// short grids and bad numbers are refused naming the row and the column.
#include <doctest/doctest.h>

#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/geometry/height_map.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::testing;

namespace {

// z = 1 + 0.2 x - 0.1 y on a grid of 5 x 4 cells of 0.5 m whose south-west corner is (10, 20).
std::string plane_grid(const std::string& corner = "xllcorner 10\nyllcorner 20\n") {
  std::string s = "ncols 5\nnrows 4\n" + corner + "cellsize 0.5\nNODATA_value -9999\n";
  for (int r = 0; r < 4; ++r) {
    const Real y = 20 + (3 - r + 0.5) * 0.5;  // row 1 is the northern
    for (int c = 0; c < 5; ++c) s += fmt::format("{} ", 1 + 0.2 * (10 + (c + 0.5) * 0.5) - 0.1 * y);
    s += "\n";
  }
  return s;
}

}  // namespace

TEST_CASE("height map: a plane is read north-first and interpolated exactly, its normal the plane's") {
  const OutputTestFolder tmp("height_map");
  write_text_file(tmp / "plane.asc", plane_grid());
  const auto map = wcmps::geometry::read_esri_ascii_grid(tmp / "plane.asc", "boundaries[1].file");
  CHECK(map.x_min() == doctest::Approx(10));
  CHECK(map.x_max() == doctest::Approx(12.5));
  CHECK(map.y_min() == doctest::Approx(20));
  CHECK(map.y_max() == doctest::Approx(22));
  for (const auto& [x, y] : {std::pair{10.3, 20.4}, std::pair{11.9, 21.6}, std::pair{10.75, 20.25}}) {
    CHECK(map.height(x, y) == doctest::Approx(1 + 0.2 * x - 0.1 * y).epsilon(1e-12));
    const Vec<3> n = map.normal(x, y);
    const Vec<3> want = Vec<3>(-0.2, 0.1, 1).normalized();
    CHECK((n - want).norm() < 1e-12);
  }
  // Beyond the outermost centres the height is the edge's (constant), the normal vertical there.
  CHECK(map.height(9.0, 20.6) == doctest::Approx(map.height(10.25, 20.6)));
  // xllcenter gives the same grid shifted by half a cell.
  write_text_file(tmp / "centre.asc", plane_grid("xllcenter 10.25\nyllcenter 20.25\n"));
  const auto same = wcmps::geometry::read_esri_ascii_grid(tmp / "centre.asc", "k");
  CHECK(same.height(11.1, 21.2) == doctest::Approx(map.height(11.1, 21.2)));
}

TEST_CASE("height map: holes and malformed grids are refused naming the row and the column") {
  const OutputTestFolder tmp("height_map_bad");
  std::string g = plane_grid();
  // The third row's fourth value made NODATA.
  std::size_t pos = 0;
  for (int line = 0; line < 6 + 2; ++line) pos = g.find('\n', pos) + 1;
  for (int v = 0; v < 3; ++v) pos = g.find(' ', pos) + 1;
  const std::size_t end = g.find(' ', pos);
  write_text_file(tmp / "hole.asc", g.substr(0, pos) + "-9999" + g.substr(end));
  std::string msg =
      input_error_of([&] { (void)wcmps::geometry::read_esri_ascii_grid(tmp / "hole.asc", "boundaries[1].file"); });
  WCMPS_CHECK_CONTAINS(msg, "boundaries[1].file");
  WCMPS_CHECK_CONTAINS(msg, "hole.asc");
  WCMPS_CHECK_CONTAINS(msg, "row 3, column 4");
  WCMPS_CHECK_CONTAINS(msg, "NODATA");
  write_text_file(tmp / "short.asc", g.substr(0, g.rfind('\n', g.size() - 2)));
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)wcmps::geometry::read_esri_ascii_grid(tmp / "short.asc", "k"); }),
                       "row 4, column 1");
  write_text_file(tmp / "word.asc", g.substr(0, pos) + "abc" + g.substr(end));
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)wcmps::geometry::read_esri_ascii_grid(tmp / "word.asc", "k"); }),
                       "'abc' is not a finite number");
  write_text_file(tmp / "nocell.asc", "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\n1 2\n3 4\n");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)wcmps::geometry::read_esri_ascii_grid(tmp / "nocell.asc", "k"); }),
                       "missing header key 'cellsize'");
  write_text_file(tmp / "long.asc", g + "7\n");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)wcmps::geometry::read_esri_ascii_grid(tmp / "long.asc", "k"); }),
                       "more values than");
}
