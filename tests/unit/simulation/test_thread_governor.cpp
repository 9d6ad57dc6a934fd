// The thread governor (simulation/thread_governor.hpp) on step times given to it: it keeps the
// count while its probes lose, moves to fewer threads when they win (a loaded machine), comes back
// when more threads win again, and probes less often while its probes keep losing.
#include "wcmps/simulation/thread_governor.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <functional>

using namespace wcmps;

namespace {

ThreadGovernorSettings settings(int max_threads) {
  ThreadGovernorSettings s;
  s.max_threads = max_threads;
  s.window_seconds = 1.0;  // with the 0.1 s steps below: windows of 10 steps
  s.min_window_steps = 5;
  s.probe_every = 4;
  s.max_probe_every = 16;
  return s;
}

// Runs `steps` steps whose time is seconds_at(threads); returns the steps run at each count.
std::map<int, Index> run(ThreadGovernor& g, int steps, const std::function<double(int)>& seconds_at) {
  std::map<int, Index> at;
  for (int k = 0; k < steps; ++k) {
    ++at[g.threads()];
    g.record_step(seconds_at(g.threads()));
  }
  return at;
}

}  // namespace

TEST_CASE("thread governor: one thread asked for, one thread always") {
  ThreadGovernor g(settings(1));
  const auto at = run(g, 500, [](int) { return 0.1; });
  CHECK(at.size() == 1);
  CHECK(at.at(1) == 500);
}

TEST_CASE("thread governor: on a quiet machine it stays at the most threads, probing ever less") {
  ThreadGovernor g(settings(2));
  // Two threads 1.8 times faster than one.
  const auto at = run(g, 2000, [](int t) { return t == 2 ? 0.1 / 1.8 : 0.1; });
  CHECK(g.threads() == 2);
  // 2000 steps of 0.056 s are about 111 windows of 1 s; with probes after 4, 8, 16, 16, ... windows
  // that is 7 probe windows of 10 or 11 steps (0.1 s each: ten of them may add up to just under
  // 1 s); without the backoff it would be 22 probes, about 240 steps.
  CAPTURE(at.at(1));
  CHECK(at.at(1) <= 7 * 11);
  CHECK(at.at(1) >= 10);  // it did probe
  CHECK(g.summary().find("2 threads for") == 0);
}

TEST_CASE("thread governor: under load it moves to fewer threads and back when the load goes") {
  ThreadGovernor g(settings(2));
  // Loaded: two threads 4 times slower than one.
  run(g, 300, [](int t) { return t == 2 ? 0.4 : 0.1; });
  CHECK(g.threads() == 1);
  // Quiet again: two threads faster; a probe finds it within a few windows.
  const auto at = run(g, 400, [](int t) { return t == 2 ? 0.05 : 0.1; });
  CHECK(g.threads() == 2);
  CHECK(at.at(2) > at.at(1));
}

TEST_CASE("thread governor: a probe within the margin does not move it") {
  ThreadGovernor g(settings(2));
  // One thread 3 % faster than two: inside the 5 % margin, so two stay.
  run(g, 1000, [](int t) { return t == 2 ? 0.1 : 0.097; });
  CHECK(g.threads() == 2);
}

TEST_CASE("thread governor: the ladder halves from the most threads down to one") {
  ThreadGovernor g(settings(6));  // 6, 3, 1
  // The time per step is least at 3 threads.
  run(g, 3000, [](int t) { return t == 6 ? 0.3 : t == 3 ? 0.1 : 0.2; });
  CHECK(g.threads() == 3);
  std::optional<ThreadChange> kept;
  ThreadGovernor h(settings(4));  // 4, 2, 1
  bool changed = false;
  for (int k = 0; k < 500 && !changed; ++k) {
    h.record_step(h.threads() == 4 ? 0.5 : 0.1, &kept);
    changed = kept.has_value();
  }
  REQUIRE(changed);
  CHECK(kept->from == 4);
  CHECK(kept->to == 2);
  CHECK(kept->seconds_per_step_to < kept->seconds_per_step_from);
}

TEST_CASE("thread governor: a step cost that falls as the run goes on does not make it switch") {
  // Two threads 1.1 times faster than one, and the cost of a step falling by 20 % per second of
  // the run (a flow coming to rest). A probe window at one thread, compared with the window before
  // it alone, would look 1.1 / 1.25 = 0.88 times as costly and win; against the mean of the
  // windows before and after it, it loses.
  ThreadGovernor g(settings(2));
  double elapsed = 0;
  bool changed = false;
  Index steps = 0;
  std::optional<ThreadChange> kept;
  while (elapsed < 15) {
    const double base = 0.1 * std::pow(0.8, elapsed);
    const double seconds = g.threads() == 2 ? base / 1.1 : base;
    elapsed += seconds;
    g.record_step(seconds, &kept);
    changed = changed || kept.has_value();
    ++steps;
  }
  CHECK(steps > 500);
  CHECK_FALSE(changed);
  CHECK(g.steps_per_count().at(2) > 2 * g.steps_per_count().at(1));  // one thread: the probes only
}
