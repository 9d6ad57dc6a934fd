// Particle shifting as a step hook (see particle_shifting.hpp): after the particles move, each
// phase particle is shifted down the concentration gradient and its velocity carried along.
#include "particle_shifting.hpp"

#include "wcmps/sdk.hpp"

#include <vector>

namespace {

using namespace wcmps;

template <int D>
class ParticleShifting final : public StepHook<D> {
 public:
  ParticleShifting(const ParameterValues& p, const SceneContext<D>& scene)
      : input_{p.real("coefficient"),
               p.real("max_shift"),
               p.real("surface_fraction"),
               p.string("velocity") == "corrected",
               p.string("velocity_gradient") == "corrected",
               p.string("speed") == "shear"},
        spacing_(scene.spacing) {}

  std::vector<HookPoint> points() const override { return {HookPoint::after_motion}; }

  void run(HookPoint, const StepContext<D>& ctx, const HookState<D>& state) noexcept override {
    const auto& ps = ctx.particles;
    const std::size_t n = ps.size();
    dr_.resize(n);
    du_.resize(n);
    last_max_ = hooks::particle_shift<D>(ctx.grid, ps.position(), ps.velocity(), ps.number_density(), ctx.is_phase,
                                         ctx.kernel, ctx.scene.n0, spacing_, ctx.dt, input_, dr_, du_);
    const auto count = static_cast<Index>(n);
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < count; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (!ctx.is_phase[i]) continue;
      state.position[i] += dr_[i];
      state.velocity[i] += du_[i];
    }
  }

  std::vector<HookDiagnostic> diagnostics() const override { return {{"shift_max_over_spacing", last_max_}}; }
  Json checkpoint_state() const override { return {{"last_max_over_spacing", last_max_}}; }
  void restore_checkpoint_state(const Json& state) override {
    last_max_ = state.at("last_max_over_spacing").get<Real>();
  }

 private:
  hooks::ShiftingInput input_;
  Real spacing_ = 0;
  Real last_max_ = 0;  // the largest |dr| / dl of the last step
  std::vector<Vec<D>> dr_, du_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("coefficient", "-", 2.0, Range::positive(), "A of dr = -A dl |u| dt grad C (Skillen et al. 2013)");
  t.real("max_shift", "-", 0.1, Range::open_closed(0, 0.5), "the largest shift in one step, in spacings");
  t.real("surface_fraction", "-", 0.9, Range::open_closed(0, 1),
         "a particle with n < surface_fraction n0 is at a free surface and shifts only along it");
  t.choice("velocity", {"corrected", "kept"}, "corrected",
           "carry the velocity to the shifted position to first order (corrected) or keep it");
  t.choice("speed", {"velocity", "shear"}, "velocity",
           "the speed in dr = -A dl speed dt grad C: velocity, |u| (Skillen et al. 2013); shear, dl |E|, the speed "
           "of the neighbours relative to the particle (the same in any frame moving with the flow)");
  t.choice(
      "velocity_gradient", {"paper", "corrected"}, "paper",
      "the velocity gradient that carries the velocity: paper, normalised by n0 (Eq. srt's; on a sliding "
      "lattice it reads a few per cent off and the shift then mixes the layers of a shear flow); corrected, by the "
      "particle's own moment matrix, exact for a linear velocity field (free-surface particles keep paper)");
  registry.add<ParticleShifting>(
      "particle_shifting",
      "particle shifting down the concentration gradient (Lind et al. 2012), free-surface aware (not in the paper)",
      std::move(t));
}

}  // namespace

WCMPS_PLUGIN("particle_shifting", "1.0.0", register_models)
