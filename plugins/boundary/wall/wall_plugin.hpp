#pragma once
// What the two models of the wall plugin share: the ghost field that carries each ghost's Coulomb
// coefficient mu_w, the name of the hook that applies it, and the registration functions.
#include "wcmps/plugin/registry.hpp"

#include <string_view>

namespace wcmps::wall {

/// mu_w of each ghost (infinite: no limit), laid by the walls with a friction coefficient.
inline constexpr std::string_view friction_field = "wall_friction";
/// The step hook every wall with a friction coefficient asks for (once per scene).
inline constexpr std::string_view coulomb_hook_name = "coulomb_wall_friction";

void register_wall(Registry& registry);
void register_coulomb_friction(Registry& registry);

}  // namespace wcmps::wall
