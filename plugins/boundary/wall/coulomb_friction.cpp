// The Coulomb friction of the walls as a step hook (see coulomb_friction.hpp): after the
// viscosity, it sets the scale s_i of each granular particle's couplings with the ghosts of
// Coulomb walls (fields::wall_coupling_scale), which the core's operator II applies. One hook
// serves every Coulomb wall of a scene: the walls give their ghosts mu_w (the field
// "wall_friction", infinite where there is no limit).
#include "coulomb_friction.hpp"
#include "wall_plugin.hpp"

#include "wcmps/sdk.hpp"
#include "wcmps/stepping/viscous_term.hpp"

#include <limits>

namespace wcmps::wall {

namespace {

template <int D>
class CoulombWallFriction final : public StepHook<D> {
 public:
  CoulombWallFriction(const ParameterValues&, const SceneContext<D>& scene) {
    for (const PhaseInfo& ph : scene.phases) granular_.push_back(ph.granular() ? 1 : 0);
  }

  std::vector<HookPoint> points() const override { return {HookPoint::after_viscosity}; }
  FieldUse fields() const override {
    return {
        {std::string(wcmps::fields::effective_pressure.name), std::string(wcmps::fields::viscosity.name),
         std::string(wcmps::fields::wall_normal<D>.name), std::string(friction_field)},
        {std::string(wcmps::fields::wall_coupling_scale.name), std::string(wcmps::fields::wall_coupling_scaled.name)}};
  }

  void setup(ModelSetup<D>& setup) override {
    if (setup.scene().viscous_operator != ViscousOperator::harmonic_mean)
      throw InputError(
          fmt::format("{}.friction: a Coulomb wall needs numerics.viscous_operator = \"harmonic_mean\" "
                      "(operator II), found \"{}\"",
                      setup.path(), option_name(setup.scene().viscous_operator)));
    p_eff_ = setup.read(wcmps::fields::effective_pressure);
    eta_ = setup.read(wcmps::fields::viscosity);
    normal_ = setup.read(wcmps::fields::wall_normal<D>);
    mu_ = setup.read(FieldName<Real>(friction_field));
    scale_ = setup.write(wcmps::fields::wall_coupling_scale);
    // The ghosts of Coulomb walls, once: the field moves with the particles when they are sorted.
    const FieldHandle<std::uint8_t> scaled = setup.write(wcmps::fields::wall_coupling_scaled);
    const auto mu = mu_.span();
    for (std::size_t i = 0; i < scaled.span().size(); ++i)
      scaled[i] = setup.particles().is_wall(i) && mu[i] < std::numeric_limits<Real>::infinity() ? 1 : 0;
    scaled_ = scaled;
  }

  void run(HookPoint, const StepContext<D>& ctx, const HookState<D>&) noexcept override {
    const auto& ps = ctx.particles;
    const auto& x = ps.position();
    const auto& u = ps.velocity();
    const auto p_eff = p_eff_.span();
    const auto eta = eta_.span();
    const auto normal = normal_.span();
    const auto mu = mu_.span();
    const auto scaled = scaled_.span();
    const auto scale = scale_.span();
    const Real k = 4.0 * D / (ctx.scene.lambda * ctx.scene.n0);  // Eq. (SS2)'s 4D/(lambda n0)
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      // The limit applies to the grains: p'_i >= 0 of a granular particle; others are unscaled.
      const bool grain = ctx.is_phase[i] && granular_[static_cast<std::size_t>(ps.phase()[i])];
      const Real normal_stress = grain ? std::max<Real>(p_eff[i], 0) : Real(-1);
      if (!(normal_stress >= 0)) {
        scale[i] = -1;
        continue;
      }
      const Real eta_i = eta[i];
      CoulombSums sums;
      ctx.grid.for_each_neighbour(std::span<const Vec<D>>(x), ii, ctx.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
        const auto g = static_cast<std::size_t>(j);
        if (!scaled[g]) return;
        const Real w = ctx.kernel(r);
        // c_ig of Eq. (SS2), a ghost taking the particle's viscosity (viscous_term.hpp).
        const Real c = k * pair_viscosity(eta_i, eta_i) * w;
        add_coulomb_pair<D>(sums, c, w, k / 2, d, u[i], u[g], normal[g], mu[g]);
      });
      scale[i] = coulomb_scale(sums, normal_stress);
    }
  }

 private:
  std::vector<std::uint8_t> granular_;  // per phase
  FieldHandle<const Real> p_eff_, eta_, mu_;
  FieldHandle<const Vec<D>> normal_;
  FieldHandle<const std::uint8_t> scaled_;
  FieldHandle<Real> scale_;
};

}  // namespace

void register_coulomb_friction(Registry& registry) {
  registry.add<CoulombWallFriction>(
      std::string(coulomb_hook_name),
      "Coulomb limit tau_w <= mu_w p' of the walls with a friction coefficient (made by the wall model; not in the "
      "paper)",
      ParameterTable{});
}

}  // namespace wcmps::wall
