// The step-hook interface, instantiated in the core for both dimensions, and the names of the hook
// points (see step_hook.hpp).
#include "wcmps/models/step_hook.hpp"

namespace wcmps {

template <int D>
StepHook<D>::~StepHook() = default;

template class StepHook<2>;
template class StepHook<3>;

std::string_view hook_point_name(HookPoint point) noexcept {
  switch (point) {
    case HookPoint::after_viscosity: return "after_viscosity";
    case HookPoint::on_forces: return "on_forces";
    case HookPoint::after_pressure: return "after_pressure";
    case HookPoint::after_correction: return "after_correction";
    case HookPoint::after_motion: return "after_motion";
  }
  return "?";
}

}  // namespace wcmps
