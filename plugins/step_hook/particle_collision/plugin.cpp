// The DPC collision term as a step hook (see particle_collision.hpp): after the correction, on
// u^{t+dt} at the predicted positions r* (the grid holds r* then), before r^{t+dt} = r^t + dt u^{t+dt}.
#include "particle_collision.hpp"

#include "wcmps/sdk.hpp"

#include <vector>

namespace {

using namespace wcmps;
using wcmps::hooks::CollisionInput;

template <int D>
class ParticleCollision final : public StepHook<D> {
 public:
  ParticleCollision(const ParameterValues& p, const SceneContext<D>& scene)
      : distance_over_spacing_(p.real("distance")), spacing_(scene.spacing) {}

  std::vector<HookPoint> points() const override { return {HookPoint::after_correction}; }
  FieldUse fields() const override { return {{std::string(fields::wall_normal<D>.name)}, {}}; }

  void setup(ModelSetup<D>& setup) override {
    collision_ = CollisionInput{distance_over_spacing_ * spacing_, setup.scene().kernel};
    wall_normal_ = setup.read(fields::wall_normal<D>);
  }

  void run(HookPoint, const StepContext<D>& ctx, const HookState<D>& state) noexcept override {
    const auto& ps = ctx.particles;
    du_.resize(ps.size());
    collisions_ += hooks::particle_collision<D>(ctx.grid, ps.position(), state.velocity, ps.density(), ctx.is_phase,
                                                wall_normal_.span(), collision_, du_);
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < n; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (ctx.is_phase[ui]) state.velocity[ui] += du_[ui];
    }
  }

  std::vector<HookDiagnostic> diagnostics() const override { return {{"collisions", collisions_}}; }
  Json checkpoint_state() const override { return {{"collisions", collisions_}}; }
  void restore_checkpoint_state(const Json& state) override { collisions_ = state.at("collisions").get<Index>(); }

 private:
  Real distance_over_spacing_, spacing_;
  CollisionInput collision_;
  FieldHandle<const Vec<D>> wall_normal_;
  std::vector<Vec<D>> du_;
  Index collisions_ = 0;  // phase particle-steps with a correction, since the start
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("distance", "-", 1.0, Range{0.0, 1.5, true, false},
         "collision distance l_c / dl: approaching pairs closer than l_c collide (DPC's choice: 1); at most 1.5, so "
         "never beyond r_e");
  registry.add<ParticleCollision>("particle_collision",
                                  "DPC collision term: approaching pairs closer than l_c lose their normal relative "
                                  "velocity (Jandaghian, Krimi & Shakibaeinia 2021; not in the paper)",
                                  std::move(t));
}

}  // namespace

WCMPS_PLUGIN("particle_collision", "1.0.0", register_models)
