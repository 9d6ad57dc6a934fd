#pragma once
// The two static effective pressures share one shape (Sec. 3.2.1): p'_i = g d_i w_i, the weight
// per unit volume w_i of the material above times its depth d_i below the granular surface along
// -g: dry, w_i = rho_b (static.cpp); submerged, w_i = phi_p,i phi0 (rho_g - rho_f), the
// buoyant weight (submerged_static.cpp). The models differ only in w_i, given per phase and
// optionally scaled by phi_p,i.
// The depth: Eq. (h_i) measures h_i from the top particle's centre; the material ends half a
// spacing above it (each particle stands for a cell of side dl), so with depth_from =
// "material_top" (the default) d_i = h_i + dl / 2, as submerged_dynamic's p_s = p_j - rho_b g dl/2
// does; "particle_centre" is the paper's d_i = h_i, low by w g dl / 2 everywhere (docs/validation.md,
// "Beyond the paper's parameters").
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
        surface_(p, scene, model, p.string("depth_from") == "material_top" ? scene.spacing / 2 : Real(0)) {
    g_ = surface_.g(scene);
  }

  /// The parameter both models take.
  static ParameterTable table() {
    ParameterTable t;
    t.choice("depth_from", {"material_top", "particle_centre"}, "material_top",
             "the depth d below the granular surface along -g: from the top of the material, half a spacing above "
             "the top particle's centre (material_top), or from that centre as Eq. (h_i) (particle_centre)");
    add_depth_direction_parameter(t);
    return t;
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
      // Sec. 3.2.1: p'_i = g d_i w_i (w_i = rho_b, or phi_p,i phi0 (rho_g - rho_f) submerged),
      // d_i the depth below the material's top (h_i + dl/2; 0 without a surface above i)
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
