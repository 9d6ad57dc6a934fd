// The constants a model sees, from the scene (see scene_context.hpp).
#include "wcmps/simulation/scene_context.hpp"

#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/lattice_constants.hpp"

#include <filesystem>

namespace wcmps {

template <int D>
SceneContext<D> make_scene_context(const Scene& scene) {
  const mps::Kernel kernel{scene.numerics.kernel, scene.numerics.re_over_spacing * scene.spacing};
  const mps::LatticeConstants lc = mps::lattice_constants<D>(kernel, scene.spacing);
  SceneContext<D> c;
  c.spacing = scene.spacing;
  c.re = kernel.re;
  c.n0 = lc.n0;
  c.lambda = lc.lambda;
  c.gravity = to_vec<D>(scene.gravity);
  c.domain_min = to_vec<D>(scene.domain_min);
  c.domain_max = to_vec<D>(scene.domain_max);
  for (const auto& ph : scene.phases)
    c.phases.push_back({ph.name, ph.kind, ph.density, ph.grain_density, ph.phi0, ph.pore_fluid_density});
  c.clamp_negative_pressure = scene.numerics.eos.clamp_negative_pressure;
  c.kernel = scene.numerics.kernel;
  c.viscous_operator = scene.numerics.viscous_operator;
  c.scene_folder = std::filesystem::absolute(scene.source).parent_path();
  return c;
}

template SceneContext<2> make_scene_context<2>(const Scene&);
template SceneContext<3> make_scene_context<3>(const Scene&);

}  // namespace wcmps
