// The granular rheologies at the edges of their inputs (no NaN or Inf for extreme rates and
// pressures) and with bad parameters (InputError naming the key's scene path).
#include <doctest/doctest.h>

#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "unit/rheology/rheology_test_support.hpp"

using wcmps::Json;
using wcmps::Real;
using wcmps::testing::BuiltinRheologies;
using wcmps::testing::evaluate_one;

namespace {
// One configuration of every regularisation branch of every granular model, with m = 1e6 s where
// the model has an m (the steepest regularisation: m s overflows exp's range for s >= 1e-3).
std::vector<std::pair<std::string, Json>> extreme_configurations() {
  return {
      {"herschel_bulkley",
       {{"eta_0", 1.5}, {"beta", 0.4}, {"m", 1e6}, {"eta_max", 1e4}, {"cohesion", 10.0}, {"mu_s", 0.5}}},
      {"herschel_bulkley", {{"eta_0", 1.5}, {"beta", 0.05}, {"m", 1e6}, {"eta_max", 1e4}}},
      {"herschel_bulkley", {{"eta_0", 1.5}, {"beta", 1.0}, {"m", 1e6}, {"friction_angle_deg", 22.0}}},
      {"herschel_bulkley",
       {{"regularisation", "biviscous"}, {"eta_0", 1.5}, {"beta", 0.4}, {"eta_max", 1e4}, {"mu_s", 0.5}}},
      {"bingham", {{"eta_0", 0.25}, {"m", 1e6}, {"mu_s", 0.5}}},
      {"bingham", {{"eta_0", 0.25}, {"m", 1e6}, {"cohesion", 1.0}}},
      {"bingham", {{"eta_0", 0.25}, {"m", 1e6}}},                                           // no yield stress at all
      {"bingham", {{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 100.0}}},  // 0 / 0 at s = 0
      {"bingham",
       {{"regularisation", "biviscous"},
        {"eta_0", 0.25},
        {"eta_max", 100.0},
        {"friction_angle_deg", 30.0},
        {"friction_law", "tan"}}},
      {"mu_i",
       {{"mu_s", 0.3819},
        {"mu_2", 0.6435},
        {"I0", 0.279},
        {"grain_diameter", 1.15e-3},
        {"grain_density", 2500.0},
        {"m", 1e6},
        {"eta_max", 1e4}}},
      {"mu_i",
       {{"mu_s", 0.0},
        {"mu_2", 0.0},
        {"I0", 0.279},
        {"grain_diameter", 1.15e-3},
        {"grain_density", 2500.0},
        {"m", 1e6},
        {"eta_max", 1e4},
        {"eta_0", 1e-30}}},
  };
}
}  // namespace

TEST_CASE("rheology: no NaN or Inf for s in 0 to 1e300 and p' in 0 to 1e6, m = 1e6, every model") {
  const BuiltinRheologies b;
  for (const auto& [name, parameters] : extreme_configurations()) {
    CAPTURE(name);
    CAPTURE(parameters.dump());
    const auto model = b.make(name, parameters);
    for (Real s : {0.0, 5e-324, 1e-300, 1e-12, 1.0, 1e300})
      for (Real p : {0.0, 1e-300, 1e6, -1e6}) {
        CAPTURE(s);
        CAPTURE(p);
        const auto out = evaluate_one(*model, s, p);
        CHECK(std::isfinite(out.viscosity));
        CHECK(out.viscosity > 0);
        CHECK(std::isfinite(out.yield_stress));
        CHECK(out.yield_stress >= 0);
      }
  }
}

TEST_CASE("rheology: a NaN input gives a NaN viscosity, which the cap does not hide") {
  // The run's guards find NaN in the flow fields; a model must pass it on, not turn it into eta_max.
  const BuiltinRheologies b;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  for (const auto& [name, parameters] : extreme_configurations()) {
    CAPTURE(name);
    CAPTURE(parameters.dump());
    const auto model = b.make(name, parameters);
    CHECK(std::isnan(evaluate_one(*model, nan, 1000.0).viscosity));
  }
}

TEST_CASE("rheology: bad parameters are InputErrors naming the key") {
  const BuiltinRheologies b;
  const std::string at = std::string(wcmps::testing::rheology_path) + ".";
  const Json hb{{"eta_0", 1.5}, {"beta", 0.4}, {"m", 50.0}, {"eta_max", 1e4}};
  CHECK_NOTHROW((void)b.make("herschel_bulkley", hb));  // the reference the bad ones differ from by one key

  SUBCASE("beta < 1 without eta_max") {
    Json p = hb;
    p.erase("eta_max");
    const std::string e = b.error_of("herschel_bulkley", p);
    WCMPS_CHECK_CONTAINS(e, at + "eta_max: missing required key when beta < 1");
    WCMPS_CHECK_CONTAINS(e, "found beta = 0.4");
  }
  SUBCASE("biviscous without eta_max, for both models") {
    const std::string e1 = b.error_of("bingham", Json{{"regularisation", "biviscous"}, {"eta_0", 0.25}});
    WCMPS_CHECK_CONTAINS(e1, at + "eta_max: missing required key for regularisation \"biviscous\"");
    const std::string e2 =
        b.error_of("herschel_bulkley", Json{{"regularisation", "biviscous"}, {"eta_0", 1.5}, {"beta", 1.0}});
    WCMPS_CHECK_CONTAINS(e2, at + "eta_max: missing required key for regularisation \"biviscous\"");
    CHECK_NOTHROW((void)b.make("bingham", Json{{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 10.0}}));
  }
  SUBCASE("both mu_s and friction_angle_deg") {
    Json p = hb;
    p["mu_s"] = 0.4;
    p["friction_angle_deg"] = 22.0;
    const std::string e = b.error_of("herschel_bulkley", p);
    WCMPS_CHECK_CONTAINS(e, at + "friction_angle_deg: give either mu_s or friction_angle_deg, not both");
    WCMPS_CHECK_CONTAINS(e, "mu_s = 0.4");
    const std::string e2 =
        b.error_of("bingham", Json{{"eta_0", 0.25}, {"m", 50.0}, {"mu_s", 0.4}, {"friction_angle_deg", 22.0}});
    WCMPS_CHECK_CONTAINS(e2, "not both");
  }
  SUBCASE("m: required by the exponential regularisation, refused by the bi-viscous one") {
    WCMPS_CHECK_CONTAINS(b.error_of("bingham", Json{{"eta_0", 0.25}}),
                         at + "m: missing required key for regularisation \"exponential\"");
    WCMPS_CHECK_CONTAINS(
        b.error_of("bingham", Json{{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 10.0}, {"m", 50.0}}),
        at + "m: not used by regularisation \"biviscous\"");
  }
  SUBCASE("a cap at or below the plastic viscosity") {
    WCMPS_CHECK_CONTAINS(b.error_of("bingham", Json{{"eta_0", 0.25}, {"m", 50.0}, {"eta_max", 0.25}}),
                         at + "eta_max: expected a cap above the plastic viscosity eta_0 = 0.25");
  }
  SUBCASE("ranges of the parameter table (the scene's own validation, with the file name)") {
    Json beta = hb;
    beta["beta"] = 2.5;
    const std::string e = b.error_of("herschel_bulkley", beta);
    WCMPS_CHECK_CONTAINS(e, "test.json: " + at + "beta: expected a real number in (0, 2]");
    Json angle = hb;
    angle["friction_angle_deg"] = 90.0;
    WCMPS_CHECK_CONTAINS(b.error_of("herschel_bulkley", angle),
                         at + "friction_angle_deg: expected a real number in [0, 90)");
    Json typo = hb;
    typo["eta_mx"] = 1.0;
    WCMPS_CHECK_CONTAINS(b.error_of("herschel_bulkley", typo), at + "eta_mx: unknown key (did you mean 'eta_max'?)");
    // bingham has no beta.
    WCMPS_CHECK_CONTAINS(b.error_of("bingham", Json{{"eta_0", 0.25}, {"m", 50.0}, {"beta", 0.5}}),
                         at + "beta: unknown key");
  }
  SUBCASE("mu_i") {
    const Json mi{{"mu_s", 0.3819},          {"mu_2", 0.6435}, {"I0", 0.279},   {"grain_diameter", 1.15e-3},
                  {"grain_density", 2500.0}, {"m", 50.0},      {"eta_max", 1e4}};
    CHECK_NOTHROW((void)b.make("mu_i", mi));
    Json no_cap = mi;
    no_cap.erase("eta_max");
    WCMPS_CHECK_CONTAINS(b.error_of("mu_i", no_cap), at + "eta_max: missing required key");
    Json inverted = mi;
    inverted["mu_2"] = 0.3;
    WCMPS_CHECK_CONTAINS(b.error_of("mu_i", inverted), at + "mu_2: expected mu_2 >= mu_s = 0.3819");
    Json low_cap = mi;
    low_cap["eta_max"] = 1e-3;  // the default eta_0
    WCMPS_CHECK_CONTAINS(b.error_of("mu_i", low_cap), at + "eta_max: expected a cap above the base viscosity eta_0");
    Json zero_floor = mi;
    zero_floor["eta_0"] = 0.0;
    WCMPS_CHECK_CONTAINS(b.error_of("mu_i", zero_floor), at + "eta_0: expected a real number in (0, inf)");
  }
}
