// Static effective pressure of a submerged granular material (Sec. 3.2.1): the buoyant weight of
// the grains above, p'_i = g h_i Delta rho_i, Delta rho_i = phi_g,i (rho_g - rho_f),
// phi_g,i = phi0 phi_p,i (Eq. vf), h_i the depth below the granular surface (Eq. h_i).
#include "support.hpp"

namespace wcmps::effective_pressure {

namespace {

template <int D>
class SubmergedStatic final : public EffectivePressureModel<D> {
 public:
  SubmergedStatic(const ParameterValues& p, const SceneContext<D>& scene)
      : granular_(granular_phases(scene.phases)), surface_(p, scene, "submerged_static") {
    require_submerged<D>(p, scene, "submerged_static");
    // phi0 (rho_g - rho_f) per phase: Delta rho_i = phi_p,i * this.
    for (const PhaseInfo& ph : scene.phases)
      buoyant_.push_back(ph.granular() ? ph.phi0 * (ph.grain_density - ph.pore_fluid_density) : 0);
    g_ = surface_.g(scene);
  }

  void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept override {
    const auto& ps = ctx.particles;
    if (out.size() != ps.size() || !surface_.compute(ctx, granular_)) return fail(ps, granular_, out);
    const auto target = surface_.target();
    const auto depth = surface_.depth();
    const auto phi = surface_.phi();
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!target[i]) continue;
      // Sec. 3.2.1, submerged static: p'_i = g h_i Delta rho_i, Delta rho_i = phi0 phi_p,i (rho_g - rho_f)
      const Real delta_rho = phi[i] * buoyant_[static_cast<std::size_t>(ps.phase()[i])];
      out[i] = g_ * depth[i] * delta_rho;
    }
  }

  std::vector<std::string> required_fields() const override { return {volume_fraction_field}; }

 private:
  std::vector<std::uint8_t> granular_;
  std::vector<Real> buoyant_;
  Real g_ = 0;
  mutable SurfaceDepth<D> surface_;
};

}  // namespace

void register_submerged_static(Registry& registry) {
  registry.add_effective_pressure<SubmergedStatic>(
      "submerged_static",
      "submerged static p' = g h phi_g (rho_g - rho_f): buoyant weight of the grains above (needs grain_density, "
      "phi0, pore_fluid)",
      ParameterTable{});
}

}  // namespace wcmps::effective_pressure
