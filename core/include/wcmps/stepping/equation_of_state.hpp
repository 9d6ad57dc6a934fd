#pragma once
// Tait's equation of state for WC-MPS (Eq. EOS): p = rho c0^2 / gamma ((n/n0)^gamma - 1).
#include "wcmps/base/real.hpp"

#include <cmath>

namespace wcmps {

struct TaitEos {
  Real sound_speed = 0;  // c0 [m/s]
  Real gamma = 7;
  Real n0 = 1;
  bool clamp_negative =
      true;  // WC-MPS convention: p >= 0 at the free surface (docs/paper_notes.md, "Negative pressure")

  /// Eq. (EOS): pressure of a particle of density rho with number density n.
  Real pressure(Real rho, Real n) const noexcept {
    const Real p = rho * sound_speed * sound_speed / gamma * (std::pow(n / n0, gamma) - 1);
    return clamp_negative && p < 0 ? Real(0) : p;
  }
};

}  // namespace wcmps
