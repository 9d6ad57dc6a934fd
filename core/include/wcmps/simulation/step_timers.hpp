#pragma once
// Wall-clock time spent in each phase of a time step, accumulated over a run (for `bench/` and
// the run summary). Timing is per phase, not per particle, so it costs nothing measurable.
#include "wcmps/base/real.hpp"

#include <array>
#include <chrono>
#include <string_view>

namespace wcmps {

enum class StepPhase : int {
  neighbours,      // cell grid builds and reordering
  boundaries,      // moving walls, ghost pressure and velocity
  viscosity,       // strain rate, effective pressure, rheology
  viscous_term,    // div tau (Eq. SS1-3) and artificial viscosity
  pressure_gradient,
  number_density_eos,
  update,          // predictor, corrector, wall constraints
  count
};

/// Name of a phase for tables ("neighbours", ...).
std::string_view step_phase_name(StepPhase phase);

class StepTimers {
 public:
  using Clock = std::chrono::steady_clock;
  /// Adds the time since `start` to the phase and returns the current time.
  Clock::time_point lap(StepPhase phase, Clock::time_point start) {
    const auto now = Clock::now();
    seconds_[static_cast<std::size_t>(phase)] += std::chrono::duration<Real>(now - start).count();
    return now;
  }
  Real seconds(StepPhase phase) const { return seconds_[static_cast<std::size_t>(phase)]; }
  Real total() const {
    Real t = 0;
    for (Real s : seconds_) t += s;
    return t;
  }
  void reset() { seconds_.fill(0); }

 private:
  std::array<Real, static_cast<std::size_t>(StepPhase::count)> seconds_{};
};

}  // namespace wcmps
