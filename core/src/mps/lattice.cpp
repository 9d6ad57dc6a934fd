// Lattice points of boxes and polygons (see lattice.hpp).
#include "wcmps/mps/lattice.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace wcmps::mps {

namespace {
// The first and last k per axis with min <= (k + 1/2) dl < max (rounding at the ends as one).
Real first_index(Real min, Real dl) { return std::ceil((min - 1e-9 * dl) / dl - 0.5); }
Real last_index(Real max, Real dl) { return std::ceil((max - 1e-9 * dl) / dl - 0.5) - 1; }
}  // namespace

template <int D>
double lattice_count_in_box(const Vec<D>& min, const Vec<D>& max, Real dl) {
  double n = 1;
  for (int a = 0; a < D; ++a)
    n *= std::max(0.0, static_cast<double>(last_index(max[a], dl) - first_index(min[a], dl) + 1));
  return n;
}

template <int D>
std::vector<Vec<D>> lattice_points_in_box(const Vec<D>& min, const Vec<D>& max, Real dl) {
  std::array<Index, D> lo{}, hi{};
  for (int a = 0; a < D; ++a) {
    lo[a] = static_cast<Index>(first_index(min[a], dl));
    hi[a] = static_cast<Index>(last_index(max[a], dl));  // last k with (k+1/2)dl < max
  }
  std::vector<Vec<D>> out;
  std::array<Index, D> k = lo;
  for (int a = 0; a < D; ++a)
    if (hi[a] < lo[a]) return out;
  while (true) {
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = (static_cast<Real>(k[a]) + 0.5) * dl;
    out.push_back(x);
    int a = 0;
    while (a < D && ++k[a] > hi[a]) {
      k[a] = lo[a];
      ++a;
    }
    if (a == D) break;
  }
  return out;
}

std::vector<Vec<2>> lattice_points_in_polygon(const std::vector<std::vector<Real>>& v, Real dl) {
  Vec<2> lo(v[0][0], v[0][1]), hi = lo;
  for (const auto& p : v) {
    lo = lo.cwiseMin(Vec<2>(p[0], p[1]));
    hi = hi.cwiseMax(Vec<2>(p[0], p[1]));
  }
  std::vector<Vec<2>> out;
  for (const Vec<2>& x : lattice_points_in_box<2>(lo, hi, dl)) {
    bool inside = false;  // even-odd crossing rule
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const Real xi = v[i][0], yi = v[i][1], xj = v[j][0], yj = v[j][1];
      if ((yi > x[1]) != (yj > x[1]) && x[0] < (xj - xi) * (x[1] - yi) / (yj - yi) + xi) inside = !inside;
    }
    if (inside) out.push_back(x);
  }
  return out;
}

template std::vector<Vec<1>> lattice_points_in_box<1>(const Vec<1>&, const Vec<1>&, Real);
template std::vector<Vec<2>> lattice_points_in_box<2>(const Vec<2>&, const Vec<2>&, Real);
template std::vector<Vec<3>> lattice_points_in_box<3>(const Vec<3>&, const Vec<3>&, Real);
template double lattice_count_in_box<2>(const Vec<2>&, const Vec<2>&, Real);
template double lattice_count_in_box<3>(const Vec<3>&, const Vec<3>&, Real);

}  // namespace wcmps::mps
