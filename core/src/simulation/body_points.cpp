// The lattice points of a body (see body_points.hpp; docs/geometry.md, "Bodies").
#include "wcmps/simulation/body_points.hpp"

#include "wcmps/geometry/mesh_fill.hpp"
#include "wcmps/mps/lattice.hpp"
#include "wcmps/scene/body_geometry.hpp"

namespace wcmps {

namespace {

// The lattice points of the body's bounding box that `inside` keeps.
template <int D, class Inside>
std::vector<Vec<D>> points_of_extent(const BodySpec& body, Real dl, Inside inside) {
  const BodyExtent e = body_extent(body, D);
  std::vector<Vec<D>> out;
  for (const Vec<D>& x : mps::lattice_points_in_box<D>(to_vec<D>(e.lower), to_vec<D>(e.upper), dl))
    if (inside(x)) out.push_back(x);
  return out;
}

}  // namespace

template <int D>
std::vector<Vec<D>> body_lattice_points(const BodySpec& body, Real dl) {
  switch (body.shape) {
    case BodyShape::box: return mps::lattice_points_in_box<D>(to_vec<D>(body.min), to_vec<D>(body.max), dl);
    case BodyShape::polygon:
      if constexpr (D == 2) return mps::lattice_points_in_polygon(body.vertices, dl);
      break;
    case BodyShape::sphere: {
      const Vec<D> c = to_vec<D>(body.centre);
      return points_of_extent<D>(body, dl,
                                 [&](const Vec<D>& x) { return (x - c).squaredNorm() < body.radius * body.radius; });
    }
    case BodyShape::cylinder:
      if constexpr (D == 3) {
        // 0 <= (x - c) . a < h and |(x - c) - ((x - c) . a) a| < r.
        const Vec<3> c = to_vec<3>(body.centre), a = to_vec<3>(body.axis);
        return points_of_extent<D>(body, dl, [&](const Vec<3>& x) {
          const Vec<3> d = x - c;
          const Real along = d.dot(a);
          return along >= 0 && along < body.height && (d - along * a).squaredNorm() < body.radius * body.radius;
        });
      }
      break;
    case BodyShape::extruded_polygon:
      if constexpr (D == 3) {
        // The 2-D polygon's lattice points in the plane of the other two axes, repeated along the axis.
        const int e = body.extrude_axis;
        const int p = e == 0 ? 1 : 0, q = e == 2 ? 1 : 2;
        const std::vector<Vec<2>> section = mps::lattice_points_in_polygon(body.vertices, dl);
        Vec<1> lo, hi;
        lo[0] = body.extrude_from, hi[0] = body.extrude_to;
        std::vector<Vec<3>> out;
        for (const Vec<1>& s : mps::lattice_points_in_box<1>(lo, hi, dl))
          for (const Vec<2>& y : section) {
            Vec<3> x;
            x[e] = s[0], x[p] = y[0], x[q] = y[1];
            out.push_back(x);
          }
        return out;
      }
      break;
    case BodyShape::stl:
      if constexpr (D == 3) return geometry::lattice_points_in_mesh(*body.mesh, dl);
      break;
  }
  return {};  // a shape of another dimension: the scene refused it
}

template std::vector<Vec<2>> body_lattice_points<2>(const BodySpec&, Real);
template std::vector<Vec<3>> body_lattice_points<3>(const BodySpec&, Real);

}  // namespace wcmps
