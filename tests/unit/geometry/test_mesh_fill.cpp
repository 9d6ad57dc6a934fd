// The lattice points inside a closed surface (geometry/mesh_fill) and of each body shape
// (simulation/body_points), against closed forms: a box's count exactly, a cylinder's and a
// sphere's volume over dl^3 within the lattice's surface error.
#include <doctest/doctest.h>

#include "geometry_test_support.hpp"
#include "wcmps/geometry/mesh_fill.hpp"
#include "wcmps/geometry/triangle_mesh.hpp"
#include "wcmps/mps/lattice.hpp"
#include "wcmps/simulation/body_points.hpp"

#include <numbers>
#include <set>
#include <tuple>

using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::testing;

namespace {

wcmps::geometry::TriangleMesh mesh_of(const std::vector<Triangle>& tris) {
  wcmps::geometry::TriangleMesh m;
  m.source = "test";
  for (const Triangle& t : tris) {
    std::array<std::size_t, 3> idx{};
    for (int k = 0; k < 3; ++k) {
      std::size_t i = 0;
      while (i < m.vertices.size() && m.vertices[i] != t[static_cast<std::size_t>(k)]) ++i;
      if (i == m.vertices.size()) m.vertices.push_back(t[static_cast<std::size_t>(k)]);
      idx[static_cast<std::size_t>(k)] = i;
    }
    m.triangles.push_back(idx);
    m.stored_normals.push_back(Vec<3>::Zero());
  }
  return m;
}

// A lattice count against the closed form: the lattice misses or adds at most about half a layer
// of the surface, S / dl^(D-1) / 2 points, besides V / dl^D.
bool near_volume(std::size_t n, Real volume, Real surface, Real dl, int dim) {
  return std::abs(static_cast<Real>(n) - volume / std::pow(dl, dim)) <= 0.5 * surface / std::pow(dl, dim - 1);
}

}  // namespace

TEST_CASE("mesh fill: a box surface holds exactly the lattice points of the box, even with faces on lattice planes") {
  const Real dl = 0.01;
  // Faces between lattice planes, and faces exactly on them (x = (k + 1/2) dl): the tie-break
  // gives each point on a face to one side only, so the count is the half-open box's [lo, hi).
  for (const auto& [lo, hi] : {std::pair{Vec<3>(0.003, -0.017, 0.02), Vec<3>(0.051, 0.033, 0.097)},
                               std::pair{Vec<3>(0.005, 0.005, 0.005), Vec<3>(0.055, 0.035, 0.025)}}) {
    const auto pts = wcmps::geometry::lattice_points_in_mesh(mesh_of(box_triangles(lo, hi)), dl);
    std::set<std::tuple<long, long, long>> unique;
    for (const auto& x : pts)
      unique.emplace(std::lround(x[0] / dl * 2), std::lround(x[1] / dl * 2), std::lround(x[2] / dl * 2));
    CHECK(unique.size() == pts.size());  // no point twice
    CHECK(pts.size() == wcmps::mps::lattice_points_in_box<3>(lo, hi, dl).size());
  }
}

TEST_CASE("mesh fill: a faceted cylinder holds its volume over dl^3, every point inside it") {
  const Real dl = 0.004, r = 0.05, h = 0.08;
  const Vec<3> c(0.0, 0.0, 0.0);
  const auto mesh = mesh_of(cylinder_triangles(c, r, h, 96));
  const auto pts = wcmps::geometry::lattice_points_in_mesh(mesh, dl);
  CHECK(near_volume(pts.size(), std::numbers::pi * r * r * h, 2 * std::numbers::pi * r * (h + r), dl, 3));
  for (const auto& x : pts) {
    CHECK(std::hypot(x[0], x[1]) < r);
    CHECK(x[2] > 0);
    CHECK(x[2] < h);
  }
}

TEST_CASE("body points: sphere, cylinder and extruded polygon against their volumes, the cylinder's axis any way") {
  const Real dl = 0.005;
  wcmps::BodySpec sphere;
  sphere.shape = wcmps::BodyShape::sphere;
  sphere.centre = {0.1, 0.1, 0.1};
  sphere.radius = 0.06;
  const auto s = wcmps::body_lattice_points<3>(sphere, dl);
  const Real pi = std::numbers::pi;
  CHECK(near_volume(s.size(), 4.0 / 3 * pi * std::pow(0.06, 3), 4 * pi * 0.06 * 0.06, dl, 3));
  for (const auto& x : s) CHECK((x - Vec<3>(0.1, 0.1, 0.1)).norm() < 0.06);

  wcmps::BodySpec disc = sphere;  // a sphere in 2-D is a disc
  disc.centre = {0.1, 0.1};
  const auto d = wcmps::body_lattice_points<2>(disc, dl);
  CHECK(near_volume(d.size(), pi * 0.06 * 0.06, 2 * pi * 0.06, dl, 2));

  // The same cylinder upright and lying along x holds the same count (the lattice is the same each way).
  wcmps::BodySpec up;
  up.shape = wcmps::BodyShape::cylinder;
  up.centre = {0.0, 0.0, 0.0};
  up.axis = {0, 0, 1};
  up.radius = 0.04;
  up.height = 0.1;
  wcmps::BodySpec lying = up;
  lying.axis = {1, 0, 0};
  const auto a = wcmps::body_lattice_points<3>(up, dl), b = wcmps::body_lattice_points<3>(lying, dl);
  CHECK(a.size() == b.size());
  CHECK(near_volume(a.size(), pi * 0.04 * 0.04 * 0.1, 2 * pi * 0.04 * (0.1 + 0.04), dl, 3));
  for (const auto& x : b) CHECK(std::hypot(x[1], x[2]) < 0.04);

  // A right triangle in x-z (legs 0.1 and 0.05) extruded 0.04 along y: 0.1 x 0.05 / 2 x 0.04.
  wcmps::BodySpec wedge;
  wedge.shape = wcmps::BodyShape::extruded_polygon;
  wedge.extrude_axis = 1;
  wedge.extrude_from = 0.0;
  wedge.extrude_to = 0.04;
  wedge.vertices = {{0.0, 0.0}, {0.1, 0.0}, {0.0, 0.05}};
  const auto w = wcmps::body_lattice_points<3>(wedge, dl);
  CHECK(near_volume(w.size(), 0.1 * 0.05 / 2 * 0.04, (0.1 + 0.05 + std::hypot(0.1, 0.05)) * 0.04 + 0.1 * 0.05, dl, 3));
  for (const auto& x : w) {
    CHECK(x[1] > 0);
    CHECK(x[1] < 0.04);
    CHECK(x[2] < 0.05 * (1 - x[0] / 0.1));  // below the hypotenuse
  }
}
