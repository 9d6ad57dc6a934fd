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

/// A checkpoint read, checked and restored into the simulation; what the recorders and the output
/// folder take from it later, once the run holds OUT (every value here is checked already).
struct RestoredCheckpoint {
  std::filesystem::path file;
  RunProgress progress;
  Json recorders;  // one state per recorder of the scene, in order
  Json output;     // RunOutput::checkpoint_state()
};

/// Restores the checkpoint `which` names (a path, or "latest": the newest in out_dir/checkpoints
/// that reads whole; a newer one that does not, or is larger than this run's checkpoint can be, is
/// skipped with a warning) into a simulation built from the same scene. Nothing in out_dir is
/// written. A checkpoint is input like a scene (docs/robustness.md, "Checkpoints"): InputError
/// naming the file, the section and the value for anything that does not fit this run: not a
/// checkpoint, corrupt, too large, another scene (the first key that differs; time.t_end and
/// output.checkpoint may change), other plugins or versions, other particle fields, a particle
/// kind, phase or id that the scene does not generate, a position outside the domain, a value that
/// is not finite, a count or time out of range, a table the run does not write, an output the
/// folder does not hold.
template <int D>
RestoredCheckpoint restore_checkpoint(const std::filesystem::path& out_dir, const std::string& which,
                                      Simulation<D>& sim);

/// The largest checkpoint file a run of this simulation writes: its particle fields, the sections'
/// framing and at most 256 MiB of documents (tables, histories, the scene).
template <int D>
std::uint64_t checkpoint_size_limit(const Simulation<D>& sim);

/// The checkpoints in an output folder, newest (highest step) first.
std::vector<std::filesystem::path> checkpoint_files(const std::filesystem::path& out_dir);

}  // namespace wcmps
