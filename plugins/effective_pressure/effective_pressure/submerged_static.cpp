// Static effective pressure of a submerged granular material (Sec. 3.2.1): the buoyant weight of
// the grains above, p'_i = g d_i Delta rho_i, Delta rho_i = phi_g,i (rho_g - rho_f),
// phi_g,i = phi0 phi_p,i (Eq. vf), d_i the depth along -g below the granular surface (Eq. h_i and
// the half-spacing offset of depth_pressure.hpp).
#include "depth_pressure.hpp"

namespace wcmps::effective_pressure {

namespace {

// phi0 (rho_g - rho_f) per phase (Delta rho_i = phi_p,i times this); checks the phases first.
template <int D>
std::vector<Real> buoyant_densities(const ParameterValues& p, const SceneContext<D>& scene) {
  require_submerged<D>(p, scene, "submerged_static");
  std::vector<Real> w;
  for (const PhaseInfo& ph : scene.phases)
    w.push_back(ph.granular() ? ph.phi0 * (ph.grain_density - ph.pore_fluid_density) : 0);
  return w;
}

template <int D>
class SubmergedStatic final : public DepthPressure<D> {
 public:
  SubmergedStatic(const ParameterValues& p, const SceneContext<D>& scene)
      : DepthPressure<D>(p, scene, "submerged_static", buoyant_densities<D>(p, scene), true) {}
};

}  // namespace

void register_submerged_static(Registry& registry) {
  registry.add<SubmergedStatic>(
      "submerged_static",
      "submerged static p' = g h phi_g (rho_g - rho_f): buoyant weight of the grains above (needs grain_density, "
      "phi0, pore_fluid)",
      DepthPressure<2>::table());
}

}  // namespace wcmps::effective_pressure
