// The 3-D shapes through the real driver (docs/geometry.md): `wcmps check` counts each body
// shape's particles near its closed-form volume over dl^3 and each wall's ghosts; bad geometry
// (an open or inside-out STL, a terrain with a hole, a body or a terrain outside the domain) is
// bad input naming the file and the triangle or cell; the lifted tube and the terrain run.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <regex>
#include <string>
#include <vector>

#include "support/bad_run.hpp"
#include "support/csv_reader.hpp"
#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "unit/geometry/geometry_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::Real;
using wcmps::Vec;
using wcmps::testing::DriverResult;
using wcmps::testing::expect_bad_run;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_json;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;
using wcmps::testing::write_json;
using Json = nlohmann::ordered_json;

namespace {

constexpr Real dl = 0.004;  // the test scenes' spacing

Json column() { return read_json(test_scene("geometry/column_in_round_tank.json")); }

// `wcmps check`'s counts: {phase particles, wall particles}.
std::pair<long, long> check_counts(const fs::path& scene) {
  const DriverResult r = run_driver({"check", scene.string()});
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  std::smatch m;
  REQUIRE(std::regex_search(r.err, m, std::regex(R"(valid \((\d+) phase particles, (\d+) wall particles\))")));
  return {std::stol(m[1]), std::stol(m[2])};
}

// A body's count against its volume over dl^3: the lattice misses or adds at most about half a
// layer of its surface, S / dl^2 / 2 points.
void check_count(long n, Real volume, Real surface) {
  CAPTURE(n);
  CAPTURE(volume / std::pow(dl, 3));
  CHECK(std::abs(static_cast<Real>(n) - volume / std::pow(dl, 3)) <= 0.5 * surface / (dl * dl));
}

}  // namespace

TEST_CASE("geometry 3-D: wcmps check counts each body shape near its volume, and each wall's ghosts") {
  const OutputTestFolder tmp("geometry_check");
  const Real pi = std::numbers::pi;
  Json s = column();
  s["boundaries"] = Json::array({s["boundaries"][0]});  // the round tank alone: nothing cuts the bodies
  s["boundaries"][0]["layers"] = 4;
  auto counts = [&](const Json& body) {
    Json t = s;
    t["bodies"] = Json::array({body});
    write_json(tmp / "scene.json", t);
    return check_counts(tmp / "scene.json");
  };
  // cylinder r = 0.02, h = 0.04
  const auto [cyl, tank] = counts(column()["bodies"][0]);
  check_count(cyl, pi * 0.02 * 0.02 * 0.04, 2 * pi * 0.02 * (0.04 + 0.02));
  // The round tank laid 4 layers deep (layers = 4) fills the points within t = 4 dl of its interior
  // (R = 0.09, H = 0.1, open top): the mantle's annulus, the floor's disc and the quarter torus of
  // the rounded edge between them, pi^2 R t^2 / 2 + 2/3 pi t^3 (Pappus), within 3 %. (Unset, t is
  // r_e = 3.1 dl: the floor, on a lattice face, takes 3 whole layers and the mantle 3.1 dl.)
  const Real R = 0.09, H = 0.1, t = 4 * dl;
  const Real shell =
      pi * ((R + t) * (R + t) - R * R) * H + pi * R * R * t + pi * pi * R * t * t / 2 + 2.0 / 3 * pi * t * t * t;
  CHECK(std::abs(static_cast<Real>(tank) / (shell / std::pow(dl, 3)) - 1) < 0.03);
  // sphere r = 0.03 at (0, 0, 0.05)
  check_count(
      counts(Json{{"phase", "beads"}, {"shape", "sphere"}, {"centre", {0.0, 0.0, 0.05}}, {"radius", 0.03}}).first,
      4.0 / 3 * pi * std::pow(0.03, 3), 4 * pi * 0.03 * 0.03);
  // A cylinder lying along x.
  check_count(counts(Json{{"phase", "beads"},
                          {"shape", "cylinder"},
                          {"centre", {-0.04, 0.0, 0.03}},
                          {"axis", {1.0, 0.0, 0.0}},
                          {"radius", 0.02},
                          {"height", 0.08}})
                  .first,
              pi * 0.02 * 0.02 * 0.08, 2 * pi * 0.02 * (0.08 + 0.02));
  // A right triangle 0.08 x 0.06 in x-z, extruded 0.05 along y.
  check_count(counts(Json{{"phase", "beads"},
                          {"shape", "extruded_polygon"},
                          {"vertices", {{-0.04, 0.0}, {0.04, 0.0}, {-0.04, 0.06}}},
                          {"extrude_axis", "y"},
                          {"extrude", {-0.025, 0.025}}})
                  .first,
              0.08 * 0.06 / 2 * 0.05, (0.08 + 0.06 + 0.1) * 0.05 + 0.08 * 0.06);
  // The same column as an STL file, binary and ASCII: the faceted cylinder's prism volume.
  const auto tris = wcmps::testing::cylinder_triangles(Vec<3>(0, 0, 0), 0.02, 0.04, 64);
  wcmps::testing::write_binary_stl(tmp / "column.stl", tris);
  wcmps::testing::write_ascii_stl(tmp / "column_ascii.stl", tris);
  const Real prism = 32 * 0.02 * 0.02 * std::sin(2 * pi / 64) * 0.04;
  for (const char* file : {"column.stl", "column_ascii.stl"})
    check_count(counts(Json{{"phase", "beads"}, {"shape", "stl"}, {"file", file}}).first, prism,
                2 * pi * 0.02 * (0.04 + 0.02));
  // mm and a shift: the same surface written in millimetres, scaled back.
  std::vector<wcmps::testing::Triangle> mm = tris;
  for (auto& t : mm)
    for (auto& v : t) v = v * 1000.0 - Vec<3>(0, 0, 10);
  wcmps::testing::write_binary_stl(tmp / "column_mm.stl", mm);
  CHECK(counts(Json{{"phase", "beads"},
                    {"shape", "stl"},
                    {"file", "column_mm.stl"},
                    {"scale", 0.001},
                    {"shift", {0.0, 0.0, 0.01}}})
            .first == counts(Json{{"phase", "beads"}, {"shape", "stl"}, {"file", "column.stl"}}).first);
}

TEST_CASE("geometry 3-D: the terrain cuts the body over it and lays ghosts under its whole footprint") {
  const auto [grains, walls] = check_counts(test_scene("geometry/block_on_slope.json"));
  // The block 0.06 x 0.1 x 0.08 less the terrain under it, z < 0.05 - x / 2 on 0 <= x <= 0.06.
  const Real below = 0.1 * (0.05 * 0.06 - 0.06 * 0.06 / 4);
  check_count(grains, 0.06 * 0.1 * 0.08 - below, 2 * (0.06 * 0.1 + 0.06 * 0.08 + 0.1 * 0.08));
  CHECK(walls > 0);
}

namespace {
// The slope of slope.asc as an open surface: z = 0.05 - x/2 for x in [0, 0.1], 0 on to x = 0.3, over
// y in [0, 0.1]; two up-facing triangles per strip.
std::vector<wcmps::testing::Triangle> slope_triangles() {
  const Vec<3> a(0, 0, 0.05), b(0.1, 0, 0), c(0.3, 0, 0), d(0, 0.1, 0.05), e(0.1, 0.1, 0), f(0.3, 0.1, 0);
  return {{a, b, e}, {a, e, d}, {b, c, f}, {b, f, e}};
}
}  // namespace

TEST_CASE("geometry 3-D: an open STL surface is a terrain: the block is cut as by the same height map") {
  const OutputTestFolder tmp("geometry_stl_terrain");
  wcmps::testing::write_binary_stl(tmp / "slope.stl", slope_triangles());
  Json scene = read_json(test_scene("geometry/block_on_slope.json"));
  scene["boundaries"][1] = Json{{"model", "wall"}, {"shape", "stl"}, {"file", "slope.stl"}};
  write_json(tmp / "scene.json", scene);
  const auto [grains, walls] = check_counts(tmp / "scene.json");
  const auto [map_grains, map_walls] = check_counts(test_scene("geometry/block_on_slope.json"));
  // The same closed form as the height map's cut block; the two terrains differ only where the
  // grid's bilinear surface rounds the kink at x = 0.1 and is flat before its first centre.
  const Real below = 0.1 * (0.05 * 0.06 - 0.06 * 0.06 / 4);
  check_count(grains, 0.06 * 0.1 * 0.08 - below, 2 * (0.06 * 0.1 + 0.06 * 0.08 + 0.1 * 0.08));
  CAPTURE(map_grains);
  CAPTURE(map_walls);
  CHECK(std::abs(grains - map_grains) <= 0.01 * map_grains);
  CHECK(std::abs(walls - map_walls) <= 0.03 * map_walls);
  // The same surface in mm, scaled back, and as ASCII.
  auto mm = slope_triangles();
  for (auto& t : mm)
    for (auto& v : t) v *= 1000;
  wcmps::testing::write_ascii_stl(tmp / "slope_mm.stl", mm);
  scene["boundaries"][1]["file"] = "slope_mm.stl";
  scene["boundaries"][1]["scale"] = 0.001;
  write_json(tmp / "scene_mm.json", scene);
  CHECK(check_counts(tmp / "scene_mm.json") == std::pair{grains, walls});
  // Bad input naming the file and the cell or the triangle: a hole, a triangle wound downwards.
  auto hole = slope_triangles();
  hole.erase(hole.begin() + 2);
  wcmps::testing::write_binary_stl(tmp / "hole.stl", hole);
  scene["boundaries"][1] = Json{{"model", "wall"}, {"shape", "stl"}, {"file", "hole.stl"}};
  write_json(tmp / "hole.json", scene);
  expect_bad_run(tmp / "hole.json", {}, {"boundaries[1].file", "hole.stl", "no triangle lies over the cell at row"});
  auto down = slope_triangles();
  std::swap(down[1][1], down[1][2]);
  wcmps::testing::write_binary_stl(tmp / "down.stl", down);
  scene["boundaries"][1]["file"] = "down.stl";
  write_json(tmp / "down.json", scene);
  expect_bad_run(tmp / "down.json", {}, {"boundaries[1].file", "down.stl", "triangle 2 faces down"});
}

TEST_CASE("geometry 3-D: bad geometry is bad input naming the file and the triangle or the cell") {
  const OutputTestFolder tmp("geometry_bad");
  Json s = column();
  auto bad_body = [&](const Json& body, const std::vector<std::string>& parts) {
    Json t = s;
    t["bodies"] = Json::array({body});
    write_json(tmp / "scene.json", t);
    expect_bad_run(tmp / "scene.json", {}, parts);
  };
  auto tris = wcmps::testing::box_triangles(Vec<3>(-0.02, -0.02, 0.0), Vec<3>(0.02, 0.02, 0.04));
  auto open = tris;
  open.erase(open.begin() + 6);
  wcmps::testing::write_binary_stl(tmp / "open.stl", open);
  bad_body(Json{{"phase", "beads"}, {"shape", "stl"}, {"file", "open.stl"}},
           {"bodies[0].file", "open.stl", "not closed", "of triangle"});
  auto inside_out = tris;
  for (auto& t : inside_out) std::swap(t[1], t[2]);
  wcmps::testing::write_ascii_stl(tmp / "inside_out.stl", inside_out);
  bad_body(Json{{"phase", "beads"}, {"shape", "stl"}, {"file", "inside_out.stl"}},
           {"inside_out.stl", "normals point inward"});
  bad_body(Json{{"phase", "beads"}, {"shape", "stl"}, {"file", "missing.stl"}}, {"missing.stl", "no such file"});
  bad_body(Json{{"phase", "beads"}, {"shape", "sphere"}, {"centre", {0.0, 0.0, 0.05}}, {"radius", 0.2}},
           {"bodies[0]: expected the body inside the domain"});
  bad_body(Json{{"phase", "beads"}, {"shape", "polygon"}, {"vertices", {{0, 0}, {0.01, 0}, {0, 0.01}}}},
           {"bodies[0].shape: polygon bodies are 2-D", "extruded_polygon"});

  // The terrain: a hole, and a terrain beside the domain.
  Json slope = read_json(test_scene("geometry/block_on_slope.json"));
  std::string grid = wcmps::testing::slurp(test_scene("geometry/slope.asc"));
  const std::size_t row2 = grid.find('\n', grid.find("NODATA")) + 1;  // the first row of heights
  const std::size_t row3 = grid.find('\n', grid.find('\n', row2) + 1) + 1;
  grid.replace(row3, grid.find(' ', row3) - row3, "-9999");  // row 3, column 1
  wcmps::testing::write_text_file(tmp / "hole.asc", grid);
  slope["boundaries"][1]["file"] = "hole.asc";
  write_json(tmp / "slope.json", slope);
  expect_bad_run(tmp / "slope.json", {}, {"boundaries[1].file", "hole.asc", "row 3, column 1", "NODATA"});
  fs::copy_file(test_scene("geometry/slope.asc"), tmp / "slope.asc");
  slope["boundaries"][1]["file"] = "slope.asc";
  slope["boundaries"][1]["shift"] = {1.0, 0.0, 0.0};
  write_json(tmp / "slope.json", slope);
  expect_bad_run(tmp / "slope.json", {}, {"boundaries[1].file", "outside the domain"});
}

TEST_CASE("geometry 3-D: the lifted tube and the block on the terrain run, no grain through a wall") {
  const OutputTestFolder tmp("geometry_run");
  wcmps::testing::DriverOptions options;
  options.time_limit_s = 600;  // about 5 s each on an idle 2-core machine
  for (const char* scene : {"geometry/column_in_round_tank.json", "geometry/block_on_slope.json"}) {
    CAPTURE(scene);
    const DriverResult r = run_driver(
        {"run", test_scene(scene).string(), "-o", (tmp / fs::path(scene).stem()).string(), "--max-steps", "25"},
        options);
    CAPTURE(r.err);
    CHECK(r.exit_code == 0);
    // At rest or lifted free of the tube, no grain is pushed back out of a wall.
    const auto diag = wcmps::testing::read_csv(tmp / fs::path(scene).stem() / "diagnostics.csv");
    const std::size_t crossings = diag.column("wall_crossings"), count = diag.column("count_beads");
    REQUIRE(diag.rows.size() >= 2);
    for (const auto& row : diag.rows) {
      CHECK(std::stol(row[crossings]) == 0);
      CHECK(row[count] == diag.rows.front()[count]);
    }
  }
}

TEST_CASE("geometry 3-D: output.spread measures the lifted-tube column's radius, axis height and deposit map") {
  const OutputTestFolder tmp("geometry_spread");
  wcmps::testing::DriverOptions options;
  options.time_limit_s = 600;  // about 5 s each on an idle 2-core machine
  auto run = [&](const fs::path& out, int steps, std::vector<std::string> extra) {
    std::vector<std::string> a{"run",
                               test_scene("geometry/column_in_round_tank.json").string(),
                               "-o",
                               out.string(),
                               "--quiet",
                               "--max-steps",
                               std::to_string(steps),
                               "--set",
                               "output.spread={\"phase\":\"beads\",\"azimuths\":12}",
                               "--set",
                               "output.interval=0.0002"};
    a.insert(a.end(), extra.begin(), extra.end());
    const DriverResult r = run_driver(a, options);
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
  };
  const fs::path whole = tmp / "whole", split = tmp / "split";
  run(whole, 24, {});
  // The column is a cylinder of radius 0.02 m and height 0.04 m on the tank's floor: the resolved
  // r0 is its lattice front (within half a spacing of 0.02 m), h0 its lattice top.
  const Json resolved = read_json(whole / "resolved_scene.json");
  const Json& spread = resolved["output"]["spread"];
  const Real r0 = spread["r0"].get<Real>(), h0 = spread["h0"].get<Real>();
  CHECK(std::abs(r0 - 0.02) <= 0.5 * dl);
  CHECK(h0 == doctest::Approx(0.04));
  CHECK(std::abs(spread["centre"][0].get<Real>()) < 1e-9);
  CHECK(std::abs(spread["centre"][1].get<Real>()) < 1e-9);
  const auto s = wcmps::testing::read_csv(whole / "spread.csv");
  REQUIRE(s.rows.size() >= 3);
  const auto& first = s.rows.front();
  CHECK(std::stod(first[s.column("runout")]) == 0);  // r0 is the initial front, measured the same way
  CHECK(std::stod(first[s.column("height_axis")]) == doctest::Approx(h0));
  // The lattice column fills the cylinder's volume to within half a layer of its surface.
  const Real volume = std::stod(first[s.column("volume")]), exact = std::numbers::pi * 0.02 * 0.02 * 0.04;
  const Real surface = 2 * std::numbers::pi * 0.02 * 0.04 + 2 * std::numbers::pi * 0.02 * 0.02;
  CHECK(std::abs(volume - exact) <= 0.5 * surface * dl);
  // Every output has the front at each of the 12 azimuths and a radial profile whose inner ring
  // is the axis height.
  const auto az = wcmps::testing::read_csv(whole / "spread_azimuths.csv");
  CHECK(az.header.size() == 13);
  CHECK(az.header[1] == "r_15");
  CHECK(az.rows.size() == s.rows.size());
  const auto index = wcmps::testing::read_csv(whole / "profiles" / "radial_index.csv");
  REQUIRE(index.rows.size() == s.rows.size());
  const auto ring = wcmps::testing::read_csv(whole / "profiles" / index.rows.front()[0]);
  // The axis (the centroid) lies between four lattice columns: ring 0 is those four, dl / sqrt 2 away.
  CHECK(std::stod(ring.rows.front()[ring.column("r")]) == doctest::Approx(dl / std::sqrt(2.0)));
  CHECK(std::stol(ring.rows.front()[ring.column("columns")]) == 4);
  CHECK(std::stod(ring.rows.front()[ring.column("h_mean")]) == doctest::Approx(h0));
  // At the end: the deposit's row, and its height map, whose volume is the row's.
  const auto deposit = wcmps::testing::read_csv(whole / "spread_deposit.csv");
  REQUIRE(deposit.rows.size() == 1);
  const auto map = wcmps::testing::read_csv(whole / "deposit_height.csv");
  Real sum = 0;
  for (const auto& row : map.rows) sum += std::stod(row[map.column("h")]);
  CHECK(sum * dl * dl == doctest::Approx(std::stod(deposit.rows[0][deposit.column("volume")])));
  CHECK(std::stod(deposit.rows[0][deposit.column("a")]) == doctest::Approx(h0 / r0));
  // A run stopped at step 12 and restarted writes the same tables as the whole run.
  run(split, 12, {"--set", "output.checkpoint.at_end=true"});
  run(split, 24, {"--restart", "latest"});
  for (const char* file : {"spread.csv", "spread_azimuths.csv", "spread_deposit.csv", "deposit_height.csv"}) {
    CAPTURE(file);
    CHECK(wcmps::testing::slurp(whole / file) == wcmps::testing::slurp(split / file));
  }
}

TEST_CASE("geometry 3-D: output.front.section writes the surface in a vertical plane: a chord of the round column") {
  // The column (radius R = 0.02 m, height 0.04 m, on the lattice (k + 1/2) dl) cut by vertical planes
  // along x: through the axis the slice [-dl/2, dl/2) holds the row y = -dl/2, off it the slice
  // around y = 0.018 holds the row y = 0.018. Each row's columns are the lattice x with
  // x^2 + y^2 < R^2, all h0 high at the start; the whole body's profile spans the diameter.
  const OutputTestFolder tmp("geometry_section");
  wcmps::testing::DriverOptions options;
  options.time_limit_s = 600;
  const Real R = 0.02;
  for (const Real y : {-0.5 * dl, 0.018}) {
    CAPTURE(y);
    const fs::path out = tmp / fmt::format("y{}", y);
    const DriverResult r = run_driver(
        {"run", test_scene("geometry/column_in_round_tank.json").string(), "-o", out.string(), "--quiet", "--max-steps",
         "2", "--set", fmt::format("output.front={{\"phase\":\"beads\",\"section\":{}}}", y == 0.018 ? 0.0185 : 0.0)},
        options);
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    const auto index = wcmps::testing::read_csv(out / "profiles" / "section_index.csv");
    REQUIRE(index.rows.size() >= 1);
    CHECK(index.rows.front()[index.column("file")] == "section_000000.csv");
    const auto section = wcmps::testing::read_csv(out / "profiles" / "section_000000.csv");
    const auto whole = wcmps::testing::read_csv(out / "profiles" / "surface_000000.csv");
    int expected = 0;
    Real min_x = R;
    for (int k = -10; k < 10; ++k) {
      const Real x = (k + 0.5) * dl;
      if (x * x + y * y < R * R) ++expected, min_x = std::min(min_x, x);
    }
    CHECK(static_cast<int>(section.rows.size()) == expected);
    CHECK(static_cast<int>(whole.rows.size()) == 10);                                  // the diameter, 2 R / dl columns
    CHECK(std::stol(index.rows.front()[index.column("particles")]) == expected * 10);  // 10 layers
    const Real origin = read_json(out / "resolved_scene.json")["output"]["front"]["origin"].get<Real>();
    CHECK(origin == doctest::Approx(-R));
    // the row's first column, measured from the back of the column as the whole profile's are
    CHECK(std::stod(section.rows.front()[section.column("x")]) == doctest::Approx(min_x - origin));
    for (const auto& row : section.rows) CHECK(std::stod(row[section.column("h")]) == doctest::Approx(0.04));
  }
  // A section is 3-D only, and must lie in the domain.
  const DriverResult flat = run_driver({"check", (fs::path(WCMPS_SOURCE_DIR) / "configs/dam_break.json").string(),
                                        "--set", "output.front.section=0.05"});
  CHECK(flat.exit_code == 2);
  WCMPS_CHECK_CONTAINS(flat.err, "output.front.section: a vertical plane across the flow exists in 3-D only");
  const DriverResult outside = run_driver({"check", test_scene("geometry/column_in_round_tank.json").string(), "--set",
                                           "output.front={\"phase\":\"beads\",\"section\":0.5}"});
  CHECK(outside.exit_code == 2);
  WCMPS_CHECK_CONTAINS(outside.err, "output.front.section: 0.5 m lies outside the domain's y");
}
