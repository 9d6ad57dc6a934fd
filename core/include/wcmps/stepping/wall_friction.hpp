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
// velocities, as the lagged viscosity), which caps the wall's traction at the Coulomb limit.
#include "wcmps/base/real.hpp"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <span>

namespace wcmps {

/// Per-particle data of the Coulomb walls (all spans indexed by particle).
template <int D>
struct WallFriction {
  std::span<const Real> coefficient;    // mu_w of the ghost's wall; infinity: no limit (and for phase particles)
  std::span<const Vec<D>> normal;       // the ghost's wall normal, into the flow
  std::span<const Real> normal_stress;  // p'_i >= 0 of a granular particle; negative: not limited (other phases)
};

/// Sums over particle i's limited ghosts (those of walls with a finite mu_w).
template <int D>
struct CoulombSums {
  Real coupling = 0;                // sum c_ig
  Vec<D> flux = Vec<D>::Zero();     // sum c_ig u_g
  Real traction = 0;                // sum c_ig |du_t,ig|
  Real limit = 0;                   // sum (2D/(lambda n0)) W_ig delta_ig mu_w,g (times p'_i: the Coulomb limit)
};

/// True when ghost g's coupling with particle i is under the Coulomb limit.
template <int D>
inline bool coulomb_limited(const WallFriction<D>* f, std::size_t i, std::size_t g) noexcept {
  return f && f->normal_stress[i] >= 0 && f->coefficient[g] < std::numeric_limits<Real>::infinity();
}

/// Adds one limited ghost g to particle i's sums: c the pair's coupling, w = W_ig, d = r_g - r_i,
/// half_k = 2D/(lambda n0).
template <int D>
inline void add_coulomb_pair(CoulombSums<D>& s, const WallFriction<D>& f, std::size_t g, Real c, Real w, Real half_k,
                             const Vec<D>& d, const Vec<D>& u_i, const Vec<D>& u_g) noexcept {
  const Vec<D>& n = f.normal[g];
  const Vec<D> du = u_g - u_i;
  const Vec<D> du_t = du - du.dot(n) * n;
  const Real delta = std::max<Real>(-d.dot(n), 0);  // (r_i - r_g) . n_g
  s.coupling += c;
  s.flux += c * u_g;
  s.traction += c * du_t.norm();
  s.limit += half_k * w * delta * f.coefficient[g];
}

/// s_i = min(1, mu_w p'_i / tau_w,i): the factor on particle i's limited ghost couplings.
template <int D>
inline Real coulomb_scale(const CoulombSums<D>& s, Real normal_stress) noexcept {
  const Real cap = std::max<Real>(normal_stress, 0) * s.limit;  // mu_w p'_i times the denominator of tau_w,i
  return s.traction > cap ? cap / s.traction : Real(1);
}

}  // namespace wcmps
