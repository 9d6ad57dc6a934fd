// The two stop times of deposit.csv (collapse_recorder.hpp): by the kinetic energy against its
// peak, and by the front against its final place (at rest for min_rest), on hand-made histories
// whose answers are known.
#include "wcmps/measure/collapse_recorder.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using wcmps::CollapseSample;
using wcmps::Real;

namespace {

// Samples at t = 0, 0.1, ... with the given energies and fronts.
std::vector<CollapseSample> history(const std::vector<Real>& energy, const std::vector<Real>& front) {
  std::vector<CollapseSample> h;
  for (std::size_t k = 0; k < energy.size(); ++k) h.push_back({0.1 * static_cast<Real>(k), energy[k], front[k]});
  return h;
}

}  // namespace

TEST_CASE("energy stop time: the first output after the peak from which the energy stays below the fraction") {
  const std::vector<Real> front(7, 1.0);
  // Peak 10 at t = 0.1; below 1 % (0.1) from t = 0.4 on, after a rebound above it at t = 0.3.
  auto h = history({0, 10, 0.05, 0.2, 0.09, 0.01, 0.001}, front);
  const auto one_percent = wcmps::energy_stop_time(h, 0.01);
  REQUIRE(one_percent);
  CHECK(*one_percent == doctest::Approx(0.4));
  // With a 5 % threshold the rebound (0.2 < 0.5) no longer counts: stopped from t = 0.2.
  const auto five_percent = wcmps::energy_stop_time(h, 0.05);
  REQUIRE(five_percent);
  CHECK(*five_percent == doctest::Approx(0.2));
  // Still above the threshold at the last output: no stop.
  h.back().kinetic_energy = 0.5;
  CHECK_FALSE(wcmps::energy_stop_time(h, 0.01));
  // Energy zero throughout (nothing moved), or a NaN at the end: no stop.
  CHECK_FALSE(wcmps::energy_stop_time(history({0, 0, 0}, {1, 1, 1}), 0.01));
  CHECK_FALSE(wcmps::energy_stop_time(history({0, 10, std::nan("")}, {1, 1, 1}), 0.01));
  // A NaN first sample is not taken as the peak: the stop is still found after the real one.
  const auto after_nan = wcmps::energy_stop_time(history({std::nan(""), 10, 0.01}, {1, 1, 1}), 0.01);
  REQUIRE(after_nan);
  CHECK(*after_nan == doctest::Approx(0.2));
  CHECK_FALSE(wcmps::energy_stop_time({}, 0.01));
}

TEST_CASE("front stop time: the first output from which the front stays within the tolerance, at rest long enough") {
  const std::vector<Real> energy(6, 1.0);
  // Outputs every 0.1; the front reaches 0.18 within 0.001 at t = 0.3 and stays to t = 0.5.
  auto h = history(energy, {0.10, 0.14, 0.170, 0.1795, 0.1802, 0.18});
  const auto at_rest = wcmps::front_stop_time(h, 0.001, 0.15);
  REQUIRE(at_rest);
  CHECK(*at_rest == doctest::Approx(0.3));
  // A tolerance of 0.011 takes in t = 0.2 too.
  const auto wider = wcmps::front_stop_time(h, 0.011, 0.15);
  REQUIRE(wider);
  CHECK(*wider == doctest::Approx(0.2));
  // At rest for 0.2 only (t = 0.3 to 0.5): not confirmed when 0.25 is asked for.
  CHECK_FALSE(wcmps::front_stop_time(h, 0.001, 0.25));
  // A front that left the tolerance after having been inside it restarts the count: within
  // 0.001 at t = 0.2, out at t = 0.3, back from t = 0.4 on, so stopped from t = 0.4.
  h = history(energy, {0.10, 0.14, 0.1795, 0.170, 0.1799, 0.18});
  const auto restarted = wcmps::front_stop_time(h, 0.001, 0.05);
  REQUIRE(restarted);
  CHECK(*restarted == doctest::Approx(0.4));
  // A front creeping by less than the tolerance per output is not stopped unless it stays within
  // the tolerance of its last value for min_rest: at 0.0008 per output it is for 0.1 (from
  // t = 0.4), so a min_rest of 0.05 takes it as stopped and one of 0.15 does not.
  h = history(energy, {0.1700, 0.1708, 0.1716, 0.1724, 0.1732, 0.1740});
  const auto creeping = wcmps::front_stop_time(h, 0.001, 0.05);
  REQUIRE(creeping);
  CHECK(*creeping == doctest::Approx(0.4));
  CHECK_FALSE(wcmps::front_stop_time(h, 0.001, 0.15));
  // Still moving at the end (only the last output is at the final place): no stop.
  CHECK_FALSE(wcmps::front_stop_time(history(energy, {0.10, 0.12, 0.14, 0.16, 0.17, 0.18}), 0.001, 0.1));
  CHECK_FALSE(wcmps::front_stop_time(history({1}, {0.1}), 0.001, 0.1));
  CHECK_FALSE(wcmps::front_stop_time({}, 0.001, 0.1));
}
