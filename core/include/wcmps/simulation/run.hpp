#pragma once
// The run loop: steps a simulation to t_end, writes output every interval, logs progress,
// runs the guards after every step and turns a fault into a written failure state.
#include "wcmps/output/run_output.hpp"
#include "wcmps/simulation/checkpoint.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace wcmps {

struct RunOptions {
  std::optional<Index> max_steps;                 // stop once the run has taken this many steps
  bool progress = true;                           // progress lines on the console
  const RestoredCheckpoint* restart = nullptr;    // continue from this checkpoint, restored into the simulation
  const std::atomic<int>* stop_signal = nullptr;  // non-zero (a signal number): stop after the current step
  std::function<void()> started;                  // called once the initial state is written or restored
  // The thread count follows the time the steps take, up to OpenMP's count at the start
  // (simulation/thread_governor.hpp); false: that count throughout (wcmps run --fixed-threads).
  bool adapt_threads = true;
};

struct RunSummary {
  Index steps = 0;
  Real time = 0;
  Real wall_seconds = 0;
  Real max_mach = 0;
  Real max_density_error = 0;                            // the largest compression n*/n0 - 1 (guards.max_density_error)
  std::string stopped_by;                                // "t_end" | "max_steps" | "signal"
  int signal = 0;                                        // the signal that stopped the run
  std::optional<std::filesystem::path> last_checkpoint;  // the last checkpoint written, if any
  std::string threads_used;                              // the steps run at each thread count
};

/// Runs to the end time (or to max_steps, or to a stop signal: then it finishes the step, writes
/// the end-of-run files and a checkpoint). Throws NumericalError (after writing the state at
/// failure, the diagnostics and the PVD) on a run-time fault, IoError on an output failure.
template <int D>
RunSummary run_simulation(Simulation<D>& sim, output::RunOutput& out, const RunOptions& options);

extern template RunSummary run_simulation<2>(Simulation<2>&, output::RunOutput&, const RunOptions&);
extern template RunSummary run_simulation<3>(Simulation<3>&, output::RunOutput&, const RunOptions&);

}  // namespace wcmps
