#pragma once
// Shared helpers of the MPS tests: perfect lattices and a grid around them.
#include <array>
#include <vector>

#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"

namespace wcmps::mps::test {

/// A perfect square (cubic) lattice of count[0] x ... points with the given spacing; point k
/// (axis 0 fastest) is origin + spacing * (k0, k1[, k2]).
template <int D>
std::vector<Vec<D>> make_lattice(const std::array<int, D>& count, Real spacing, const Vec<D>& origin) {
  std::vector<Vec<D>> x;
  int total = 1;
  for (int a = 0; a < D; ++a) total *= count[a];
  x.reserve(static_cast<std::size_t>(total));
  for (int k = 0; k < total; ++k) {
    int rest = k;
    Vec<D> p = origin;
    for (int a = 0; a < D; ++a) {
      p[a] += spacing * Real(rest % count[a]);
      rest /= count[a];
    }
    x.push_back(p);
  }
  return x;
}

/// The lattice index of integer coordinates c (axis 0 fastest).
template <int D>
std::size_t lattice_index(const std::array<int, D>& count, const std::array<int, D>& c) {
  std::size_t k = 0;
  for (int a = D - 1; a >= 0; --a) k = k * static_cast<std::size_t>(count[a]) + static_cast<std::size_t>(c[a]);
  return k;
}

/// A non-periodic grid whose box holds the points with a margin, cell size = re.
template <int D>
CellGrid<D> grid_around(const std::vector<Vec<D>>& x, Real re) {
  Vec<D> lo = x.front();
  Vec<D> hi = x.front();
  for (const auto& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec<D> margin = Vec<D>::Constant(0.5 * re);
  CellGrid<D> grid(lo - margin, hi + margin, re);
  grid.build(x);
  return grid;
}

}  // namespace wcmps::mps::test
