#pragma once
// Wall-clock time spent in each stage of a time step and in each step hook, accumulated over a
// run (for `bench/`, the run summary and the benchmark of optional passes). Timing is per stage,
// not per particle, so it costs nothing measurable.
#include "wcmps/base/real.hpp"

#include <array>
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

namespace wcmps {

/// The stages of one step (Algorithm 1), in the order they run.
enum class Stage : int {
  boundaries,   // prescribed motion of moving boundaries
  neighbours,   // cell grid builds and reordering
  ghosts,       // ghost pressure and velocity
  viscosity,    // strain rate, volume fraction, effective pressure, rheology
  forces,       // div tau (Eq. SS1-3) and the pressure gradient at t
  predictor,    // u*, r* (explicit, or the implicit viscous solve)
  pressure,     // n* at r*, the EOS pressure
  correction,   // the pressure gradient at t + dt and u^{t+dt}
  constraints,  // r^{t+dt}, boundaries keep the particles out, periodic wrap
  count
};

/// Name of a stage for tables ("neighbours", ...).
std::string_view stage_name(Stage stage);

/// The passes of the viscosity stage that run only when a scene needs them, timed on their own
/// (inside the stage's time, not added to it): the cost of each optional pass (bench/).
enum class Pass : int {
  strain_rate,         // E and ||E'|| (Eq. srt), when read or written
  volume_fraction,     // phi_p (Eq. vf), when read or written
  effective_pressure,  // the scene's effective-pressure model
  rheology,            // every phase's rheology, block by block (always)
  count
};
std::string_view pass_name(Pass pass);

class StepTimers {
 public:
  using Clock = std::chrono::steady_clock;
  void add(Stage stage, Real seconds) { seconds_[static_cast<std::size_t>(stage)] += seconds; }
  Real seconds(Stage stage) const { return seconds_[static_cast<std::size_t>(stage)]; }
  void add(Pass pass, Real seconds) { pass_seconds_[static_cast<std::size_t>(pass)] += seconds; }
  Real seconds(Pass pass) const { return pass_seconds_[static_cast<std::size_t>(pass)]; }
  /// The hooks' own timers, one per hook of the scene (in the order they run), by name.
  void set_hooks(std::vector<std::string> names) {
    hook_names_ = std::move(names);
    hook_seconds_.assign(hook_names_.size(), 0);
  }
  void add_hook(std::size_t k, Real seconds) { hook_seconds_[k] += seconds; }
  const std::vector<std::string>& hook_names() const { return hook_names_; }
  Real hook_seconds(std::size_t k) const { return hook_seconds_[k]; }
  /// Every stage and every hook (the passes are inside the viscosity stage).
  Real total() const {
    Real t = 0;
    for (Real s : seconds_) t += s;
    for (Real s : hook_seconds_) t += s;
    return t;
  }
  void reset() {
    seconds_.fill(0);
    pass_seconds_.fill(0);
    hook_seconds_.assign(hook_names_.size(), 0);
  }

 private:
  std::array<Real, static_cast<std::size_t>(Stage::count)> seconds_{};
  std::array<Real, static_cast<std::size_t>(Pass::count)> pass_seconds_{};
  std::vector<std::string> hook_names_;
  std::vector<Real> hook_seconds_;
};

/// Adds the time from its construction to its destruction to one stage or pass (What: Stage or Pass).
template <class What>
class ScopedTimer {
 public:
  ScopedTimer(StepTimers& timers, What what) : timers_(timers), what_(what), start_(StepTimers::Clock::now()) {}
  ~ScopedTimer() { timers_.add(what_, std::chrono::duration<Real>(StepTimers::Clock::now() - start_).count()); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  StepTimers& timers_;
  What what_;
  StepTimers::Clock::time_point start_;
};
using ScopedStageTimer = ScopedTimer<Stage>;
using ScopedPassTimer = ScopedTimer<Pass>;

}  // namespace wcmps
