// Names of the step's stages and passes (see step_timers.hpp).
#include "wcmps/simulation/step_timers.hpp"

namespace wcmps {

std::string_view stage_name(Stage stage) {
  switch (stage) {
    case Stage::boundaries: return "boundaries";
    case Stage::neighbours: return "neighbours";
    case Stage::ghosts: return "ghosts";
    case Stage::viscosity: return "viscosity";
    case Stage::forces: return "forces";
    case Stage::predictor: return "predictor";
    case Stage::pressure: return "pressure";
    case Stage::correction: return "correction";
    case Stage::constraints: return "constraints";
    case Stage::count: break;
  }
  return "?";
}

std::string_view pass_name(Pass pass) {
  switch (pass) {
    case Pass::strain_rate: return "strain_rate";
    case Pass::volume_fraction: return "volume_fraction";
    case Pass::effective_pressure: return "effective_pressure";
    case Pass::rheology: return "rheology";
    case Pass::count: break;
  }
  return "?";
}

}  // namespace wcmps
