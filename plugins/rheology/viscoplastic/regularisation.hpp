#pragma once
// Regularised viscoplastic viscosity (Sec. 2.2): how the singular ideal Herschel-Bulkley viscosity
// (Eq. H-B, infinite below the yield stress) is made finite. s = ||E'|| [1/s], tau_y [Pa],
// eta_0 [Pa s^beta], m [s], eta_max [Pa s] (+inf: no cap). For finite s >= 0, tau_y >= 0 and a
// finite cap wherever a term diverges (beta < 1 at s = 0; beta > 1 grows without bound only as
// s -> inf) no function returns NaN or Inf; a NaN
// input gives a NaN output (the run's guards must see it, a cap must not hide it).
#include "wcmps/base/real.hpp"

#include <cmath>
#include <limits>

namespace wcmps::rheology {

/// Below this m s the exponential factor takes its series: the first omitted term is
/// (m s)^3 / 24 < 5e-17 relative, below the rounding of double.
inline constexpr Real exponential_series_limit = 1e-5;

/// The viscosity eta limited to the cap eta_max; a NaN eta stays NaN.
inline Real capped(Real eta, Real eta_max) noexcept { return eta > eta_max ? eta_max : eta; }
/// The viscosity eta raised to the floor eta_min; a NaN eta stays NaN.
inline Real floored(Real eta, Real eta_min) noexcept { return eta < eta_min ? eta_min : eta; }

// Eq. (exponential), Papanastasiou 1987: (1 - exp(-m s)) / (2 s) [s], finite limit m/2 at s = 0.
inline Real exponential_factor(Real m, Real s) noexcept {
  const Real x = m * s;
  // 1 - exp(-x) cancels for small x: expm1 keeps full precision; the series covers s = 0 and
  // subnormal s, where m s has lost precision.
  if (x < exponential_series_limit) return 0.5 * m * (1.0 - x / 2.0 + x * x / 6.0);
  return -std::expm1(-x) / (2.0 * s);
}

// Eq. (H-B), consistency term: eta_0 s^(beta - 1) [Pa s]; eta_0 for beta = 1; at s = 0 +inf for
// beta < 1 (shear-thinning) and 0 for beta > 1 (shear-thickening).
inline Real consistency_viscosity(Real eta_0, Real beta, Real s) noexcept {
  if (beta == 1.0) return eta_0;
  if (s == 0.0) return beta < 1.0 ? std::numeric_limits<Real>::infinity() : 0.0;
  return eta_0 * std::pow(s, beta - 1.0);
}

// Eq. (exponential) with Eq. (H-B): tau_y (1 - exp(-m s)) / (2 s) + eta_0 s^(beta - 1), capped at eta_max.
inline Real exponential_viscosity(Real tau_y, Real eta_0, Real beta, Real m, Real eta_max, Real s) noexcept {
  return capped(tau_y * exponential_factor(m, s) + consistency_viscosity(eta_0, beta, s), eta_max);
}

// Eq. (bi-viscous): min(eta_max, tau_y / (2 s) + eta_0 s^(beta - 1)), i.e. the stress
// min(2 eta_max s, tau_y + 2 eta_0 s^beta), continuous in s; its limit at s = 0 is eta_max unless
// tau_y = 0 and beta >= 1 (then min(eta_max, eta_0) for beta = 1, 0 for beta > 1).
inline Real biviscous_viscosity(Real tau_y, Real eta_0, Real beta, Real eta_max, Real s) noexcept {
  if (s == 0.0) return tau_y > 0.0 || beta < 1.0 ? eta_max : capped(consistency_viscosity(eta_0, beta, s), eta_max);
  return capped(tau_y / (2.0 * s) + consistency_viscosity(eta_0, beta, s), eta_max);
}

}  // namespace wcmps::rheology
