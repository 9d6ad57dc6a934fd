// Dynamic effective pressure of a submerged granular material (Sec. 3.2.1, Eq. ep; docs/paper_notes.md,
// "Submerged dynamic effective pressure"): the pore pressure is removed from the smoothed EOS
// pressure, p'_i = (<p>_i - p_s) Delta rho_i / rho_i, p_s = p_j - rho_b g dl / 2 the pressure at
// the grain-fluid interface above i (j: the surface particle of Eq. h_i, rho_b its bulk density),
// Delta rho_i = phi_g,i (rho_g - rho_f), rho_i = rho_b of i; clamped at 0, and 0 where no surface
// particle lies within reach above i.
// pore_pressure = "hydrostatic" (not the paper's) removes the hydrostatic pore pressure instead of
// a share of the total: p'_i = phi_p,i (<p>_i - p_s - rho_f g (h_i + dl/2)). Where the mixture is
// at rest, <p>_i - p_s = rho_b g (h_i + dl/2) and both forms give Delta rho_i g (h_i + dl/2); where
// the total pressure is less than the overburden (a grain face to the water, a dilating front)
// the paper's form keeps the share Delta rho_i / rho_i of the water's own hydrostatic pressure as
// effective pressure, which the hydrostatic form does not. docs/validation.md section 7.
#include "support.hpp"

namespace wcmps::effective_pressure {

namespace {

template <int D>
class SubmergedDynamic final : public EffectivePressureModel<D> {
 public:
  SubmergedDynamic(const ParameterValues& p, const SceneContext<D>& scene)
      : granular_(granular_phases(scene.phases)),
        normalisation_(read_normalisation(p)),
        hydrostatic_pore_(p.string("pore_pressure") == "hydrostatic"),
        surface_(p, scene, "submerged_dynamic") {
    require_submerged<D>(p, scene, "submerged_dynamic");
    const Real g = surface_.g(scene);
    for (const PhaseInfo& ph : scene.phases) {
      // Delta rho_i / rho_i = phi_p,i * phi0 (rho_g - rho_f) / rho_b per phase.
      ratio_.push_back(
          ph.granular() && ph.density > 0 ? ph.phi0 * (ph.grain_density - ph.pore_fluid_density) / ph.density : 0);
      half_cell_.push_back(ph.density * g * scene.spacing / 2);               // rho_b g dl / 2
      pore_weight_.push_back(ph.granular() ? ph.pore_fluid_density * g : 0);  // rho_f g
    }
    half_spacing_ = scene.spacing / 2;
  }

  void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept override {
    const auto& ps = ctx.particles;
    if (out.size() != ps.size() || !surface_.compute(ctx, granular_)) return fail(ps, granular_, out);
    smoothed_.resize(ps.size());
    if (!smoothed_pressure<D>(ctx, surface_.target(), normalisation_, smoothed_)) return fail(ps, granular_, out);
    const auto target = surface_.target();
    const auto surface = surface_.surface();
    const auto phi = surface_.phi();
    const auto depth = surface_.depth();
    const auto& p = ps.pressure();
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!target[i]) continue;
      const Index j = surface[i];
      if (j < 0) {
        out[i] = 0;  // no granular surface within reach above i
        continue;
      }
      const auto uj = static_cast<std::size_t>(j);
      // Eq. (ep): p_s = p_j - rho_b g dl / 2, p'_i = (<p>_i - p_s) Delta rho_i / rho_i
      const Real p_s = p[uj] - half_cell_[static_cast<std::size_t>(ps.phase()[uj])];
      const auto k = static_cast<std::size_t>(ps.phase()[i]);
      const Real value = hydrostatic_pore_
                             // p'_i = phi_p,i (<p>_i - p_s - rho_f g (h_i + dl/2)): hydrostatic pore pressure
                             ? phi[i] * (smoothed_[i] - p_s - pore_weight_[k] * (depth[i] + half_spacing_))
                             : (smoothed_[i] - p_s) * phi[i] * ratio_[k];
      out[i] = value < 0 ? Real(0) : value;  // p' >= 0; NaN stays NaN
    }
  }

  FieldUse fields() const override { return SurfaceDepth<D>::fields(); }
  void setup(ModelSetup<D>& setup) override { surface_.setup(setup); }

 private:
  std::vector<std::uint8_t> granular_;
  Normalisation normalisation_;
  bool hydrostatic_pore_ = false;
  std::vector<Real> ratio_, half_cell_, pore_weight_;
  Real half_spacing_ = 0;
  mutable SurfaceDepth<D> surface_;
  mutable std::vector<Real> smoothed_;
};

}  // namespace

void register_submerged_dynamic(Registry& registry) {
  ParameterTable t;
  add_normalisation_parameter(t);
  add_depth_direction_parameter(t);
  t.choice("pore_pressure", {"bulk_ratio", "hydrostatic"}, "bulk_ratio",
           "how the pore pressure is removed: bulk_ratio, the paper's Eq. (ep), p' = (<p> - p_s) Delta rho / rho_b; "
           "hydrostatic, p' = phi_p (<p> - p_s - rho_f g (h + dl/2))");
  registry.add<SubmergedDynamic>(
      "submerged_dynamic",
      "submerged dynamic p' = (<p> - p_s) phi_g (rho_g - rho_f) / rho_b, pore pressure removed (needs grain_density, "
      "phi0, pore_fluid)",
      std::move(t));
}

}  // namespace wcmps::effective_pressure
