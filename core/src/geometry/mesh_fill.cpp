// The lattice points inside a closed triangulated surface (see mesh_fill.hpp; docs/geometry.md,
// "Filling a surface").
#include "wcmps/geometry/mesh_fill.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace wcmps::geometry {

namespace {

// orient2d of (a, b, p) in the x-y plane, with the edge's ends in a fixed order (the lower by x,
// then y, first) so that two triangles sharing the edge compute the same number; zero is broken as
// if p were moved up by e and right by e^2 (a consistent tie-break: a ray through an edge or a
// vertex belongs to exactly one of the triangles that meet there).
int edge_side(const Vec<3>& a, const Vec<3>& b, Real px, Real py) {
  const bool swap = b[0] < a[0] || (b[0] == a[0] && b[1] < a[1]);
  const Vec<3>& lo = swap ? b : a;
  const Vec<3>& hi = swap ? a : b;
  const Real s = (hi[0] - lo[0]) * (py - lo[1]) - (hi[1] - lo[1]) * (px - lo[0]);
  int side = s > 0 ? 1 : s < 0 ? -1 : (hi[0] > lo[0] ? 1 : -1);
  return swap ? -side : side;
}

// Where the vertical line through (px, py) crosses triangle t: its height and +1 where the ray
// going up enters the solid (the normal points down), -1 where it leaves; 0: it misses.
std::pair<Real, int> vertical_crossing(const TriangleMesh& m, std::size_t t, Real px, Real py) {
  const Vec<3> a = m.corner(t, 0), b = m.corner(t, 1), c = m.corner(t, 2);
  const Vec<3> n = (b - a).cross(c - a);
  if (n[2] == 0) return {0, 0};               // vertical: seen edge-on
  const int orientation = n[2] > 0 ? 1 : -1;  // counter-clockwise in x-y when the normal points up
  if (edge_side(a, b, px, py) != orientation || edge_side(b, c, px, py) != orientation ||
      edge_side(c, a, px, py) != orientation)
    return {0, 0};
  const Real z = a[2] - (n[0] * (px - a[0]) + n[1] * (py - a[1])) / n[2];  // on the triangle's plane
  return {z, n[2] < 0 ? 1 : -1};
}

// The triangles binned by their x-y bounding box on a grid of columns.
struct ColumnBins {
  Vec<3> lo;
  Real size = 1;
  Index nx = 1, ny = 1;
  std::vector<std::vector<std::size_t>> bins;

  ColumnBins(const TriangleMesh& m, Real spacing) : lo(m.lower()) {
    const Vec<3> ext = m.upper() - lo;
    // About four triangles per bin, never finer than the spacing nor more than 2^20 bins.
    const Real area = ext[0] * ext[1], triangles = static_cast<Real>(m.triangles.size());
    size = std::max({spacing, std::sqrt(area / std::max<Real>(1, triangles / 4)), std::sqrt(area / Real(1 << 20))});
    nx = std::max<Index>(1, static_cast<Index>(ext[0] / size) + 1);
    ny = std::max<Index>(1, static_cast<Index>(ext[1] / size) + 1);
    bins.resize(static_cast<std::size_t>(nx * ny));
    for (std::size_t t = 0; t < m.triangles.size(); ++t) {
      Vec<3> a = m.corner(t, 0), b = a;
      for (int k = 1; k < 3; ++k) a = a.cwiseMin(m.corner(t, k)), b = b.cwiseMax(m.corner(t, k));
      const Index i0 = cell(a[0] - lo[0], nx), i1 = cell(b[0] - lo[0], nx);
      const Index j0 = cell(a[1] - lo[1], ny), j1 = cell(b[1] - lo[1], ny);
      for (Index j = j0; j <= j1; ++j)
        for (Index i = i0; i <= i1; ++i) bins[static_cast<std::size_t>(j * nx + i)].push_back(t);
    }
  }
  Index cell(Real d, Index n) const { return std::clamp<Index>(static_cast<Index>(std::floor(d / size)), 0, n - 1); }
  const std::vector<std::size_t>& at(Real px, Real py) const {
    return bins[static_cast<std::size_t>(cell(py - lo[1], ny) * nx + cell(px - lo[0], nx))];
  }
};

// The crossings of the vertical line through (px, py), sorted by height.
std::vector<std::pair<Real, int>> crossings(const TriangleMesh& m, const ColumnBins& bins, Real px, Real py) {
  std::vector<std::pair<Real, int>> out;
  for (const std::size_t t : bins.at(px, py)) {
    const auto c = vertical_crossing(m, t, px, py);
    if (c.second != 0) out.push_back(c);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<Vec<3>> lattice_points_in_mesh(const TriangleMesh& m, Real dl) {
  std::vector<Vec<3>> out;
  if (m.triangles.empty()) return out;
  const ColumnBins bins(m, dl);
  const Vec<3> lo = m.lower(), hi = m.upper();
  auto first = [&](Real x) { return static_cast<Index>(std::ceil(x / dl - 0.5)); };
  for (Index j = first(lo[1]); (static_cast<Real>(j) + 0.5) * dl <= hi[1]; ++j)
    for (Index i = first(lo[0]); (static_cast<Real>(i) + 0.5) * dl <= hi[0]; ++i) {
      const Real px = (static_cast<Real>(i) + 0.5) * dl, py = (static_cast<Real>(j) + 0.5) * dl;
      const auto cross = crossings(m, bins, px, py);
      int winding = 0;
      for (std::size_t c = 0; c + 1 < cross.size(); ++c) {
        winding += cross[c].second;
        if (winding <= 0) continue;
        // The lattice points from this crossing up to the next, half-open as a box's [lo, hi).
        for (Index k = first(cross[c].first); (static_cast<Real>(k) + 0.5) * dl < cross[c + 1].first; ++k)
          out.emplace_back(px, py, (static_cast<Real>(k) + 0.5) * dl);
      }
    }
  return out;
}

}  // namespace wcmps::geometry
