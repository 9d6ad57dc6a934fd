// The contract every rheology model must keep (models/rheology_contract.hpp), run over every
// rheology the registry holds after loading all built-in plugins. A model without sample
// parameters in the table below fails the test, so a new built-in model cannot slip by: add its
// samples here. A user's plugin is checked the same way by `wcmps plugins NAME --contract JSON`.
// Also: the contract catches a model that breaks it (a decreasing flow curve, a viscosity above its
// bound, a non-finite viscosity), so that it can fail.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "unit/rheology/rheology_test_support.hpp"
#include "wcmps/models/rheology_contract.hpp"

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
        {{"regularisation", "biviscous"},
         {"eta_0", 1.5},
         {"beta", 0.4},
         {"eta_max", 3000.0},
         {"cohesion", 10.0},
         {"mu_s", 0.4}},
        {{"eta_0", 0.25}, {"beta", 1.0}, {"m", 200.0}, {"mu_s", 0.5}},  // no cap: bound +inf
        {{"eta_0", 2.0}, {"beta", 0.1}, {"m", 1e6}, {"eta_max", 1e5}, {"cohesion", 5.0}},
        // Shear-thickening: unbounded without a cap; without cohesion, the floor at rest.
        {{"eta_0", 0.2}, {"beta", 1.5}, {"m", 100.0}, {"cohesion", 2.0}},
        {{"regularisation", "biviscous"}, {"eta_0", 0.2}, {"beta", 2.0}, {"eta_max", 10.0}, {"eta_min", 1e-3}}}},
      {"bingham",
       {// The paper's Poiseuille case: constant yield stress, natural bound eta_0 + m tau_y / 2.
        {{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}},
        {{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 100.0}, {"mu_s", 0.4}},
        {{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 100.0}},
        {{"eta_0", 1e-3}, {"m", 50.0}, {"friction_angle_deg", 22.0}, {"friction_law", "tan"}, {"eta_max", 1e4}}}},
      {"mu_i",
       {// docs/reference_data.md section 5 (Jop et al. 2006) with the beads of section 3.
        {{"mu_s", 0.3819},
         {"mu_2", 0.6435},
         {"I0", 0.279},
         {"grain_diameter", 1.15e-3},
         {"grain_density", 2500.0},
         {"m", 50.0},
         {"eta_max", 1e4}},
        {{"mu_s", 0.3819},
         {"mu_2", 0.6435},
         {"I0", 0.279},
         {"grain_diameter", 1.15e-3},
         {"grain_density", 2500.0},
         {"m", 1e6},
         {"eta_max", 1e8},
         {"eta_0", 1e-9}}}},
  };
  return table;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

// Models that break the contract on purpose, one way each.
struct Decreasing final : RheologyModel {  // eta = 1 / (1 + s)^2: the stress s / (1 + s)^2 falls for s > 1
  void evaluate(const RheologyBlock& b) const noexcept override {
    for (std::size_t i = 0; i < b.count; ++i)
      b.viscosity[i] = 1 / ((1 + b.strain_rate_norm[i]) * (1 + b.strain_rate_norm[i]));
  }
};
struct AboveBound final : RheologyModel {  // eta = 2 with a claimed bound of 1
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, 2.0); }
  Real viscosity_bound() const noexcept override { return 1.0; }
};
struct Singular final : RheologyModel {  // eta = 1 / s: infinite at rest
  void evaluate(const RheologyBlock& b) const noexcept override {
    for (std::size_t i = 0; i < b.count; ++i) b.viscosity[i] = 1 / b.strain_rate_norm[i];
  }
};

}  // namespace

TEST_CASE("rheology: contract of every registered rheology model, over its sample parameters") {
  const BuiltinRheologies b;
  const std::vector<std::string> names = b.registry.names(ModelKind::rheology);
  // The granular models are among them (the loader found their plugins).
  for (const char* expected : {"bingham", "herschel_bulkley", "mu_i", "newtonian"}) CHECK(contains(names, expected));
  for (const std::string& name : names) {
    CAPTURE(name);
    const auto it = samples().find(name);
    if (it == samples().end()) {
      FAIL_CHECK("rheology model '" << name << "' has no sample parameters in the contract test's table: add some");
      continue;
    }
    for (const Json& parameters : it->second) {
      CAPTURE(parameters.dump());
      const auto violations = wcmps::check_rheology_contract(*b.make(name, parameters));
      for (const auto& v : violations) FAIL_CHECK(v);
      CHECK(violations.empty());
    }
  }
}

TEST_CASE("rheology: the contract catches a decreasing flow curve, a viscosity above its bound and a singular one") {
  auto first_check = [](const RheologyModel& m) {
    const auto v = wcmps::check_rheology_contract(m);
    REQUIRE_FALSE(v.empty());
    return v.front();
  };
  WCMPS_CHECK_CONTAINS(first_check(Decreasing{}), "stress 2 eta ||E'|| non-decreasing");
  WCMPS_CHECK_CONTAINS(first_check(AboveBound{}), "viscosity within viscosity_bound()");
  WCMPS_CHECK_CONTAINS(first_check(Singular{}), "viscosity finite and > 0");
}
