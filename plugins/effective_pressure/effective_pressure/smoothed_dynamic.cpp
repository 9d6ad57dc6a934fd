// Smoothed dynamic effective pressure of a dry granular material (Sec. 3.2.1, the paper's
// choice): the EOS pressure smoothed over the neighbours, p'_i = <p>_i normalised (erratum 4),
// clamped at 0 (a granular material carries no tension).
#include "support.hpp"

namespace wcmps::effective_pressure {

namespace {

template <int D>
class SmoothedDynamic final : public EffectivePressureModel<D> {
 public:
  SmoothedDynamic(const ParameterValues& p, const SceneContext<D>& scene)
      : granular_(granular_phases(scene.phases)), normalisation_(read_normalisation(p)) {}

  void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept override {
    const auto& ps = ctx.particles;
    if (out.size() != ps.size()) return fail(ps, granular_, out);
    granular_masks<D>(ps, granular_, {}, target_, nullptr);
    // Erratum 4: <p>_i = sum_{j!=i} p_j W_ij / sum_{j!=i} W_ij (or / n0), ghosts included
    if (!smoothed_pressure<D>(ctx, target_, normalisation_, out)) return fail(ps, granular_, out);
    const auto n = static_cast<Index>(ps.size());
#pragma omp parallel for schedule(static)
    for (Index ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (target_[i] && out[i] < 0) out[i] = 0;  // p' >= 0 (a NaN stays NaN, for the guards)
    }
  }

 private:
  std::vector<std::uint8_t> granular_;
  Normalisation normalisation_;
  mutable std::vector<std::uint8_t> target_;
};

}  // namespace

void register_smoothed_dynamic(Registry& registry) {
  ParameterTable t;
  add_normalisation_parameter(t);
  registry.add<SmoothedDynamic>("smoothed_dynamic",
                                "dry dynamic p' = <p>, the EOS pressure smoothed over the neighbours (erratum 4), >= 0",
                                std::move(t));
}

}  // namespace wcmps::effective_pressure
