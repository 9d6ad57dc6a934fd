#pragma once
// The collision term of the dynamic particle collision (DPC) technique of Jandaghian, Krimi &
// Shakibaeinia ("Enhanced weakly-compressible MPS method for violent free-surface flows: role of
// particle regularization techniques", J. Comput. Phys., 2021; carried to SPH in arXiv:2110.10076),
// a WC-MPS particle regularisation (not in the method paper; a step hook a scene turns on). A
// pair closer than the collision distance l_c that approaches exchanges part of its normal
// relative velocity, as in an inelastic collision:
//   du_i = sum_{j: r_ij < l_c, u_ij . e_ij < 0} k_ij m_j / (m_i + m_j) (u_ij . e_ij) e_ij,
//   u_ij = u_j - u_i, e_ij = (r_j - r_i) / r_ij,
//   k_ij = 1 for r_ij < l_c / 2, sqrt(W(r_ij, l_c) / W(l_c / 2, l_c)) for l_c / 2 <= r_ij < l_c,
// with W the scene's kernel shape taken over the radius l_c. With k_ij = 1 a pair leaves with a
// common normal velocity (restitution 0), and the pair's momentum is kept. Why it is needed: at a
// free surface the Tait pressure is clamped at 0, and two particles with p = 0 feel no pressure
// force from each other (the gradient of Eq. p_grad uses p_j - p_hat_i), so they can close in until
// the number density, and with it the Tait pressure, jumps within one step and throws one out.
// DPC's second part, a repulsive pressure term between pairs that do not approach, is not
// implemented. Ghost particles take part as walls of infinite mass moving with the wall's normal
// velocity (the ghost velocity's component along its wall normal).
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <cmath>
#include <cstdint>
#include <span>

namespace wcmps::hooks {

struct CollisionInput {
  Real distance = 0;                               // collision distance l_c [m]
  mps::KernelType shape = mps::KernelType::spiky;  // the kernel shape of k_ij
};

/// The DPC weight k_ij of a pair at distance r (0 for r >= l_c).
inline Real collision_weight(const CollisionInput& c, Real r) noexcept {
  if (!(r < c.distance)) return 0;
  if (r < 0.5 * c.distance) return 1;
  const mps::Kernel w{c.shape, c.distance};
  return std::sqrt(w(r) / w(0.5 * c.distance));  // DPC: k_ij = chi_ij = sqrt(W(r)/W(l_c/2))
}

/// The DPC velocity corrections du_i (gather-only: du_i depends on the velocities before any
/// correction). Phase particles (is_phase) get du_i; all other entries are set to zero.
/// wall_normal may be empty: ghosts then move with their full ghost velocity.
/// Returns the number of phase particles that had at least one collision.
template <int D>
Index particle_collision(const mps::CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const Vec<D>> u,
                         std::span<const Real> rho, std::span<const std::uint8_t> is_phase,
                         std::span<const Vec<D>> wall_normal, const CollisionInput& c, std::span<Vec<D>> du) {
  const auto n = static_cast<Index>(x.size());
  Index colliding = 0;
#pragma omp parallel for schedule(static) reduction(+ : colliding)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    du[ui] = Vec<D>::Zero();
    if (!is_phase[ui]) continue;
    Vec<D> sum = Vec<D>::Zero();
    bool hit = false;
    grid.for_each_neighbour(x, i, c.distance, [&](Index j, const Vec<D>& d, Real r) {
      if (!(r > 0) || !(r < c.distance)) return;
      const auto uj = static_cast<std::size_t>(j);
      const Vec<D> e = d / r;
      Vec<D> vj = u[uj];
      Real share = 1;  // m_j / (m_i + m_j); a wall has infinite mass
      if (is_phase[uj]) {
        share = rho[uj] / (rho[ui] + rho[uj]);
      } else if (!wall_normal.empty()) {
        const Vec<D>& nw = wall_normal[uj];
        vj = vj.dot(nw) * nw;
      }
      const Real approach = (vj - u[ui]).dot(e);
      if (approach >= 0) return;
      // DPC: du_i += k_ij m_j/(m_i+m_j) (u_ij . e_ij) e_ij for an approaching pair.
      sum += (collision_weight(c, r) * share * approach) * e;
      hit = true;
    });
    du[ui] = sum;
    if (hit) ++colliding;
  }
  return colliding;
}

}  // namespace wcmps::hooks
