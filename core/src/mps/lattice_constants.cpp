// n0 and lambda on the perfect initial lattice.
#include "wcmps/mps/lattice_constants.hpp"

#include <fmt/format.h>

#include <array>
#include <cmath>
#include <stdexcept>

namespace wcmps::mps {

template <int D>
LatticeConstants lattice_constants(const Kernel& kernel, Real spacing) {
  static_assert(D == 2 || D == 3, "wcmps supports D = 2 and D = 3");
  validate(kernel);
  if (!std::isfinite(spacing) || !(spacing > 0)) {
    throw std::invalid_argument(fmt::format("lattice spacing must be finite and > 0, got {}", spacing));
  }
  const Real ratio = kernel.re / spacing;
  if (!(ratio < 1e3)) {
    throw std::invalid_argument(fmt::format("r_e / spacing = {} is unreasonably large for a lattice sum", ratio));
  }
  // Offsets k in [-m, m]^D cover every lattice point closer than r_e.
  const int m = static_cast<int>(std::ceil(ratio)) + 1;
  Real sum_w = 0;
  Real sum_wr2 = 0;
  std::array<int, 3> k{0, 0, 0};
  const int kz_max = (D == 3) ? m : 0;
  for (k[2] = -kz_max; k[2] <= kz_max; ++k[2]) {
    for (k[1] = -m; k[1] <= m; ++k[1]) {
      for (k[0] = -m; k[0] <= m; ++k[0]) {
        if (k[0] == 0 && k[1] == 0 && k[2] == 0) continue;  // j != i
        Real r2 = 0;
        for (int a = 0; a < D; ++a) r2 += Real(k[a]) * Real(k[a]);
        const Real r = spacing * std::sqrt(r2);
        const Real w = kernel(r);
        sum_w += w;
        sum_wr2 += w * r * r;
      }
    }
  }
  if (!(sum_w > 0)) {
    throw std::invalid_argument(fmt::format(
        "r_e = {} does not exceed the lattice spacing {}: a particle has no neighbour, n0 = 0", kernel.re, spacing));
  }
  return LatticeConstants{sum_w, sum_wr2 / sum_w};
}

template LatticeConstants lattice_constants<2>(const Kernel&, Real);
template LatticeConstants lattice_constants<3>(const Kernel&, Real);

}  // namespace wcmps::mps
