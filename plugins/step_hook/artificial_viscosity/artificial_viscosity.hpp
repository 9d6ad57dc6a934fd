#pragma once
// Artificial viscosity (not in the paper; a step hook a scene turns on): damps the acoustic noise
// of the weakly compressible scheme by a Laplacian-type viscosity acting only on the normal
// relative velocity of approaching pairs (Monaghan's idea, in MPS form):
//   a_i += (2D / (lambda n0)) nu_av sum_j min(0, u_ij . e_ij) e_ij W_ij,  nu_av = alpha_av c0 dl.
// Ghost (wall) particles take part with their ghost velocities.
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <cstdint>
#include <span>

namespace wcmps::hooks {

/// Adds rho_i a_i (a force per unit volume, like the viscous term) to out for phase particles.
template <int D>
void add_artificial_viscosity(const mps::CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const Vec<D>> u,
                              std::span<const Real> rho, std::span<const std::uint8_t> is_phase,
                              const mps::Kernel& kernel, Real n0, Real lambda, Real nu_av, std::span<Vec<D>> out) {
  const Real c = 2.0 * D / (lambda * n0) * nu_av;
  const auto n = static_cast<Index>(x.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!is_phase[ui]) continue;
    Vec<D> sum = Vec<D>::Zero();
    grid.for_each_neighbour(x, i, kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (r <= 0) return;
      const Vec<D> e = d / r;
      const Real approach = (u[static_cast<std::size_t>(j)] - u[ui]).dot(e);
      if (approach < 0) sum += approach * e * kernel(r);
    });
    out[ui] += rho[ui] * c * sum;
  }
}

}  // namespace wcmps::hooks
