#pragma once
// The analytic steady plane Poiseuille flow of an ideal Bingham plastic (Sec. 4.1, with erratum 5
// of docs/paper_notes.md): walls at y = centre +- h, driving force f per unit volume, plastic viscosity
// eta_0, yield stress tau_y; in simple shear tau_xy = tau_y + eta_0 du/dy.
#include "wcmps/base/real.hpp"
#include "wcmps/scene/poiseuille_reference.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

/// The flow of the parameters f_p, eta_0, tau_y, h and the centre line.
struct BinghamPoiseuille : PoiseuilleReference {
  /// Erratum 5: the plug half-width y0 = tau_y / f_p (capped at h: no flow when tau_y >= f_p h).
  Real plug_half_width() const noexcept { return std::min(yield_stress / force, half_width); }
  /// Erratum 5: the plug velocity u0 = f_p (h - y0)^2 / (2 eta_0).
  Real plug_velocity() const noexcept {
    const Real g = half_width - plug_half_width();
    return force * g * g / (2 * eta_0);
  }
  /// Erratum 5: u(y) = f_p (h^2 - y^2) / (2 eta_0) - tau_y (h - |y|) / eta_0 for y0 <= |y| <= h,
  /// u0 inside the plug, 0 outside the channel (y measured from the centre line).
  Real velocity(Real y) const noexcept {
    const Real a = std::abs(y - centre), h = half_width;
    if (a >= h) return 0;
    if (a <= plug_half_width()) return plug_velocity();
    return force * (h * h - a * a) / (2 * eta_0) - yield_stress * (h - a) / eta_0;
  }
};

}  // namespace wcmps
