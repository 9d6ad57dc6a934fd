#pragma once
// Optional artificial viscosity (not in the paper; off by default): damps the acoustic noise of
// the weakly compressible scheme by a Laplacian-type viscosity acting only on the normal relative
// velocity of approaching pairs (Monaghan's idea, in MPS form):
//   a_i += (2D / (lambda n0)) nu_av sum_j min(0, u_ij . e_ij) e_ij W_ij,  nu_av = alpha_av c0 dl.
// Ghost (wall) particles take part with their ghost velocities.
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <cstdint>
#include <span>

namespace wcmps {

/// Adds rho_i * a_i (a force per unit volume, like the viscous term) to out for phase particles.
template <int D>
void add_artificial_viscosity(const mps::CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const Vec<D>> u,
                              std::span<const Real> rho, std::span<const std::uint8_t> is_phase, const mps::Kernel& kernel,
                              Real n0, Real lambda, Real nu_av, std::span<Vec<D>> out);

extern template void add_artificial_viscosity<2>(const mps::CellGrid<2>&, std::span<const Vec<2>>, std::span<const Vec<2>>,
                                                 std::span<const Real>, std::span<const std::uint8_t>, const mps::Kernel&,
                                                 Real, Real, Real, std::span<Vec<2>>);
extern template void add_artificial_viscosity<3>(const mps::CellGrid<3>&, std::span<const Vec<3>>, std::span<const Vec<3>>,
                                                 std::span<const Real>, std::span<const std::uint8_t>, const mps::Kernel&,
                                                 Real, Real, Real, std::span<Vec<3>>);

}  // namespace wcmps
