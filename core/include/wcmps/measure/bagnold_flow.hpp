#pragma once
// The steady uniform flow of a mu(I) granular layer down a rough incline (docs/validation.md,
// "Beyond the paper's parameters"; Jop, Forterre & Pouliquen 2005, 2006): on a slope theta the
// shear and normal stresses at a height z above the bed of a layer h thick are
// tau = rho_b g sin(theta) (h - z) and p = rho_b g cos(theta) (h - z), so mu(I) = tau / p = tan(theta)
// everywhere and the inertial number I = gdot d / sqrt(p / rho_g) is one constant,
//   I = I0 (tan(theta) - mu_s) / (mu_2 - tan(theta)),
// and with rho_b = phi rho_g the shear rate gdot = (I / d) sqrt(phi g cos(theta) (h - z)) integrates
// to the Bagnold profile
//   u(z) = (2/3) (I / d) sqrt(phi g cos(theta)) (h^(3/2) - (h - z)^(3/2)).
// Steady flow exists only for mu_s < tan(theta) < mu_2.
#include "wcmps/base/real.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

struct BagnoldFlow {
  Real mu_s = 0;             // static friction coefficient of mu(I)
  Real mu_2 = 0;             // limiting friction coefficient of mu(I)
  Real I0 = 0;               // inertial number scale of mu(I)
  Real grain_diameter = 0;   // d [m]
  Real volume_fraction = 0;  // phi = rho_b / rho_g
  Real g = 0;                // |gravity| [m/s^2]
  Real theta = 0;            // slope [rad]
  Real thickness = 0;        // h, normal to the bed [m]

  /// Whether a steady flow exists: mu_s < tan(theta) < mu_2.
  bool flows() const noexcept { return mu_s < std::tan(theta) && std::tan(theta) < mu_2; }
  /// The uniform inertial number of mu(I) = tan(theta): I0 (tan(theta) - mu_s) / (mu_2 - tan(theta)).
  Real inertial_number() const noexcept {
    const Real t = std::tan(theta);
    return I0 * (t - mu_s) / (mu_2 - t);
  }
  /// u(z), z the height above the bed: (2/3) (I/d) sqrt(phi g cos(theta)) (h^(3/2) - (h - z)^(3/2)),
  /// u(h) above the surface, 0 below the bed.
  Real velocity(Real z) const noexcept {
    const Real zc = std::clamp<Real>(z, 0, thickness);
    return 2.0 / 3.0 * inertial_number() / grain_diameter * std::sqrt(volume_fraction * g * std::cos(theta)) *
           (std::pow(thickness, 1.5) - std::pow(thickness - zc, 1.5));
  }
  /// The surface velocity u(h).
  Real surface_velocity() const noexcept { return velocity(thickness); }
};

}  // namespace wcmps
