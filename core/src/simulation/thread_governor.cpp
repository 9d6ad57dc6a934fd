// The thread count of a run from the wall time of its steps (see thread_governor.hpp).
#include "wcmps/simulation/thread_governor.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <utility>

namespace wcmps {

ThreadGovernor::ThreadGovernor(const ThreadGovernorSettings& s) : s_(s), probe_every_(std::max(s.probe_every, 1)) {
  for (int t = std::max(s.max_threads, 1); t >= 1; t /= 2)
    if (ladder_.empty() || ladder_.back() != t) ladder_.push_back(t);
  if (ladder_.back() != 1) ladder_.push_back(1);
}

int ThreadGovernor::record_step(double seconds, std::optional<ThreadChange>* kept) {
  ++steps_;
  ++steps_at_[threads()];
  if (kept) kept->reset();
  if (ladder_.size() < 2) return threads();
  ++window_steps_;
  window_seconds_ += std::max(seconds, 0.0);
  if (window_steps_ < s_.min_window_steps || window_seconds_ < s_.window_seconds) return threads();
  const double per_step = window_seconds_ / static_cast<double>(window_steps_);
  window_steps_ = 0;
  window_seconds_ = 0;
  if (phase_ == Phase::probe) {  // back to the steady count for one more window
    probe_per_step_ = per_step;
    std::swap(current_, steady_);
    phase_ = Phase::confirm;
    return threads();
  }
  if (phase_ == Phase::confirm) {
    // The probe against the steady windows before and after it: a step cost that drifts (a flow
    // speeding up, the CG taking more iterations) shifts both alike.
    phase_ = Phase::steady;
    windows_since_probe_ = 0;
    const double steady = 0.5 * (steady_per_step_ + per_step);
    if (probe_per_step_ < (1 - s_.margin) * steady) {  // the probe won: move there
      if (kept) *kept = ThreadChange{steps_, ladder_[current_], ladder_[steady_], steady, probe_per_step_};
      current_ = steady_;
      steady_per_step_ = probe_per_step_;  // the cost at the new count, until its own window
      probe_every_ = std::max(s_.probe_every, 1);
    } else {  // stay, and probe less often
      steady_ = current_;
      steady_per_step_ = per_step;
      probe_every_ = std::min(2 * probe_every_, std::max(s_.max_probe_every, 1));
    }
    return threads();
  }
  steady_per_step_ = per_step;
  if (++windows_since_probe_ < probe_every_) return threads();
  // A probe: one step along the ladder, alternately towards fewer and more threads.
  const bool can_down = current_ + 1 < ladder_.size(), can_up = current_ > 0;
  const bool down = can_down && (probe_down_next_ || !can_up);
  probe_down_next_ = !down;
  steady_ = current_;
  current_ = down ? current_ + 1 : current_ - 1;
  phase_ = Phase::probe;
  return threads();
}

std::string ThreadGovernor::summary() const {
  std::string out;
  for (auto it = steps_at_.rbegin(); it != steps_at_.rend(); ++it) {
    if (!out.empty()) out += ", ";
    out += fmt::format("{} thread{} for {} step{}", it->first, it->first == 1 ? "" : "s", it->second,
                       it->second == 1 ? "" : "s");
  }
  return out.empty() ? "no step" : out;
}

}  // namespace wcmps
