#pragma once
// The analytic steady plane Poiseuille flow of an ideal Herschel-Bulkley material (Sec. 4.1 with
// erratum 5 of docs/paper_notes.md; docs/validation.md, "Beyond the paper's parameters"): walls at
// y = centre +- h, driving force f per unit volume, yield stress tau_y, consistency eta_0 and index
// beta of Eq. (H-B). In simple shear ||E'|| = gdot / 2, so Eq. (H-B) reads
// tau_xy = tau_y + K gdot^beta with K = eta_0 2^(1 - beta) (K = eta_0 for Bingham, beta = 1).
#include "wcmps/base/real.hpp"
#include "wcmps/scene/poiseuille_reference.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

/// The flow of the parameters f_p, eta_0, tau_y, h, the centre line and beta.
struct HerschelBulkleyPoiseuille : PoiseuilleReference {
  /// The simple-shear consistency K = eta_0 2^(1 - beta) [Pa s^beta].
  Real consistency() const noexcept { return eta_0 * std::pow(2.0, 1.0 - beta); }
  /// Erratum 5: the plug half-width y0 = tau_y / f_p (capped at h: no flow when tau_y >= f_p h).
  Real plug_half_width() const noexcept { return std::min(yield_stress / force, half_width); }
  /// The shear rate gdot(a) = ((f_p a - tau_y) / K)^(1/beta) at a distance a >= y0 from the centre line
  /// (equilibrium of the slab |y| < a: tau_xy = f_p a); 0 inside the plug.
  Real shear_rate(Real a) const noexcept {
    const Real excess = force * a - yield_stress;
    return excess > 0 ? std::pow(excess / consistency(), 1.0 / beta) : 0.0;
  }
  /// u(a) = integral of gdot from a to h =
  /// beta / (f_p (beta + 1) K^(1/beta)) [(f_p h - tau_y)^((beta+1)/beta) - (f_p a - tau_y)^((beta+1)/beta)]
  /// for y0 <= a <= h; for beta = 1 it is erratum 5's f_p (h^2 - a^2) / (2 eta_0) - tau_y (h - a) / eta_0.
  Real velocity_at_distance(Real a) const noexcept {
    const Real q = (beta + 1) / beta;
    const Real outer = std::max<Real>(force * half_width - yield_stress, 0);
    const Real inner = std::max<Real>(force * a - yield_stress, 0);
    return beta / (force * (beta + 1) * std::pow(consistency(), 1.0 / beta)) *
           (std::pow(outer, q) - std::pow(inner, q));
  }
  /// The plug velocity u0 = u(y0).
  Real plug_velocity() const noexcept { return velocity_at_distance(plug_half_width()); }
  /// u(y): u0 inside the plug, 0 outside the channel (y along the across axis).
  Real velocity(Real y) const noexcept {
    const Real a = std::abs(y - centre);
    if (a >= half_width) return 0;
    if (a <= plug_half_width()) return plug_velocity();
    return velocity_at_distance(a);
  }
};

}  // namespace wcmps
