// The simulation's state besides its particle fields, for checkpoints (see simulation.hpp;
// docs/robustness.md, "Checkpoints"). Doubles go through JSON exactly: the library prints the
// shortest text that reads back to the same double.
#include "wcmps/simulation/simulation.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace wcmps {

template <int D>
Json Simulation<D>::checkpoint_state() const {
  Json hooks = Json::array();
  for (std::size_t k = 0; k < hooks_.size(); ++k)
    hooks.push_back({{"name", hook_names_[k]}, {"state", hooks_[k]->checkpoint_state()}});
  return {{"time", time_},
          {"steps", steps_},
          {"last_dt", last_dt_.dt},
          {"last_dt_limiter", last_dt_.limiter},
          {"max_mach", max_mach_},
          {"last_mach", last_mach_},
          {"max_compression", max_compression_},
          {"last_compression", last_compression_},
          {"wall_crossings", wall_crossings_},
          {"last_step_crossings", last_step_crossings_},
          {"max_wall_push", max_wall_push_},
          {"solver_iterations", solver_stats_.iterations},
          {"solver_solves", solver_stats_.solves},
          {"solver_max_residual", solver_stats_.max_residual},
          {"hooks", hooks}};
}

template <int D>
void Simulation<D>::restore_checkpoint_state(const Json& s, const std::string& source) {
  try {
    const Json& hooks = s.at("hooks");
    if (hooks.size() != hooks_.size())
      throw InputError(
          fmt::format("checkpoint {}: it has {} step hooks, the scene {}", source, hooks.size(), hooks_.size()));
    for (std::size_t k = 0; k < hooks_.size(); ++k) {
      if (hooks[k].at("name").get<std::string>() != hook_names_[k])
        throw InputError(fmt::format("checkpoint {}: step hook {} is '{}', the scene's is '{}'", source, k,
                                     hooks[k].at("name").get<std::string>(), hook_names_[k]));
      try {
        hooks_[k]->restore_checkpoint_state(hooks[k].at("state"));
      } catch (const Json::exception&) {
        throw;
      } catch (const std::exception& e) {  // a plugin's own check of its state
        throw InputError(fmt::format("checkpoint {}: section 'simulation': hooks[{}] ('{}'): {}", source, k,
                                     hook_names_[k], e.what()));
      }
    }
    // Every figure a count or a finite number: the run loop compares and prints them, and a NaN
    // time would never reach t_end.
    auto finite = [&](const char* key, Real lower) {
      const Real v = s.at(key).get<Real>();
      if (!std::isfinite(v) || v < lower)
        throw InputError(fmt::format("checkpoint {}: section 'simulation': {} is {}, expected a finite number >= {}",
                                     source, key, v, lower));
      return v;
    };
    auto count = [&](const char* key) {
      const Index v = s.at(key).get<Index>();
      if (v < 0)
        throw InputError(
            fmt::format("checkpoint {}: section 'simulation': {} is {}, expected a count (>= 0)", source, key, v));
      return v;
    };
    const Real lowest = -std::numeric_limits<Real>::max();
    time_ = finite("time", 0);
    steps_ = count("steps");
    last_dt_ = {finite("last_dt", 0), s.at("last_dt_limiter").get<std::string>()};
    if (last_dt_.limiter.size() > 64)
      throw InputError(
          fmt::format("checkpoint {}: section 'simulation': last_dt_limiter is {} characters long, "
                      "expected the name of a time-step limit",
                      source, last_dt_.limiter.size()));
    max_mach_ = finite("max_mach", 0);
    last_mach_ = finite("last_mach", 0);
    max_compression_ = finite("max_compression", lowest);
    last_compression_ = finite("last_compression", lowest);
    wall_crossings_ = count("wall_crossings");
    last_step_crossings_ = count("last_step_crossings");
    // Absent from the checkpoints of earlier versions: those runs had measured no push so far.
    max_wall_push_ = s.contains("max_wall_push") ? finite("max_wall_push", 0) : 0;
    solver_stats_ = {count("solver_iterations"), count("solver_solves"), finite("solver_max_residual", 0)};
  } catch (const Json::exception& e) {
    throw InputError(fmt::format("checkpoint {}: the simulation's state is malformed: {}", source, e.what()));
  }
  grid_.build(particles_.position());
  rebuild_index_lists();
}

template Json Simulation<2>::checkpoint_state() const;
template Json Simulation<3>::checkpoint_state() const;
template void Simulation<2>::restore_checkpoint_state(const Json&, const std::string&);
template void Simulation<3>::restore_checkpoint_state(const Json&, const std::string&);

}  // namespace wcmps
