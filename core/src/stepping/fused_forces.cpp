// Eq. (SS2) and Eq. (p_grad) at r^t from one neighbour walk (see fused_forces.hpp).
#include "wcmps/stepping/fused_forces.hpp"

#include "wcmps/mps/neighbour_walk.hpp"
#include "wcmps/mps/operators.hpp"

#include <stdexcept>

namespace wcmps {

template <int D>
void harmonic_mean_term_and_pressure_gradient(const ViscousInput<D>& in, std::span<const Real> p,
                                              std::span<const Real> rho, std::span<Vec<D>> viscous,
                                              std::span<Vec<D>> grad_p) {
  const std::size_t n = in.position.size();
  if (p.size() != n || rho.size() != n || viscous.size() != n || grad_p.size() != n ||
      in.grid.num_particles() != static_cast<Index>(n))
    throw std::invalid_argument("harmonic_mean_term_and_pressure_gradient: the fields and the grid differ in size");
  in.grid.require_radius(in.kernel.re);
  const Real c = 4.0 * D / (in.lambda * in.n0);
  mps::for_each_target(in.grid, {}, [&](std::size_t i) {
    if (in.is_wall[i]) {
      viscous[i] = Vec<D>::Zero();
      return;
    }
    auto& near = mps::thread_neighbour_buffer<D>();
    mps::gather_neighbours(in.grid, in.position, i, in.kernel.re, near);
    const Real eta_i = in.viscosity[i];
    const Real p_hat = mps::minimum_pressure(p, i, std::span<const mps::Neighbour<D>>(near));
    Vec<D> sum_viscous = Vec<D>::Zero(), sum_pressure = Vec<D>::Zero();
    ScaledCoupling<D> scaled;
    for (const mps::Neighbour<D>& nb : near) {
      const Real w = in.kernel(nb.r);
      const auto j = static_cast<std::size_t>(nb.j);
      harmonic_mean_pair(in, i, eta_i, j, nb.d, nb.r, w, c, sum_viscous, scaled);      // Eq. (SS2)
      if (nb.r != 0) sum_pressure += mps::pressure_gradient_pair(p[j], p_hat, nb, w);  // Eq. (p_grad)
    }
    viscous[i] = harmonic_mean_total(in, i, sum_viscous, scaled, c);
    grad_p[i] = (Real(D) / (rho[i] * in.n0)) * sum_pressure;  // as mps::pressure_gradient, to the bit
  });
}

template void harmonic_mean_term_and_pressure_gradient<2>(const ViscousInput<2>&, std::span<const Real>,
                                                          std::span<const Real>, std::span<Vec<2>>, std::span<Vec<2>>);
template void harmonic_mean_term_and_pressure_gradient<3>(const ViscousInput<3>&, std::span<const Real>,
                                                          std::span<const Real>, std::span<Vec<3>>, std::span<Vec<3>>);

}  // namespace wcmps
