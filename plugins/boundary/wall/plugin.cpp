// The wall plugin: solid ghost walls (wall.cpp) and the Coulomb friction hook of those with a
// friction coefficient (coulomb_friction.cpp).
#include "wall_plugin.hpp"

#include "wcmps/plugin/plugin_api.hpp"

namespace {

void register_models(wcmps::Registry& registry) {
  wcmps::wall::register_wall(registry);
  wcmps::wall::register_coulomb_friction(registry);
}

}  // namespace

WCMPS_PLUGIN("wall", "1.0.0", register_models)
