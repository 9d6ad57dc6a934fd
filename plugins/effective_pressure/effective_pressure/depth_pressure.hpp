#pragma once
// The two static effective pressures share one shape (Sec. 3.2.1): p'_i = g h_i w_i, the weight
// per unit volume w_i of the material above times its depth h_i below the granular surface
// (Eq. h_i): dry, w_i = rho_b (static.cpp); submerged, w_i = phi_p,i phi0 (rho_g - rho_f), the
// buoyant weight (submerged_static.cpp). The models differ only in w_i, given per phase and
// optionally scaled by phi_p,i.
#include "support.hpp"

namespace wcmps::effective_pressure {

template <int D>
class DepthPressure : public EffectivePressureModel<D> {
 public:
  /// weight: w per phase [N/m^3 / g, i.e. kg/m^3]; by_volume_fraction: multiply by phi_p,i.
  DepthPressure(const ParameterValues& p, const SceneContext<D>& scene, const std::string& model,
                std::vector<Real> weight, bool by_volume_fraction)
      : granular_(granular_phases(scene.phases)),
        weight_(std::move(weight)),
        by_phi_(by_volume_fraction),
        surface_(p, scene, model) {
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
      // Sec. 3.2.1: p'_i = g h_i w_i (w_i = rho_b, or phi_p,i phi0 (rho_g - rho_f) submerged)
      const Real w = weight_[static_cast<std::size_t>(ps.phase()[i])] * (by_phi_ ? phi[i] : Real(1));
      out[i] = w * g_ * depth[i];
    }
  }

  FieldUse fields() const override { return SurfaceDepth<D>::fields(); }
  void setup(ModelSetup<D>& setup) override { surface_.setup(setup); }

 private:
  std::vector<std::uint8_t> granular_;
  std::vector<Real> weight_;
  bool by_phi_ = false;
  Real g_ = 0;
  mutable SurfaceDepth<D> surface_;
};

}  // namespace wcmps::effective_pressure
