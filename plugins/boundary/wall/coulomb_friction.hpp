#pragma once
// Coulomb friction of a ghost wall (not in the method paper; a wall option, off unless a scene
// sets it). A no-slip ghost wall carries any shear stress the viscosity gives it, so a capped
// (unyielded) viscosity holds grains on a wall with no limit. A Coulomb wall carries at most
//   tau_w,i <= mu_w p'_i
// against granular particle i (p'_i its effective pressure, mu_w the wall's friction coefficient),
// and slides where more would be needed. The wall's shear stress at i is measured from the
// ghost couplings c_ig = 4D/(lambda n0) * eta_i eta_g/(eta_i + eta_g) * W_ig of Eq. (SS2) as
//   tau_w,i = sum_g c_ig |du_t,ig| / sum_g (2D/(lambda n0)) W_ig delta_ig,
// du_t,ig the tangential part (along the ghost's wall) of u_g - u_i and delta_ig = (r_i - r_g).n_g
// the pair's distance across the wall: in a uniform shear u = gamma y continued linearly into the
// wall, every pair gives eta gamma, so tau_w,i = eta gamma exactly. Where tau_w,i > mu_w p'_i,
// particle i's ghost couplings are scaled by s_i = mu_w p'_i / tau_w,i (with the lagged
// velocities, as the lagged viscosity), which caps the wall's traction at the Coulomb limit. The
// core's operator II applies s_i (stepping/viscous_term.hpp, WallCouplingScale).
#include "wcmps/base/real.hpp"

#include <algorithm>

namespace wcmps::wall {

/// Sums over particle i's limited ghosts (those of walls with a finite mu_w).
struct CoulombSums {
  Real traction = 0;  // sum c_ig |du_t,ig|
  Real limit = 0;     // sum (2D/(lambda n0)) W_ig delta_ig mu_w,g (times p'_i: the Coulomb limit)
};

/// Adds one limited ghost g to particle i's sums: c the pair's coupling c_ig, w = W_ig,
/// half_k = 2D/(lambda n0), d = r_g - r_i, n the ghost's wall normal, mu its coefficient.
template <int D>
inline void add_coulomb_pair(CoulombSums& s, Real c, Real w, Real half_k, const Vec<D>& d, const Vec<D>& u_i,
                             const Vec<D>& u_g, const Vec<D>& n, Real mu) noexcept {
  const Vec<D> du = u_g - u_i;
  const Vec<D> du_t = du - du.dot(n) * n;
  const Real delta = std::max<Real>(-d.dot(n), 0);  // (r_i - r_g) . n_g
  s.traction += c * du_t.norm();
  s.limit += half_k * w * delta * mu;
}

/// s_i = min(1, mu_w p'_i / tau_w,i): the factor on particle i's limited ghost couplings.
inline Real coulomb_scale(const CoulombSums& s, Real normal_stress) noexcept {
  const Real cap = std::max<Real>(normal_stress, 0) * s.limit;  // mu_w p'_i times the denominator of tau_w,i
  return s.traction > cap ? cap / s.traction : Real(1);
}

}  // namespace wcmps::wall
