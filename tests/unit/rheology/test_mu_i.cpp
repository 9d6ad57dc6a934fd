// The mu(I) plugin, loaded through the real loader, against the law of Jop, Forterre & Pouliquen
// 2006 with the glass-bead constants of docs/reference_data.md section 5 (mu_s = 0.3819, mu_2 = 0.6435,
// I0 = 0.279) and the beads of section 3 (d = 1.15 mm, rho_g = 2500 kg/m^3).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "unit/rheology/rheology_test_support.hpp"

using wcmps::Json;
using wcmps::Real;
using wcmps::testing::BuiltinRheologies;
using wcmps::testing::evaluate_one;
using wcmps::testing::relative_error;
using wcmps::testing::shear_stress;

namespace {
constexpr long double mu_s = 0.3819L, mu_2 = 0.6435L, I0 = 0.279L, d = 1.15e-3L, rho_g = 2500.0L;

Json glass_beads(Real eta_0, Real m, Real eta_max) {
  return Json{{"mu_s", 0.3819},          {"mu_2", 0.6435}, {"I0", 0.279},        {"grain_diameter", 1.15e-3},
              {"grain_density", 2500.0}, {"m", m},         {"eta_max", eta_max}, {"eta_0", eta_0}};
}

// Jop et al. 2006: mu(I) = mu_s + (mu_2 - mu_s) / (1 + I0 / I).
long double mu_of_I(long double I) { return mu_s + (mu_2 - mu_s) / (1 + I0 / I); }
// The strain-rate norm of simple shear at inertial number I and pressure p: gdot = 2 s,
// I = gdot d / sqrt(p / rho_g).
Real rate_at(long double I, long double p) { return static_cast<Real>(I * std::sqrt(p / rho_g) / (2 * d)); }
}  // namespace

TEST_CASE("rheology: mu_i stress over pressure is mu(I) in simple shear") {
  const BuiltinRheologies b;
  // eta_0 -> 1e-30 and m = 1e6 make the base viscosity and the regularisation negligible; the cap
  // 1e12 Pa s never binds (checked below).
  constexpr Real eta_0 = 1e-30, m = 1e6, eta_max = 1e12;
  const auto model = b.make("mu_i", glass_beads(eta_0, m, eta_max));
  // Tolerance 1e-9 relative: tau / p' = mu(I) (1 - exp(-m s)) + 2 eta_0 s / p'. The test computes
  // the largest of these departures over its samples and checks that it is below 1e-10; the
  // rest is double rounding (about 1e-15). An error in the law (I without the factor 2 of gdot,
  // sqrt(p') missing rho_g, I0 * I for I0 / I) moves mu by more than 1e-3.
  constexpr double tol = 1e-9;
  long double worst_departure = 0;
  for (long double p : {10.0L, 1000.0L, 1e5L}) {
    for (long double I : {1e-4L, 1e-3L, 1e-2L, 0.1L, 0.279L, 1.0L, 10.0L}) {
      CAPTURE(static_cast<double>(p));
      CAPTURE(static_cast<double>(I));
      const Real s = rate_at(I, p);
      const Real pd = static_cast<Real>(p);
      const auto out = evaluate_one(*model, s, pd);
      CHECK(out.viscosity < eta_max);
      // The I of the rate actually passed (s was rounded to double).
      const long double I_used = 2.0L * s * d / std::sqrt(p / rho_g);
      const long double mu = mu_of_I(I_used);
      worst_departure =
          std::max(worst_departure, mu * std::exp(-static_cast<long double>(m) * s) + 2.0L * eta_0 * s / p);
      CHECK(relative_error(shear_stress(*model, s, pd) / pd, mu) < tol);
      // The yield stress it reports is the static one, mu_s p'.
      CHECK(relative_error(out.yield_stress, mu_s * p) < 1e-14);  // mu_s and mu_s p' each rounded once
    }
  }
  CHECK(worst_departure < tol / 10);
  // At I = I0 the friction is halfway between mu_s and mu_2; at large I it tends to mu_2.
  const Real p = 1000.0;
  // Same tolerance as above (rate_at rounds I0 by 1e-16 relative, which moves mu by less).
  CHECK(relative_error(shear_stress(*model, rate_at(I0, p), p) / p, (mu_s + mu_2) / 2) < tol);
  // At I = 1e8, mu_2 - mu(I) = (mu_2 - mu_s) / (1 + I / I0) = 7.3e-10 = 1.1e-9 mu_2: within 1e-8,
  // while mu_s (or any I without the limit) is 40 % off.
  CHECK(relative_error(shear_stress(*model, rate_at(1e8L, p), p) / p, mu_2) < 1e-8);
}

TEST_CASE("rheology: mu_i limits at p' = 0 (I -> inf) and s = 0 (I = 0)") {
  const BuiltinRheologies b;
  const auto model = b.make("mu_i", glass_beads(1e-3, 50.0, 1e4));
  // p' = 0: no friction stress, the base viscosity alone, exactly; the yield stress 0.
  for (Real s : {0.0, 1e-300, 1e-6, 1.0, 1e6, 1e300}) {
    CAPTURE(s);
    CHECK(evaluate_one(*model, s, 0.0).viscosity == 1e-3);
    CHECK(evaluate_one(*model, s, 0.0).yield_stress == 0.0);
    CHECK(evaluate_one(*model, s, -5.0).viscosity == 1e-3);  // p' < 0 counts as 0
  }
  // s = 0: mu = mu_s and the regularisation's limit m / 2: eta = eta_0 + mu_s p' m / 2 (< cap here).
  for (Real p : {1.0, 100.0}) {
    CAPTURE(p);
    const long double expected = 1e-3L + mu_s * p * 50.0L / 2;
    CHECK(relative_error(evaluate_one(*model, 0.0, p).viscosity, expected) < 1e-12);
    CHECK(relative_error(evaluate_one(*model, 1e-300, p).viscosity, expected) < 1e-12);
  }
  // Above it the cap binds.
  CHECK(evaluate_one(*model, 0.0, 1e5).viscosity == 1e4);
  CHECK(model->viscosity_bound() == 1e4);
  const auto fields = model->fields();
  CHECK(fields.reads == std::vector<std::string>{"strain_rate", "effective_pressure"});
  CHECK(fields.writes == std::vector<std::string>{"yield_stress", "yielded"});
}
