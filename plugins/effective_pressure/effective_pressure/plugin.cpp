// The effective-pressure plugin: the four models of Sec. 3.2.1 (one file each).
#include "support.hpp"

namespace {

void register_models(wcmps::Registry& registry) {
  wcmps::effective_pressure::register_static(registry);
  wcmps::effective_pressure::register_smoothed_dynamic(registry);
  wcmps::effective_pressure::register_submerged_static(registry);
  wcmps::effective_pressure::register_submerged_dynamic(registry);
}

}  // namespace

WCMPS_PLUGIN("effective_pressure", "1.0.0", register_models)
