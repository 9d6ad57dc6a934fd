// STL reading and the checks of a surface (geometry/stl_file, geometry/triangle_mesh): both
// encodings give the same welded mesh, the enclosed volume is the closed form, and each defect a
// body cannot have is refused naming the file and the triangle.
#include <doctest/doctest.h>

#include "geometry_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/geometry/stl_file.hpp"

#include <numbers>

using wcmps::Real;
using wcmps::Vec;
using wcmps::geometry::check_closed_surface;
using wcmps::geometry::read_stl;
using namespace wcmps::testing;

TEST_CASE("stl: binary and ASCII files give the same welded closed mesh, its volume the box's") {
  const OutputTestFolder tmp("stl_read");
  const auto box = box_triangles(Vec<3>(0, 0, 0), Vec<3>(0.5, 0.25, 0.125));
  write_binary_stl(tmp / "box.stl", box);
  write_ascii_stl(tmp / "box_ascii.stl", box);
  for (const char* name : {"box.stl", "box_ascii.stl"}) {
    const auto mesh = read_stl(tmp / name, "bodies[0].file");
    CHECK(mesh.triangles.size() == 12);
    CHECK(mesh.vertices.size() == 8);  // welded: 36 corners in the file
    CHECK_NOTHROW(check_closed_surface(mesh, "key"));
    CHECK(mesh.signed_volume() == doctest::Approx(0.5 * 0.25 * 0.125).epsilon(1e-12));
  }
}

TEST_CASE("stl: a faceted cylinder encloses the volume of its polygonal prism") {
  const OutputTestFolder tmp("stl_cyl");
  const int n = 48;
  write_binary_stl(tmp / "c.stl", cylinder_triangles(Vec<3>(0.1, 0.2, 0.3), 0.05, 0.2, n));
  const auto mesh = read_stl(tmp / "c.stl", "k");
  CHECK_NOTHROW(check_closed_surface(mesh, "k"));
  // The n-gon's area n/2 r^2 sin(2 pi / n) times the height (float coordinates: 1e-6).
  const Real prism = n / 2.0 * 0.05 * 0.05 * std::sin(2 * std::numbers::pi / n) * 0.2;
  CHECK(mesh.signed_volume() == doctest::Approx(prism).epsilon(1e-6));
}

TEST_CASE("stl: surfaces a body cannot be filled from are refused naming the file and the triangle") {
  const OutputTestFolder tmp("stl_bad");
  auto box = box_triangles(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1));
  auto refuse = [&](const std::vector<Triangle>& tris, const char* name) {
    write_binary_stl(tmp / name, tris);
    return input_error_of([&] { check_closed_surface(read_stl(tmp / name, "bodies[2].file"), "bodies[2].file"); });
  };
  // A hole: one triangle missing.
  auto open = box;
  open.pop_back();
  std::string msg = refuse(open, "open.stl");
  WCMPS_CHECK_CONTAINS(msg, "bodies[2].file");
  WCMPS_CHECK_CONTAINS(msg, "open.stl");
  WCMPS_CHECK_CONTAINS(msg, "not closed");
  // Every triangle reversed: closed, but the normals point inward.
  auto inverted = box;
  for (auto& t : inverted) std::swap(t[1], t[2]);
  WCMPS_CHECK_CONTAINS(refuse(inverted, "inverted.stl"), "normals point inward");
  // One triangle reversed: its neighbours disagree with it.
  auto mixed = box;
  std::swap(mixed[4][1], mixed[4][2]);
  msg = refuse(mixed, "mixed.stl");
  WCMPS_CHECK_CONTAINS(msg, "wound in opposite senses");
  WCMPS_CHECK_CONTAINS(msg, " 5");  // the fifth triangle of the file
  // A degenerate triangle (all three corners on a line) added as a sliver.
  auto sliver = box;
  sliver.push_back({Vec<3>(0, 0, 0), Vec<3>(0.5, 0, 0), Vec<3>(1, 0, 0)});
  msg = refuse(sliver, "sliver.stl");
  WCMPS_CHECK_CONTAINS(msg, "triangle 13 is degenerate");
  // A stored normal against the winding.
  write_binary_stl(tmp / "n.stl", box);
  {
    std::fstream f(tmp / "n.stl", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(84);                         // the first triangle's normal
    const float flipped[3] = {0, 0, 1};  // its winding's normal is (0, 0, -1)
    f.write(reinterpret_cast<const char*>(flipped), sizeof flipped);
  }
  msg = input_error_of([&] { check_closed_surface(read_stl(tmp / "n.stl", "k"), "k"); });
  WCMPS_CHECK_CONTAINS(msg, "triangle 1 has an inverted normal");
}

TEST_CASE("stl: files that are not STL are refused by their size or their first word") {
  const OutputTestFolder tmp("stl_files");
  write_text_file(tmp / "text.stl", "hello\n");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)read_stl(tmp / "text.stl", "k"); }), "neither a binary STL");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)read_stl(tmp / "none.stl", "k"); }), "no such file");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)read_stl(tmp.path(), "k"); }), "not a regular file");
  write_text_file(tmp / "cut.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)read_stl(tmp / "cut.stl", "k"); }), "ends before 'endsolid'");
  write_text_file(tmp / "nan.stl",
                  "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 nan\n   vertex 1 0 0\n   vertex 0 1 0\n"
                  "  endloop\n endfacet\nendsolid x\n");
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)read_stl(tmp / "nan.stl", "k"); }), "nan.stl:4");
}
