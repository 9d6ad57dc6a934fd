// Static effective pressure of a dry granular material (Sec. 3.2.1): p'_i = rho_b g d_i, with d_i
// the depth of i along -g below the granular surface (Eq. h_i, docs/paper_notes.md, "Static
// effective pressure"; the half-spacing offset of depth_pressure.hpp).
#include "depth_pressure.hpp"

namespace wcmps::effective_pressure {

namespace {

// rho_b per phase.
std::vector<Real> bulk_densities(const std::vector<PhaseInfo>& phases) {
  std::vector<Real> w;
  for (const PhaseInfo& ph : phases) w.push_back(ph.density);
  return w;
}

template <int D>
class Static final : public DepthPressure<D> {
 public:
  Static(const ParameterValues& p, const SceneContext<D>& scene)
      : DepthPressure<D>(p, scene, "static", bulk_densities(scene.phases), false) {}
};

}  // namespace

void register_static(Registry& registry) {
  registry.add<Static>("static",
                       "dry static p' = rho_b g d, d the depth along -g below the granular surface (phi > 0.5)",
                       DepthPressure<2>::table());
}

}  // namespace wcmps::effective_pressure
