#pragma once
// Checkpoints of a run (docs/robustness.md, "Checkpoints"): OUT/checkpoints/checkpoint_NNNNNN.wcp
// (NNNNNN: the step), the full state needed to continue bit for bit: every particle field, the
// simulation's own state (time, step, last dt and limiter, maxima, hooks' state), the run loop's
// progress, the recorders' histories, the output's tables and collection; and, to refuse a
// checkpoint that does not belong to the scene, the resolved scene and the plugins' names and
// versions. The container is output/checkpoint_file.hpp's.
#include "wcmps/measure/recorder.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace wcmps {

/// The run loop's own progress, kept with the simulation's state.
struct RunProgress {
  Index output_index = 0;     // the number of the next output
  Real next_output = 0;       // [s]
  Real last_output_time = 0;  // [s]
  Real mach_warned = 0;       // the last figure each rate-limited warning was given at
  Real density_warned = 0;
};

template <int D>
using Recorders = std::vector<std::unique_ptr<Recorder<D>>>;

/// Writes a checkpoint of the current state into out.dir()/checkpoints/ (atomically), keeps the
/// newest `keep` and returns the file written. IoError on failure.
template <int D>
std::filesystem::path write_checkpoint(const Simulation<D>& sim, const output::RunOutput& out,
                                       const Recorders<D>& recorders, const RunProgress& progress, Index keep);

/// Restores the state of `file` into a simulation built from the same scene, its output and
/// recorders; returns the run loop's progress. InputError naming the file and the mismatch: not a
/// checkpoint, corrupt, another scene (the first key that differs; time.t_end and
/// output.checkpoint may change), other plugins or plugin versions, other particle fields.
template <int D>
RunProgress restore_checkpoint(const std::filesystem::path& file, Simulation<D>& sim, output::RunOutput& out,
                               Recorders<D>& recorders);

/// The checkpoints in an output folder, newest (highest step) first.
std::vector<std::filesystem::path> checkpoint_files(const std::filesystem::path& out_dir);

/// The checkpoint `which` names: a path, or "latest", the newest in out_dir/checkpoints that reads
/// whole (a corrupt newer one is skipped with a warning). InputError when there is none.
std::filesystem::path resolve_checkpoint(const std::filesystem::path& out_dir, const std::string& which);

}  // namespace wcmps
