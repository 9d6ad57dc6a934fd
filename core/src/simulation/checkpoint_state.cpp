// The simulation's state besides its particle fields, for checkpoints (see simulation.hpp;
// docs/robustness.md, "Checkpoints"). Doubles go through JSON exactly: the library prints the
// shortest text that reads back to the same double.
#include "wcmps/simulation/simulation.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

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
      hooks_[k]->restore_checkpoint_state(hooks[k].at("state"));
    }
    time_ = s.at("time").get<Real>();
    steps_ = s.at("steps").get<Index>();
    last_dt_ = {s.at("last_dt").get<Real>(), s.at("last_dt_limiter").get<std::string>()};
    max_mach_ = s.at("max_mach").get<Real>();
    last_mach_ = s.at("last_mach").get<Real>();
    max_compression_ = s.at("max_compression").get<Real>();
    last_compression_ = s.at("last_compression").get<Real>();
    wall_crossings_ = s.at("wall_crossings").get<Index>();
    last_step_crossings_ = s.at("last_step_crossings").get<Index>();
    solver_stats_ = {s.at("solver_iterations").get<Index>(), s.at("solver_solves").get<Index>(),
                     s.at("solver_max_residual").get<Real>()};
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
