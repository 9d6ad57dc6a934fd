#pragma once
// Rules across two boundaries of a scene, which no model's parameter table can state because each
// model sees only its own keys: an axis made periodic twice, a wall with faces on a periodic axis,
// a gate whose box reaches into another boundary's ghosts. Checked once the boundaries are built
// (every periodic axis known), before any particle is laid; a broken rule is an InputError that
// starts with the scene file's name and names the keys of both boundaries.
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/scene/scene.hpp"

#include <memory>
#include <vector>

namespace wcmps {

/// Throws InputError when two boundaries of the scene conflict (see above); `boundaries[b]` is the
/// model built from `scene.boundaries[b]`, `context` has every periodic axis set.
template <int D>
void check_boundary_conflicts(const Scene& scene, const SceneContext<D>& context,
                              const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries);

extern template void check_boundary_conflicts<2>(const Scene&, const SceneContext<2>&,
                                                 const std::vector<std::unique_ptr<BoundaryModel<2>>>&);
extern template void check_boundary_conflicts<3>(const Scene&, const SceneContext<3>&,
                                                 const std::vector<std::unique_ptr<BoundaryModel<3>>>&);

}  // namespace wcmps
