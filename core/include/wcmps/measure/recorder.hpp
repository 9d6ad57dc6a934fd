#pragma once
// Recorders: measurements a scene asks for by name under `output` (output.front: the collapse
// recorder; output.profile: the velocity-profile recorder), none by default. The run loop calls
// each at every output and once at the end; a recorder sees the particles and the scene's
// constants, not the simulation, so it runs the same on a restarted run or on a sub-domain's
// gathered particles.
#include "wcmps/models/model_context.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/particles/particle_set.hpp"
#include "wcmps/scene/scene.hpp"

#include <memory>
#include <vector>

namespace wcmps {

/// What a recorder reads at one output.
template <int D>
struct RecordInput {
  Real time = 0;
  const ParticleSet<D>& particles;
  const SceneContext<D>& scene;
};

template <int D>
class Recorder {
 public:
  virtual ~Recorder() = default;
  /// One output (the initial state included).
  virtual void record(const RecordInput<D>& in, output::RunOutput& out) = 0;
  /// The end of the run (not after a fault).
  virtual void finish(const RecordInput<D>& in, output::RunOutput& out) {
    (void)in;
    (void)out;
  }
  /// What it has gathered so far (a history for a measure at the end), for a checkpoint.
  virtual Json checkpoint_state() const { return nullptr; }
  /// Takes back checkpoint_state() on a restart, before the next output.
  virtual void restore_checkpoint_state(const Json& state) { (void)state; }
};

/// The recorders the scene names (scene.output), in a fixed order.
template <int D>
std::vector<std::unique_ptr<Recorder<D>>> make_recorders(const Scene& scene, const SceneContext<D>& context);

extern template std::vector<std::unique_ptr<Recorder<2>>> make_recorders<2>(const Scene&, const SceneContext<2>&);
extern template std::vector<std::unique_ptr<Recorder<3>>> make_recorders<3>(const Scene&, const SceneContext<3>&);

}  // namespace wcmps
