#pragma once
// The Drucker-Prager (extended von Mises) yield stress of Sec. 2.2, tau_y = c + mu_s p', the
// friction coefficient mu_s from a friction (repose) angle theta_r, and the yield criterion.
#include "wcmps/base/real.hpp"

#include <cmath>
#include <numbers>

namespace wcmps::rheology {

/// How mu_s follows from the angle: sin (the paper's plane-strain choice, exact for plane-strain
/// Mohr-Coulomb with the 2-D mean stress and sqrt(J2); docs/paper_notes.md, "Yield stress") or tan (used by some codes).
enum class FrictionLaw { sin, tan };

// Sec. 2.2, cohesionless material: mu_s = sin(theta_r) (or tan(theta_r)), theta_r in degrees.
inline Real friction_coefficient(Real angle_deg, FrictionLaw law) noexcept {
  const Real theta = angle_deg * (std::numbers::pi / 180.0);
  return law == FrictionLaw::sin ? std::sin(theta) : std::tan(theta);
}

// Eq. (Drucker-Prager): tau_y = c + mu_s p' [Pa], p' clamped at >= 0 (a NaN p' stays NaN).
inline Real drucker_prager_yield_stress(Real cohesion, Real mu_s, Real effective_pressure) noexcept {
  return cohesion + mu_s * (effective_pressure < 0.0 ? 0.0 : effective_pressure);
}

// The yield criterion of Eq. (H-B): the material has yielded where ||tau|| = 2 eta ||E'|| > tau_y.
inline bool yielded(Real eta, Real strain_rate_norm, Real tau_y) noexcept { return 2 * eta * strain_rate_norm > tau_y; }

}  // namespace wcmps::rheology
