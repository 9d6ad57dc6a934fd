// The rheology contract (see rheology_contract.hpp).
#include "wcmps/models/rheology_contract.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace wcmps {

namespace {

// ||E'||: 0, 1e-300, ten points a decade from 1e-12 to 1e6 (a flow curve that dips within a
// decade is caught), 1e300.
std::vector<Real> rate_sweep() {
  std::vector<Real> s{0.0, 1e-300};
  for (int k = -120; k <= 60; ++k) s.push_back(std::pow(10.0, k / 10.0));
  s.push_back(1e300);
  return s;
}
// The stress may not fall by more than rounding between two points of the sweep.
constexpr Real stress_rounding = 1e-12;
const std::vector<Real> pressure_sweep{0.0, 1e-300, 1.0, 1e3, 1e6};

bool has(const std::vector<std::string>& v, std::string_view x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Bitwise equality (NaN-safe; -0 differs from +0).
bool same_bits(const std::vector<Real>& a, const std::vector<Real>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
  return true;
}

struct Outputs {
  std::vector<Real> viscosity, yield_stress;
  std::vector<std::uint8_t> yielded;
  bool operator==(const Outputs& o) const {
    return same_bits(viscosity, o.viscosity) && same_bits(yield_stress, o.yield_stress) && yielded == o.yielded;
  }
};

// The model on the inputs (s[i], p[i]) in blocks of `block`; p passed only when `with_pressure`, the
// optional outputs asked for only when `with_outputs`.
Outputs evaluate_blocks(const RheologyModel& model, const std::vector<Real>& s, const std::vector<Real>& p,
                        std::size_t block, bool with_pressure, bool with_outputs) {
  Outputs out{std::vector<Real>(s.size(), -1.0), std::vector<Real>(s.size(), -1.0),
              std::vector<std::uint8_t>(s.size(), 0)};
  for (std::size_t lo = 0; lo < s.size(); lo += block) {
    RheologyBlock b;
    b.count = std::min(block, s.size() - lo);
    b.strain_rate_norm = s.data() + lo;
    b.effective_pressure = with_pressure ? p.data() + lo : nullptr;
    b.viscosity = out.viscosity.data() + lo;
    b.yield_stress = with_outputs ? out.yield_stress.data() + lo : nullptr;
    b.yielded = with_outputs ? out.yielded.data() + lo : nullptr;
    model.evaluate(b);
  }
  return out;
}

}  // namespace

std::vector<std::string> check_rheology_contract(const RheologyModel& model) {
  std::vector<std::string> violations;
  auto violated = [&](const std::string& what) {
    for (const auto& v : violations)
      if (v.rfind(what.substr(0, what.find(':')), 0) == 0) return;  // one report per check
    violations.push_back(what);
  };
  const FieldUse use = model.fields();
  const bool reads_p = has(use.reads, "effective_pressure");
  const bool gives_yield = has(use.writes, "yield_stress");
  const bool gives_yielded = has(use.writes, "yielded");
  const Real bound = model.viscosity_bound();
  const std::vector<Real> rates = rate_sweep();

  std::vector<Real> all_s, all_p;  // every (s, p') pair, p' outermost
  for (Real p : pressure_sweep)
    for (Real s : rates) all_s.push_back(s), all_p.push_back(p);
  const Outputs singles = evaluate_blocks(model, all_s, all_p, 1, true, true);

  for (std::size_t k = 0; k < all_s.size(); ++k) {
    const Real s = all_s[k], p = all_p[k], eta = singles.viscosity[k];
    if (!(std::isfinite(eta) && eta > 0))
      violated(fmt::format("viscosity finite and > 0: eta = {} at ||E'|| = {}, p' = {}", eta, s, p));
    if (!(eta <= bound))
      violated(
          fmt::format("viscosity within viscosity_bound(): eta = {} > {} at ||E'|| = {}, p' = {}", eta, bound, s, p));
    if (k > 0 && all_p[k - 1] == p &&
        !(2 * eta * s >= 2 * singles.viscosity[k - 1] * all_s[k - 1] * (1 - stress_rounding)))
      violated(fmt::format("stress 2 eta ||E'|| non-decreasing in ||E'||: {} at ||E'|| = {} after {} at {}, p' = {}",
                           2 * eta * s, s, 2 * singles.viscosity[k - 1] * all_s[k - 1], all_s[k - 1], p));
    if (gives_yield && gives_yielded && singles.yielded[k] != (2 * eta * s > singles.yield_stress[k] ? 1 : 0))
      violated(fmt::format("yielded is 2 eta ||E'|| > tau_y: {} with eta = {}, tau_y = {} at ||E'|| = {}, p' = {}",
                           static_cast<int>(singles.yielded[k]), eta, singles.yield_stress[k], s, p));
  }
  // The block size, the optional outputs and an absent p' (when not read) change nothing.
  if (!(evaluate_blocks(model, all_s, all_p, all_s.size(), true, true) == singles))
    violated("a block of every input gives the single-particle results bit for bit");
  if (!same_bits(evaluate_blocks(model, all_s, all_p, 7, true, false).viscosity, singles.viscosity))
    violated("the viscosity is the same without the optional outputs (yield stress, yielded)");
  if (!reads_p && !same_bits(evaluate_blocks(model, all_s, all_p, 7, false, true).viscosity, singles.viscosity))
    violated("a model that does not read effective_pressure gives the same viscosity without it");

  // Concurrent blocks from 2 threads, as the core calls them: many small blocks, several rounds.
  std::vector<Real> many_s, many_p;
  for (int copy = 0; copy < 200; ++copy) {
    many_s.insert(many_s.end(), all_s.begin(), all_s.end());
    many_p.insert(many_p.end(), all_p.begin(), all_p.end());
  }
  const Outputs serial = evaluate_blocks(model, many_s, many_p, many_s.size(), true, true);
  constexpr std::size_t block = 37;  // not a divisor of the size: a short last block too
  const auto blocks = static_cast<std::int64_t>((many_s.size() + block - 1) / block);
  for (int round = 0; round < 3; ++round) {
    Outputs parallel{std::vector<Real>(many_s.size(), -1.0), std::vector<Real>(many_s.size(), -1.0),
                     std::vector<std::uint8_t>(many_s.size(), 0)};
#pragma omp parallel for num_threads(2) schedule(dynamic, 1)
    for (std::int64_t k = 0; k < blocks; ++k) {
      const std::size_t lo = static_cast<std::size_t>(k) * block;
      RheologyBlock b;
      b.count = std::min(block, many_s.size() - lo);
      b.strain_rate_norm = many_s.data() + lo;
      b.effective_pressure = many_p.data() + lo;
      b.viscosity = parallel.viscosity.data() + lo;
      b.yield_stress = parallel.yield_stress.data() + lo;
      b.yielded = parallel.yielded.data() + lo;
      model.evaluate(b);
    }
    if (!(parallel == serial))
      violated(fmt::format("blocks on 2 threads give the serial results bit for bit (round {})", round));
  }
  return violations;
}

}  // namespace wcmps
