#pragma once
// The forces at r^t from one neighbour walk: the viscous term by operator II (Eq. SS2) and the
// pressure gradient (Eq. p_grad, erratum 3) read the same grid, positions and neighbours and
// neither reads the other's output, so one walk per particle serves both (docs/benchmarks.md,
// "Fused forces"). The results are bit for bit those of viscous_term (harmonic_mean) followed by
// mps::pressure_gradient: the pair terms are the same functions, summed in the same order.
#include "wcmps/stepping/viscous_term.hpp"

#include <span>

namespace wcmps {

/// viscous[i] = (div tau)_i by Eq. (SS2) for every phase particle (walls: zero) and
/// grad_p[i] = <grad p>_i / rho_i by Eq. (p_grad) for every phase particle (walls untouched).
template <int D>
void harmonic_mean_term_and_pressure_gradient(const ViscousInput<D>& in, std::span<const Real> p,
                                              std::span<const Real> rho, std::span<Vec<D>> viscous,
                                              std::span<Vec<D>> grad_p);

extern template void harmonic_mean_term_and_pressure_gradient<2>(const ViscousInput<2>&, std::span<const Real>,
                                                                 std::span<const Real>, std::span<Vec<2>>,
                                                                 std::span<Vec<2>>);
extern template void harmonic_mean_term_and_pressure_gradient<3>(const ViscousInput<3>&, std::span<const Real>,
                                                                 std::span<const Real>, std::span<Vec<3>>,
                                                                 std::span<Vec<3>>);

}  // namespace wcmps
