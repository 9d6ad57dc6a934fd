// A body's extent, volume and surface from its shape (see body_geometry.hpp; docs/geometry.md).
#include "wcmps/scene/body_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace wcmps {

namespace {

// The two axes of an extruded polygon's plane, in their order.
std::array<int, 2> plane_axes(int extrude_axis) {
  return extrude_axis == 0 ? std::array{1, 2} : extrude_axis == 1 ? std::array{0, 2} : std::array{0, 1};
}

// The polygon's area (shoelace) and perimeter.
std::array<Real, 2> polygon_measures(const std::vector<std::vector<Real>>& v) {
  Real twice_area = 0, perimeter = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    twice_area += p[0] * q[1] - q[0] * p[1];
    perimeter += std::hypot(q[0] - p[0], q[1] - p[1]);
  }
  return {std::abs(twice_area) / 2, perimeter};
}

}  // namespace

BodyExtent body_extent(const BodySpec& b, int dim) {
  const auto D = static_cast<std::size_t>(dim);
  BodyExtent e{std::vector<Real>(D), std::vector<Real>(D)};
  switch (b.shape) {
    case BodyShape::box: return {b.min, b.max};
    case BodyShape::polygon:
    case BodyShape::extruded_polygon: {
      std::array<int, 2> axes = b.shape == BodyShape::polygon ? std::array{0, 1} : plane_axes(b.extrude_axis);
      for (int k = 0; k < 2; ++k) {
        const auto a = static_cast<std::size_t>(axes[static_cast<std::size_t>(k)]);
        e.lower[a] = e.upper[a] = b.vertices.front()[static_cast<std::size_t>(k)];
        for (const auto& v : b.vertices) {
          e.lower[a] = std::min(e.lower[a], v[static_cast<std::size_t>(k)]);
          e.upper[a] = std::max(e.upper[a], v[static_cast<std::size_t>(k)]);
        }
      }
      if (b.shape == BodyShape::extruded_polygon) {
        const auto a = static_cast<std::size_t>(b.extrude_axis);
        e.lower[a] = b.extrude_from, e.upper[a] = b.extrude_to;
      }
      return e;
    }
    case BodyShape::sphere:
      for (std::size_t a = 0; a < D; ++a) e.lower[a] = b.centre[a] - b.radius, e.upper[a] = b.centre[a] + b.radius;
      return e;
    case BodyShape::cylinder:
      // Along each axis: the axis segment's span, widened by the radius of the end discs' projection.
      for (std::size_t a = 0; a < D; ++a) {
        const Real along = b.height * b.axis[a], r = b.radius * std::sqrt(std::max<Real>(0, 1 - b.axis[a] * b.axis[a]));
        e.lower[a] = b.centre[a] + std::min<Real>(0, along) - r;
        e.upper[a] = b.centre[a] + std::max<Real>(0, along) + r;
      }
      return e;
    case BodyShape::stl: {
      const Vec<3> lo = b.mesh->lower(), hi = b.mesh->upper();
      for (std::size_t a = 0; a < D; ++a) e.lower[a] = lo[static_cast<int>(a)], e.upper[a] = hi[static_cast<int>(a)];
      return e;
    }
  }
  return e;
}

Real body_volume(const BodySpec& b, int dim) {
  const Real pi = std::numbers::pi;
  switch (b.shape) {
    case BodyShape::box: {
      Real v = 1;
      for (int a = 0; a < dim; ++a) v *= b.max[static_cast<std::size_t>(a)] - b.min[static_cast<std::size_t>(a)];
      return v;
    }
    case BodyShape::polygon: return polygon_measures(b.vertices)[0];
    case BodyShape::extruded_polygon: return polygon_measures(b.vertices)[0] * (b.extrude_to - b.extrude_from);
    case BodyShape::sphere: return dim == 2 ? pi * b.radius * b.radius : 4 * pi / 3 * b.radius * b.radius * b.radius;
    case BodyShape::cylinder: return pi * b.radius * b.radius * b.height;
    case BodyShape::stl: return b.mesh->signed_volume();
  }
  return 0;
}

Real body_surface(const BodySpec& b, int dim) {
  const Real pi = std::numbers::pi;
  switch (b.shape) {
    case BodyShape::box: {
      Real s = 0;
      for (int a = 0; a < dim; ++a) {
        Real face = 1;
        for (int c = 0; c < dim; ++c)
          if (c != a) face *= b.max[static_cast<std::size_t>(c)] - b.min[static_cast<std::size_t>(c)];
        s += 2 * face;
      }
      return s;
    }
    case BodyShape::polygon: return polygon_measures(b.vertices)[1];
    case BodyShape::extruded_polygon: {
      const auto m = polygon_measures(b.vertices);
      return m[1] * (b.extrude_to - b.extrude_from) + 2 * m[0];
    }
    case BodyShape::sphere: return dim == 2 ? 2 * pi * b.radius : 4 * pi * b.radius * b.radius;
    case BodyShape::cylinder: return 2 * pi * b.radius * (b.height + b.radius);
    case BodyShape::stl: {
      Real s = 0;
      for (std::size_t t = 0; t < b.mesh->triangles.size(); ++t) s += b.mesh->area_normal(t).norm() / 2;
      return s;
    }
  }
  return 0;
}

}  // namespace wcmps
