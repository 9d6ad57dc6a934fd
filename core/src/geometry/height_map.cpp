// A terrain as a grid of heights (see height_map.hpp; docs/geometry.md, "Height maps").
#include "wcmps/geometry/height_map.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps::geometry {

HeightMap::HeightMap(std::string source, Index columns, Index rows, Real x0, Real y0, Real cell_size,
                     std::vector<Real> heights)
    : source_(std::move(source)),
      columns_(columns),
      rows_(rows),
      x0_(x0),
      y0_(y0),
      cell_(cell_size),
      heights_(std::move(heights)) {
  const auto [lo, hi] = std::minmax_element(heights_.begin(), heights_.end());
  lowest_ = *lo;
  highest_ = *hi;
}

void HeightMap::locate(Real x, Real y, Index& i, Index& j, Real& s, Real& t) const noexcept {
  // Continuous cell-centre coordinates, clamped to the outermost centres (constant beyond them).
  const Real u = std::clamp((x - x0_) / cell_, Real(0), static_cast<Real>(columns_ - 1));
  const Real v = std::clamp((y - y0_) / cell_, Real(0), static_cast<Real>(rows_ - 1));
  i = std::min<Index>(static_cast<Index>(u), std::max<Index>(columns_ - 2, 0));
  j = std::min<Index>(static_cast<Index>(v), std::max<Index>(rows_ - 2, 0));
  s = columns_ > 1 ? u - static_cast<Real>(i) : 0;
  t = rows_ > 1 ? v - static_cast<Real>(j) : 0;
}

// h = (1-s)(1-t) h_ij + s(1-t) h_i+1,j + (1-s)t h_i,j+1 + st h_i+1,j+1 (bilinear).
Real HeightMap::height(Real x, Real y) const noexcept {
  Index i, j;
  Real s, t;
  locate(x, y, i, j, s, t);
  const Index i1 = std::min(i + 1, columns_ - 1), j1 = std::min(j + 1, rows_ - 1);
  return (1 - s) * (1 - t) * at(i, j) + s * (1 - t) * at(i1, j) + (1 - s) * t * at(i, j1) + s * t * at(i1, j1);
}

Real HeightMap::steepest_gradient() const noexcept {
  Real gx = 0, gy = 0;
  for (Index j = 0; j < rows_; ++j)
    for (Index i = 0; i < columns_; ++i) {
      if (i + 1 < columns_) gx = std::max(gx, std::abs(at(i + 1, j) - at(i, j)));
      if (j + 1 < rows_) gy = std::max(gy, std::abs(at(i, j + 1) - at(i, j)));
    }
  return std::hypot(gx, gy) / cell_;
}

Vec<3> HeightMap::normal(Real x, Real y) const noexcept {
  Index i, j;
  Real s, t;
  locate(x, y, i, j, s, t);
  const Index i1 = std::min(i + 1, columns_ - 1), j1 = std::min(j + 1, rows_ - 1);
  // The bilinear patch's slopes (zero beyond the outermost centres, where h is constant).
  const Real u = (x - x0_) / cell_, v = (y - y0_) / cell_;
  const Real last_u = static_cast<Real>(columns_ - 1), last_v = static_cast<Real>(rows_ - 1);
  const bool in_x = u >= 0 && u <= last_u;
  const bool in_y = v >= 0 && v <= last_v;
  const Real hx = in_x ? ((1 - t) * (at(i1, j) - at(i, j)) + t * (at(i1, j1) - at(i, j1))) / cell_ : 0;
  const Real hy = in_y ? ((1 - s) * (at(i, j1) - at(i, j)) + s * (at(i1, j1) - at(i1, j))) / cell_ : 0;
  return Vec<3>(-hx, -hy, 1).normalized();
}

void HeightMap::shift(const Vec<3>& d) noexcept {
  x0_ += d[0];
  y0_ += d[1];
  for (Real& h : heights_) h += d[2];
  lowest_ += d[2];
  highest_ += d[2];
}

}  // namespace wcmps::geometry
