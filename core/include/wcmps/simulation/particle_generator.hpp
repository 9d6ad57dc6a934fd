#pragma once
// Particles of the initial state: bodies filled on the lattice x_k = (k + 1/2) dl (global
// origin 0, so bodies and walls placed at multiples of dl line up), and the ghost layers the
// boundary models lay outside the flow.
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/particles/particle_set.hpp"
#include "wcmps/scene/scene.hpp"

#include <memory>
#include <vector>

namespace wcmps {

struct GenerationReport {
  std::size_t phase_particles = 0;
  std::size_t wall_particles = 0;
  std::size_t removed_inside_walls = 0;  // body lattice points covered by a wall
  std::size_t removed_duplicates = 0;    // lattice points of two bodies (kept by the first)
};

/// Fills `particles` (empty) with the bodies and the boundaries' ghosts; adds the field
/// "wall_normal" and the boundaries' own ghost fields (GhostLayer::fields). Phase particles that
/// fall on a ghost are removed.
template <int D>
GenerationReport generate_particles(const Scene& scene, const SceneContext<D>& context,
                                    const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries,
                                    ParticleSet<D>& particles);

extern template GenerationReport generate_particles<2>(const Scene&, const SceneContext<2>&,
                                                       const std::vector<std::unique_ptr<BoundaryModel<2>>>&,
                                                       ParticleSet<2>&);
extern template GenerationReport generate_particles<3>(const Scene&, const SceneContext<3>&,
                                                       const std::vector<std::unique_ptr<BoundaryModel<3>>>&,
                                                       ParticleSet<3>&);

}  // namespace wcmps
