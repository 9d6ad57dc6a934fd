// Artificial viscosity on approaching pairs (see artificial_viscosity.hpp). Gather-only.
#include "wcmps/stepping/artificial_viscosity.hpp"

namespace wcmps {

template <int D>
void add_artificial_viscosity(const mps::CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const Vec<D>> u,
                              std::span<const Real> rho, std::span<const std::uint8_t> is_phase, const mps::Kernel& kernel,
                              Real n0, Real lambda, Real nu_av, std::span<Vec<D>> out) {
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

template void add_artificial_viscosity<2>(const mps::CellGrid<2>&, std::span<const Vec<2>>, std::span<const Vec<2>>,
                                          std::span<const Real>, std::span<const std::uint8_t>, const mps::Kernel&, Real,
                                          Real, Real, std::span<Vec<2>>);
template void add_artificial_viscosity<3>(const mps::CellGrid<3>&, std::span<const Vec<3>>, std::span<const Vec<3>>,
                                          std::span<const Real>, std::span<const std::uint8_t>, const mps::Kernel&, Real,
                                          Real, Real, std::span<Vec<3>>);

}  // namespace wcmps
