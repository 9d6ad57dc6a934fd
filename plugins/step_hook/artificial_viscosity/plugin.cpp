// The artificial viscosity as a step hook (see artificial_viscosity.hpp): on the forces of the
// predictor, nu_av = alpha_av c0 dl; its own explicit viscous limit bounds the time step.
#include "artificial_viscosity.hpp"

#include "wcmps/sdk.hpp"

namespace {

using namespace wcmps;

template <int D>
class ArtificialViscosity final : public StepHook<D> {
 public:
  ArtificialViscosity(const ParameterValues& p, const SceneContext<D>& scene)
      : alpha_(p.real("alpha")), spacing_(scene.spacing) {}

  std::vector<HookPoint> points() const override { return {HookPoint::on_forces}; }
  void setup(ModelSetup<D>& setup) override { nu_ = alpha_ * setup.sound_speed() * spacing_; }

  void run(HookPoint, const StepContext<D>& ctx, const HookState<D>& state) noexcept override {
    const auto& ps = ctx.particles;
    hooks::add_artificial_viscosity<D>(ctx.grid, ps.position(), ps.velocity(), ps.density(), ctx.is_phase, ctx.kernel,
                                       ctx.scene.n0, ctx.scene.lambda, nu_, state.force);
  }

  Real explicit_kinematic_viscosity() const noexcept override { return nu_; }

 private:
  Real alpha_, spacing_;
  Real nu_ = 0;  // nu_av = alpha_av c0 dl [m^2/s]
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("alpha", "-", std::nullopt, Range::open_closed(0, 1),
         "alpha_av of nu_av = alpha_av c0 dl, on approaching pairs only (0.1 brings a hydrostatic column to rest)");
  registry.add<ArtificialViscosity>(
      "artificial_viscosity",
      "artificial viscosity nu_av = alpha_av c0 dl on approaching pairs, damps acoustic noise (not in the paper)",
      std::move(t));
}

}  // namespace

WCMPS_PLUGIN("artificial_viscosity", "1.0.0", register_models)
