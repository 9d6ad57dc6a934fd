#pragma once
// The collapse recorder of output.front (issue "Granular collapse"): at every output a row of
// front.csv (t, T = t / sqrt(h0/g), the main body's extent L from the column's back, (L - l0)/l0,
// its height H, its particle count, the phase's kinetic energy) and the surface profile
// profiles/surface_NNNNNN.csv (listed in profiles/index.csv); at the end deposit.csv (L, runout,
// H, area against the column's, when the kinetic energy fell below stop_fraction of its peak, and
// when the front stopped: L within one spacing of its final value from then on, for at least
// half a tau_c before the end).
#include "wcmps/measure/recorder.hpp"
#include "wcmps/measure/surface_profile.hpp"

#include <optional>
#include <span>
#include <utility>
#include <vector>

namespace wcmps {

/// One output of a collapse: its time, the phase's kinetic energy and the front L.
struct CollapseSample {
  Real t, kinetic_energy, front;
};

/// The first output after the energy's peak from which it stays below fraction * peak (none if
/// the last output is above it).
std::optional<Real> energy_stop_time(std::span<const CollapseSample> history, Real fraction);

/// The first output from which the front stays within tolerance of its last value, if it has
/// stayed there for at least min_rest before the last output (none otherwise: still moving, or not
/// confirmed long enough; a front creeping less than tolerance per output is not yet stopped).
std::optional<Real> front_stop_time(std::span<const CollapseSample> history, Real tolerance, Real min_rest);

/// Fills in what output.front leaves unset from the initial main body of its phase (origin: its
/// back, base: its bottom, l0, h0), and records them under output.front of the resolved scene.
/// InputError when the phase has no particles to measure.
template <int D>
void resolve_front_reference(Scene& scene, const ParticleSet<D>& particles, const SceneContext<D>& context);

template <int D>
class CollapseRecorder final : public Recorder<D> {
 public:
  /// spec: with origin, base, l0 and h0 resolved (resolve_front_reference); g = |gravity|.
  CollapseRecorder(const FrontSpec& spec, Real spacing, Real g);
  void record(const RecordInput<D>& in, output::RunOutput& out) override;
  void finish(const RecordInput<D>& in, output::RunOutput& out) override;
  Json checkpoint_state() const override;
  void restore_checkpoint_state(const Json& state) override;

 private:
  void write_section(const RecordInput<D>& in, const std::vector<std::size_t>& members, output::RunOutput& out);
  FrontSpec spec_;
  Real spacing_ = 0;
  Real time_scale_ = 1;  // tau_c = sqrt(h0 / g)
  std::vector<CollapseSample> history_;
  std::vector<SurfacePoint> last_profile_;
  std::pair<Real, Real> last_{0, 0};  // L, H
  Index profiles_written_ = 0;
};

extern template class CollapseRecorder<2>;
extern template class CollapseRecorder<3>;
extern template void resolve_front_reference<2>(Scene&, const ParticleSet<2>&, const SceneContext<2>&);
extern template void resolve_front_reference<3>(Scene&, const ParticleSet<3>&, const SceneContext<3>&);

}  // namespace wcmps
