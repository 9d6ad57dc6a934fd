// Static effective pressure of a dry granular material (Sec. 3.2.1): p'_i = rho_b g h_i, with h_i
// the depth of i below the granular surface (Eq. h_i, PAPER_NOTES "Static effective pressure").
#include "support.hpp"

namespace wcmps::effective_pressure {

namespace {

template <int D>
class Static final : public EffectivePressureModel<D> {
 public:
  Static(const ParameterValues& p, const SceneContext<D>& scene)
      : granular_(granular_phases(scene.phases)), surface_(p, scene, "static") {
    for (const PhaseInfo& ph : scene.phases) rho_b_.push_back(ph.density);
    g_ = surface_.g(scene);
  }

  void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept override {
    const auto& ps = ctx.particles;
    if (out.size() != ps.size() || !surface_.compute(ctx, granular_)) return fail(ps, granular_, out);
    const auto target = surface_.target();
    const auto depth = surface_.depth();
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!target[i]) continue;
      // Sec. 3.2.1, static: p'_i = rho_b g h_i
      out[i] = rho_b_[static_cast<std::size_t>(ps.phase()[i])] * g_ * depth[i];
    }
  }

  std::vector<std::string> required_fields() const override { return {volume_fraction_field}; }

 private:
  std::vector<std::uint8_t> granular_;
  std::vector<Real> rho_b_;
  Real g_ = 0;
  mutable SurfaceDepth<D> surface_;
};

}  // namespace

void register_static(Registry& registry) {
  registry.add_effective_pressure<Static>(
      "static", "dry static p' = rho_b g h, h the depth below the granular surface (phi > 0.5)", ParameterTable{});
}

}  // namespace wcmps::effective_pressure
