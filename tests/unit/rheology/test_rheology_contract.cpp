// The contract every rheology model must keep, run over every rheology the registry holds after
// loading all built-in plugins. A model without sample parameters in the table below fails the
// test, so a new built-in model cannot slip by: add its samples here.
//
// For each sample, over a sweep of ||E'|| (0, 1e-300, 1e-12 ... 1e6, 1e300) and p':
// - the viscosity is finite and > 0 (the viscous operators and the time-step limit divide by it);
// - the simple-shear stress 2 eta s is non-decreasing in s at fixed p' (a decreasing flow curve
//   is ill-posed); compared exactly: the laws are strictly increasing and the samples are a
//   decade apart, far more than rounding (1e-16 relative) can reverse;
// - eta <= viscosity_bound() (the core's viscous time-step limit relies on it), exactly;
// - a block of N particles gives the N single-particle results bit for bit, with and without the
//   yield-stress output, and without p' when the model does not require it (the core passes no
//   p' array then): the core's block size must not change results;
// - blocks evaluated concurrently from 2 OpenMP threads give the serial results bit for bit.
#include <doctest/doctest.h>
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "unit/rheology/rheology_test_support.hpp"

using wcmps::Json;
using wcmps::ModelKind;
using wcmps::Real;
using wcmps::RheologyBlock;
using wcmps::RheologyModel;
using wcmps::testing::BuiltinRheologies;

namespace {

// Sample parameters per model name: the cases of the paper and a few corners of each law.
const std::map<std::string, std::vector<Json>>& samples() {
  static const std::map<std::string, std::vector<Json>> table{
      {"newtonian", {{{"viscosity", 1e-3}}, {{"viscosity", 50.0}}}},
      {"herschel_bulkley",
       {// The paper's dry reference material (docs/paper_notes.md, "Dry reference model").
        {{"eta_0", 1.5}, {"beta", 0.4}, {"m", 50.0}, {"eta_max", 3000.0}, {"friction_angle_deg", 22.0}},
        {{"regularisation", "biviscous"}, {"eta_0", 1.5}, {"beta", 0.4}, {"eta_max", 3000.0}, {"cohesion", 10.0},
         {"mu_s", 0.4}},
        {{"eta_0", 0.25}, {"beta", 1.0}, {"m", 200.0}, {"mu_s", 0.5}},  // no cap: bound +inf
        {{"eta_0", 2.0}, {"beta", 0.1}, {"m", 1e6}, {"eta_max", 1e5}, {"cohesion", 5.0}}}},
      {"bingham",
       {// The paper's Poiseuille case: constant yield stress, natural bound eta_0 + m tau_y / 2.
        {{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}},
        {{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 100.0}, {"mu_s", 0.4}},
        {{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 100.0}},
        {{"eta_0", 1e-3}, {"m", 50.0}, {"friction_angle_deg", 22.0}, {"friction_law", "tan"}, {"eta_max", 1e4}}}},
      {"mu_i",
       {// docs/reference_data.md section 5 (Jop et al. 2006) with the beads of section 3.
        {{"mu_s", 0.3819}, {"mu_2", 0.6435}, {"I0", 0.279}, {"grain_diameter", 1.15e-3}, {"grain_density", 2500.0},
         {"m", 50.0}, {"eta_max", 1e4}},
        {{"mu_s", 0.3819}, {"mu_2", 0.6435}, {"I0", 0.279}, {"grain_diameter", 1.15e-3}, {"grain_density", 2500.0},
         {"m", 1e6}, {"eta_max", 1e8}, {"eta_0", 1e-9}}}},
  };
  return table;
}

std::vector<Real> rate_sweep() {
  std::vector<Real> s{0.0, 1e-300};
  for (int k = -12; k <= 6; ++k) s.push_back(std::pow(10.0, k));
  s.push_back(1e300);
  return s;
}
const std::vector<Real> pressure_sweep{0.0, 1e-300, 1.0, 1e3, 1e6};

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Bitwise equality of two arrays of doubles (NaN-safe, and -0 differs from +0).
bool same_bits(const std::vector<Real>& a, const std::vector<Real>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

// The model's outputs for the inputs (s[i], p[i]) in blocks of `block` particles; p is passed only
// when `with_pressure`, the yield stress asked for only when `with_yield`.
struct Outputs {
  std::vector<Real> viscosity, yield_stress;
};
Outputs evaluate_blocks(const RheologyModel& model, const std::vector<Real>& s, const std::vector<Real>& p,
                        std::size_t block, bool with_pressure, bool with_yield) {
  Outputs out{std::vector<Real>(s.size(), -1.0), std::vector<Real>(s.size(), -1.0)};
  for (std::size_t lo = 0; lo < s.size(); lo += block) {
    RheologyBlock b;
    b.count = std::min(block, s.size() - lo);
    b.strain_rate_norm = s.data() + lo;
    b.effective_pressure = with_pressure ? p.data() + lo : nullptr;
    b.viscosity = out.viscosity.data() + lo;
    b.yield_stress = with_yield ? out.yield_stress.data() + lo : nullptr;
    model.evaluate(b);
  }
  return out;
}

}  // namespace

TEST_CASE("rheology: contract of every registered rheology model, over its sample parameters") {
  const BuiltinRheologies b;
  const std::vector<std::string> names = b.registry.names(ModelKind::rheology);
  // The granular models of this issue are among them (the loader found their plugins).
  for (const char* expected : {"bingham", "herschel_bulkley", "mu_i", "newtonian"}) CHECK(contains(names, expected));

  const std::vector<Real> rates = rate_sweep();
  // Every (s, p') pair, p' outermost: the input of the block tests.
  std::vector<Real> all_s, all_p;
  for (Real p : pressure_sweep)
    for (Real s : rates) all_s.push_back(s), all_p.push_back(p);

  for (const std::string& name : names) {
    CAPTURE(name);
    const auto it = samples().find(name);
    if (it == samples().end()) {
      FAIL_CHECK("rheology model '" << name << "' has no sample parameters in the contract test's table: add some");
      continue;
    }
    for (const Json& parameters : it->second) {
      CAPTURE(parameters.dump());
      const auto model = b.make(name, parameters);
      const bool needs_p = contains(model->fields().reads, "effective_pressure");
      const bool gives_yield = contains(model->fields().writes, "yield_stress");
      const bool gives_yielded = contains(model->fields().writes, "yielded");
      const Real bound = model->viscosity_bound();

      // Finite, positive, bounded viscosity; non-decreasing stress.
      for (Real p : pressure_sweep) {
        Real previous_stress = -1.0;
        for (Real s : rates) {
          CAPTURE(p);
          CAPTURE(s);
          const auto point = wcmps::testing::evaluate_one(*model, s, p);
          const Real eta = point.viscosity;
          // The yielded flag is the criterion ||tau|| = 2 eta ||E'|| > tau_y of the model's own tau_y.
          if (gives_yielded) CHECK(point.yielded == (2 * eta * s > point.yield_stress ? 1 : 0));
          CHECK(std::isfinite(eta));
          CHECK(eta > 0);
          CHECK(eta <= bound);
          const Real stress = 2.0 * eta * s;
          CHECK(stress >= previous_stress);
          previous_stress = stress;
        }
      }

      // One block of everything equals one particle at a time, bit for bit.
      const Outputs whole = evaluate_blocks(*model, all_s, all_p, all_s.size(), true, gives_yield);
      const Outputs singles = evaluate_blocks(*model, all_s, all_p, 1, true, gives_yield);
      CHECK(same_bits(whole.viscosity, singles.viscosity));
      if (gives_yield) CHECK(same_bits(whole.yield_stress, singles.yield_stress));
      // Not asking for the yield stress changes nothing else.
      CHECK(same_bits(evaluate_blocks(*model, all_s, all_p, 7, true, false).viscosity, whole.viscosity));
      // A model that does not require p' must not read it (the core passes none then).
      if (!needs_p) CHECK(same_bits(evaluate_blocks(*model, all_s, all_p, 7, false, gives_yield).viscosity, whole.viscosity));

      // Concurrent blocks from 2 OpenMP threads, as the core calls them (one block per iteration,
      // each writing its own range), equal the serial result bit for bit. A race inside a model
      // shows only when both threads hit it at once: many small blocks, several rounds.
      std::vector<Real> many_s, many_p;
      for (int copy = 0; copy < 200; ++copy) {
        many_s.insert(many_s.end(), all_s.begin(), all_s.end());
        many_p.insert(many_p.end(), all_p.begin(), all_p.end());
      }
      const Outputs serial = evaluate_blocks(*model, many_s, many_p, many_s.size(), true, gives_yield);
      constexpr std::size_t block = 37;  // not a divisor of the size: a short last block too
      const auto blocks = static_cast<std::int64_t>((many_s.size() + block - 1) / block);
      for (int round = 0; round < 3; ++round) {
        Outputs parallel{std::vector<Real>(many_s.size(), -1.0), std::vector<Real>(many_s.size(), -1.0)};
        int team = 0;
#pragma omp parallel num_threads(2)
        {
#pragma omp single
          team = omp_get_num_threads();
#pragma omp for schedule(dynamic, 1)
          for (std::int64_t k = 0; k < blocks; ++k) {
            const std::size_t lo = static_cast<std::size_t>(k) * block;
            RheologyBlock blk;
            blk.count = std::min(block, many_s.size() - lo);
            blk.strain_rate_norm = many_s.data() + lo;
            blk.effective_pressure = many_p.data() + lo;
            blk.viscosity = parallel.viscosity.data() + lo;
            blk.yield_stress = gives_yield ? parallel.yield_stress.data() + lo : nullptr;
            model->evaluate(blk);
          }
        }
        CAPTURE(round);
        CHECK(team == 2);
        CHECK(same_bits(parallel.viscosity, serial.viscosity));
        if (gives_yield) CHECK(same_bits(parallel.yield_stress, serial.yield_stress));
      }
    }
  }
}
