#pragma once
// A triangulated surface in 3-D (docs/geometry.md): the vertices welded where they coincide
// exactly (an STL file repeats each vertex once per triangle), the triangles as three vertex
// indices in the file's order, whose winding (counter-clockwise seen from outside, the right-hand
// rule) gives the outward normal. Bodies are filled from a closed surface.
#include "wcmps/base/real.hpp"

#include <Eigen/Geometry>  // cross products

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace wcmps::geometry {

struct TriangleMesh {
  std::string source;            // the file it was read from, for messages
  std::vector<Vec<3>> vertices;  // welded
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<Vec<3>> stored_normals;  // the file's normal per triangle (zero when the file gives none)

  Vec<3> corner(std::size_t t, int k) const { return vertices[triangles[t][static_cast<std::size_t>(k)]]; }
  /// The triangle's normal from its winding, (b - a) x (c - a), not normalised (twice its area long).
  Vec<3> area_normal(std::size_t t) const;
  Vec<3> lower() const;  // bounding box
  Vec<3> upper() const;
  /// The enclosed volume by the divergence theorem (positive for a closed surface with outward normals).
  Real signed_volume() const;
  /// Scales every vertex by s about the origin, then shifts it by t.
  void transform(Real s, const Vec<3>& t);
};

/// Checks what a body needs of its surface, naming the file and the triangle (counted from 1, as a
/// reader of the file counts facets): no degenerate triangle, every edge shared by exactly two
/// triangles that run along it in opposite directions (closed and consistently wound), the stored
/// normals agreeing with the winding, and a positive enclosed volume (normals outward). Throws
/// InputError otherwise, prefixed with `key`.
void check_closed_surface(const TriangleMesh& mesh, const std::string& key);

}  // namespace wcmps::geometry
