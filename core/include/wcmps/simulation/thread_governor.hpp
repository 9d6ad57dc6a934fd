#pragma once
// The thread count of a run, chosen from the wall time its steps take (docs/benchmarks.md, "A
// loaded machine"). On a shared workstation other processes may take the cores: then each of a
// step's barriers waits for a descheduled thread, and two threads can run several times slower
// than one. The governor runs windows of steps (at least min_window_steps and window_seconds of
// wall time) at the current count and, now and then, one window at a neighbouring count of the
// ladder max, max/2, ..., 1, then one more at the current count; it moves to the probed count
// when that took less time per step than the mean of the windows around it (so a step cost that
// drifts, as a flow speeds up, favours neither). A probe that loses
// doubles the windows until the next one (up to max_probe_every), so a quiet machine pays for
// probing about 1 % of its time. Every field of the state is computed identically for any thread
// count (docs/benchmarks.md), so changing the count changes no result, only the time.
#include "wcmps/base/real.hpp"

#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wcmps {

struct ThreadGovernorSettings {
  int max_threads = 1;           // the largest count (--threads); 1: the governor never changes it
  double window_seconds = 0.25;  // the least wall time of a window
  Index min_window_steps = 3;    // the least steps of a window
  int probe_every = 1;           // windows at the current count before the first probe
  int max_probe_every = 64;      // the most windows between probes
  double margin = 0.05;          // a probe must be this much faster per step to be kept
};

/// A change of the thread count the governor kept (a probe that won).
struct ThreadChange {
  Index step = 0;  // the steps recorded when it was made
  int from = 0, to = 0;
  double seconds_per_step_from = 0, seconds_per_step_to = 0;
};

class ThreadGovernor {
 public:
  explicit ThreadGovernor(const ThreadGovernorSettings& s);

  /// The thread count for the next step.
  int threads() const noexcept { return ladder_[current_]; }
  /// Records a step that took `seconds` of wall time on threads(); returns the count for the next
  /// step, and the change kept, if this step ended a winning probe.
  int record_step(double seconds, std::optional<ThreadChange>* kept = nullptr);
  /// The steps recorded at each thread count.
  const std::map<int, Index>& steps_per_count() const noexcept { return steps_at_; }
  /// "2 threads for 870 steps, 1 thread for 130 steps".
  std::string summary() const;

 private:
  ThreadGovernorSettings s_;
  std::vector<int> ladder_;  // max, max/2, ..., 1 (distinct)
  std::size_t current_ = 0;  // index into ladder_ of the count that runs now
  std::size_t steady_ = 0;   // during a probe the count it returns to; during the window after, the probed one
  enum class Phase { steady, probe, confirm };
  Phase phase_ = Phase::steady;  // probe: a window at the probed count; confirm: one more at the steady count
  bool probe_down_next_ = true;  // probes alternate between fewer and more threads
  Index window_steps_ = 0;
  double window_seconds_ = 0;
  double steady_per_step_ = 0;  // seconds per step of the last steady window
  double probe_per_step_ = 0;   // seconds per step of the probe window
  int windows_since_probe_ = 0;
  int probe_every_;
  Index steps_ = 0;
  std::map<int, Index> steps_at_;
};

}  // namespace wcmps
