#pragma once
// The lattice points inside a closed triangulated surface (docs/geometry.md, "Filling a surface").
#include "wcmps/geometry/triangle_mesh.hpp"

#include <vector>

namespace wcmps::geometry {

/// Lattice points x = (k + 1/2) dl inside the closed, outward-wound `mesh`, by vertical rays: each
/// lattice column crosses the triangles above it, and a point is inside where the winding number
/// (entries minus exits below it) is positive. A ray through an edge or a vertex is given to exactly
/// one of the triangles that meet there (a fixed tie-break), so no point is counted twice; a point
/// on a face belongs to the body where the face is its lower, western or southern one (half-open,
/// as a box [lo, hi) is).
std::vector<Vec<3>> lattice_points_in_mesh(const TriangleMesh& mesh, Real spacing);

}  // namespace wcmps::geometry
