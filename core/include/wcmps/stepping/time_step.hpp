#pragma once
// The time-step limit of Sec. 3.3.4:
//   dt = C_r min(dl / (c0 + |u|max), rho dl^2 / (2 D eta_max)),
// with the viscous limit taken per particle (min of rho_i / eta_i), and a scene-set maximum.
#include "wcmps/base/real.hpp"

#include <optional>
#include <string>

namespace wcmps {

struct TimeStepLimit {
  Real dt = 0;
  std::string limiter;  // "acoustic" | "viscous" | "dt_max" | "t_end"
};

/// Eq. (CFL): the admissible time step and which limit set it.
/// min_rho_over_eta is min over phase particles of rho_i / eta_i (+inf when inviscid).
inline TimeStepLimit time_step_limit(Real cfl, Real spacing, int dimension, Real sound_speed, Real max_speed,
                                     Real min_rho_over_eta, std::optional<Real> dt_max) {
  TimeStepLimit out{cfl * spacing / (sound_speed + max_speed), "acoustic"};
  const Real viscous = cfl * min_rho_over_eta * spacing * spacing / (2.0 * dimension);
  if (viscous < out.dt) out = {viscous, "viscous"};
  if (dt_max && *dt_max < out.dt) out = {*dt_max, "dt_max"};
  return out;
}

}  // namespace wcmps
