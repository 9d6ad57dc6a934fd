#pragma once
// The mu(I) friction law of Jop, Forterre & Pouliquen 2006 (Nature 441): the friction coefficient
// of a dense granular flow as a function of the inertial number I = gdot d / sqrt(p' / rho_g).
#include "wcmps/base/real.hpp"

#include <cmath>

namespace wcmps::rheology {

// Jop et al. 2006, Eq. (mu(I)): mu = mu_s + (mu_2 - mu_s) / (1 + I0 / I), I = gdot d / sqrt(p' / rho_g).
// Written with I0 / I = I0 sqrt(p' / rho_g) / (gdot d), so that p' = 0 (I -> inf) gives mu_2 and
// gdot = 0 (I = 0) gives mu_s, both without dividing by zero; both zero: mu_s. p' < 0 counts as 0.
inline Real mu_of_inertial_number(Real mu_s, Real mu_2, Real I0, Real grain_diameter, Real grain_density, Real gdot,
                                  Real effective_pressure) noexcept {
  const Real shear = gdot * grain_diameter;  // I sqrt(p' / rho_g)
  if (shear == 0.0) return mu_s;
  const Real p = effective_pressure < 0.0 ? 0.0 : effective_pressure;
  const Real i0_over_i = I0 * std::sqrt(p / grain_density) / shear;
  return mu_s + (mu_2 - mu_s) / (1.0 + i0_over_i);
}

}  // namespace wcmps::rheology
