// Names of the step phases (see step_timers.hpp).
#include "wcmps/simulation/step_timers.hpp"

namespace wcmps {

std::string_view step_phase_name(StepPhase phase) {
  switch (phase) {
    case StepPhase::neighbours: return "neighbours";
    case StepPhase::boundaries: return "boundaries";
    case StepPhase::viscosity: return "viscosity";
    case StepPhase::viscous_term: return "viscous_term";
    case StepPhase::pressure_gradient: return "pressure_gradient";
    case StepPhase::number_density_eos: return "number_density_eos";
    case StepPhase::update: return "update";
    case StepPhase::count: break;
  }
  return "?";
}

}  // namespace wcmps
