// Triangulated surfaces and their checks (see triangle_mesh.hpp; docs/geometry.md).
#include "wcmps/geometry/triangle_mesh.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <map>
#include <utility>

namespace wcmps::geometry {

Vec<3> TriangleMesh::area_normal(std::size_t t) const {
  const Vec<3> a = corner(t, 0), b = corner(t, 1), c = corner(t, 2);
  return (b - a).cross(c - a);
}

Vec<3> TriangleMesh::lower() const {
  Vec<3> lo = Vec<3>::Constant(std::numeric_limits<Real>::infinity());
  for (const Vec<3>& v : vertices) lo = lo.cwiseMin(v);
  return lo;
}

Vec<3> TriangleMesh::upper() const {
  Vec<3> hi = Vec<3>::Constant(-std::numeric_limits<Real>::infinity());
  for (const Vec<3>& v : vertices) hi = hi.cwiseMax(v);
  return hi;
}

// V = 1/6 sum over triangles of a . (b x c) (the divergence theorem over the closed surface).
Real TriangleMesh::signed_volume() const {
  Real v = 0;
  for (std::size_t t = 0; t < triangles.size(); ++t) v += corner(t, 0).dot(corner(t, 1).cross(corner(t, 2)));
  return v / 6;
}

void TriangleMesh::transform(Real s, const Vec<3>& t) {
  for (Vec<3>& v : vertices) v = s * v + t;
}

namespace {

std::string show(const Vec<3>& v) { return fmt::format("({:.6g}, {:.6g}, {:.6g})", v[0], v[1], v[2]); }

// Degenerate triangles: two corners welded together, or no area next to the size of the mesh.
void check_triangles(const TriangleMesh& m, const std::string& key) {
  const Real size = (m.upper() - m.lower()).norm();
  for (std::size_t t = 0; t < m.triangles.size(); ++t) {
    const auto& tri = m.triangles[t];
    const Real area2 = m.area_normal(t).norm();
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2] || !(area2 > 1e-14 * size * size))
      throw InputError(fmt::format(
          "{}: {}: triangle {} is degenerate (corners {}, {}, {}: no area); expected triangles with three distinct "
          "corners not on one line",
          key, m.source, t + 1, show(m.corner(t, 0)), show(m.corner(t, 1)), show(m.corner(t, 2))));
    const Vec<3>& n = m.stored_normals[t];
    if (n.squaredNorm() > 0 && n.dot(m.area_normal(t)) < 0)
      throw InputError(fmt::format(
          "{}: {}: triangle {} has an inverted normal: its stored normal {} points against the normal {} of its "
          "corners' order (counter-clockwise seen from outside); expected the two to agree (reverse the triangle's "
          "corners or its normal)",
          key, m.source, t + 1, show(n), show(m.area_normal(t).normalized())));
  }
}

// Each undirected edge with the triangles along it and the direction each runs it (+1: from the
// lower vertex index to the higher).
std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, int>>> edges_of(
    const TriangleMesh& m) {
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::pair<std::size_t, int>>> edges;
  for (std::size_t t = 0; t < m.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = m.triangles[t][static_cast<std::size_t>(k)],
                        b = m.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      edges[{std::min(a, b), std::max(a, b)}].emplace_back(t, a < b ? 1 : -1);
    }
  return edges;
}

void check_edges(const TriangleMesh& m, const std::string& key) {
  for (const auto& [edge, uses] : edges_of(m)) {
    const std::string where =
        fmt::format("the edge {} - {}", show(m.vertices[edge.first]), show(m.vertices[edge.second]));
    if (uses.size() > 2)
      throw InputError(fmt::format(
          "{}: {}: {} is shared by {} triangles ({}, {}, {}, ...); expected at most two triangles along an edge (a "
          "surface, not a fan of sheets)",
          key, m.source, where, uses.size(), uses[0].first + 1, uses[1].first + 1, uses[2].first + 1));
    if (uses.size() == 1)
      throw InputError(fmt::format(
          "{}: {}: the surface is not closed: {} of triangle {} borders no other triangle (a hole or a gap); "
          "expected a closed surface, every edge shared by two triangles, to fill a body",
          key, m.source, where, uses[0].first + 1));
    if (uses.size() == 2 && uses[0].second == uses[1].second)
      throw InputError(fmt::format(
          "{}: {}: triangles {} and {} are wound in opposite senses ({} runs the same way in both): one of them has "
          "inverted normals; expected every triangle counter-clockwise seen from the same side",
          key, m.source, uses[0].first + 1, uses[1].first + 1, where));
  }
}

}  // namespace

void check_closed_surface(const TriangleMesh& m, const std::string& key) {
  if (m.triangles.size() < 4)
    throw InputError(fmt::format("{}: {}: {} triangles cannot close a surface; expected at least 4", key, m.source,
                                 m.triangles.size()));
  check_triangles(m, key);
  check_edges(m, key);
  const Real v = m.signed_volume();
  if (!(v > 0))
    throw InputError(fmt::format(
        "{}: {}: the surface's normals point inward (its enclosed volume computes to {:.6g} m^3 with the triangles' "
        "winding); expected the corners of every triangle counter-clockwise seen from outside: reverse them all",
        key, m.source, v));
}

}  // namespace wcmps::geometry
