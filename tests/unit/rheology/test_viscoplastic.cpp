// The viscoplastic plugin (herschel_bulkley, bingham), loaded through the real loader, against the
// closed forms of Sec. 2.2: the exponential (Papanastasiou) and bi-viscous regularisations of the
// Herschel-Bulkley law and the Drucker-Prager yield stress.
//
// Tolerances. "1e-12 relative" compares the model with the same closed form evaluated in long
// double: the model's double arithmetic (a handful of operations, expm1 and pow accurate to about
// 1 ulp) agrees to about 1e-15, so 1e-12 leaves room for another libm while any error in the
// formula itself (a factor 2, a wrong exponent, 1 - exp instead of expm1 at small m s, where it
// loses all digits) is larger than 1e-6. Comparisons written with == are exact by construction.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "unit/rheology/rheology_test_support.hpp"

using wcmps::Json;
using wcmps::Real;
using wcmps::testing::BuiltinRheologies;
using wcmps::testing::decades;
using wcmps::testing::evaluate_one;
using wcmps::testing::relative_error;
using wcmps::testing::shear_stress;

namespace {
constexpr double closed_form_tol = 1e-12;  // see the file comment
constexpr Real inf = std::numeric_limits<Real>::infinity();

// Over decades of s at p', eta equals the cap where the closed form reaches it and the closed form
// elsewhere; both regimes must occur at least 3 times (so neither branch goes untested).
template <class Formula>
void check_capped_law(const wcmps::RheologyModel& model, Real p_eff, Real cap, const Formula& formula) {
  int capped = 0, uncapped = 0;
  for (Real s : decades(-12, 6, 2)) {
    CAPTURE(s);
    const long double exact = formula(s);
    const Real eta = evaluate_one(model, s, p_eff).viscosity;
    if (exact >= cap) {
      CHECK(eta == cap);
      ++capped;
    } else {
      CHECK(relative_error(eta, exact) < closed_form_tol);
      ++uncapped;
    }
  }
  CHECK(capped >= 3);
  CHECK(uncapped >= 3);
}

// The paper's viscoplastic Poiseuille case (docs/paper_notes.md, "Poiseuille case"): eta_0 = 0.25, m = 200, tau_y = c = 1.
Json poiseuille_bingham() { return Json{{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}}; }

// Reference, long double: the exponential Herschel-Bulkley viscosity (Eq. exponential), uncapped.
long double exponential_hb(long double tau_y, long double eta_0, long double beta, long double m, long double s) {
  return tau_y * -std::expm1(-m * s) / (2 * s) + eta_0 * std::pow(s, beta - 1);
}
}  // namespace

TEST_CASE("rheology: exponential Bingham viscosity at rest is eta_0 + m tau_y / 2") {
  const BuiltinRheologies b;
  const auto model = b.make("bingham", poiseuille_bingham());
  const long double expected = 0.25L + 200.0L * 1.0L / 2;  // 100.25
  for (Real s : {0.0, 1e-300, 5e-324})                     // the limit, a tiny rate, the smallest subnormal
    CHECK(relative_error(evaluate_one(*model, s, 0.0).viscosity, expected) < closed_form_tol);
  // With a friction term the value at rest follows tau_y = c + mu_s p': 0.25 + 200 (1 + 0.5 * 1000) / 2.
  const auto friction = b.make("bingham", Json{{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}, {"mu_s", 0.5}});
  CHECK(relative_error(evaluate_one(*friction, 0.0, 1000.0).viscosity, 0.25L + 100.0L * 501.0L) < closed_form_tol);
  CHECK(relative_error(evaluate_one(*friction, 1e-300, 1000.0).viscosity, 0.25L + 100.0L * 501.0L) < closed_form_tol);

  // viscosity_bound: the natural bound for a constant yield stress, exactly the value at rest
  // (the core's time-step limit relies on eta <= bound); unknown (+inf) when tau_y grows with p'
  // and no cap is given; the cap when one is given.
  CHECK(model->viscosity_bound() == evaluate_one(*model, 0.0, 0.0).viscosity);
  CHECK(relative_error(model->viscosity_bound(), expected) < closed_form_tol);
  CHECK(friction->viscosity_bound() == inf);
  const auto capped =
      b.make("bingham", Json{{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}, {"mu_s", 0.5}, {"eta_max", 50.0}});
  CHECK(capped->viscosity_bound() == 50.0);
  CHECK(evaluate_one(*capped, 0.0, 1000.0).viscosity == 50.0);
  // A cap above the natural bound does not raise it.
  const auto loose_cap = b.make("bingham", Json{{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 1.0}, {"eta_max", 1e6}});
  CHECK(loose_cap->viscosity_bound() == model->viscosity_bound());
}

TEST_CASE("rheology: exponential Bingham in simple shear gives tau_y (1 - exp(-m s)) + eta_0 gdot") {
  const BuiltinRheologies b;
  for (const Json& p : {poiseuille_bingham(), Json{{"eta_0", 1e-3}, {"m", 50.0}, {"cohesion", 250.0}},
                        Json{{"eta_0", 10.0}, {"m", 1e4}, {"cohesion", 0.5}}}) {
    CAPTURE(p.dump());
    const auto model = b.make("bingham", p);
    const long double tau_y = p["cohesion"].get<double>(), eta_0 = p["eta_0"].get<double>(), m = p["m"].get<double>();
    // The exact law across decades of s, both branches of the evaluation (series below m s = 1e-5).
    for (Real s : decades(-14, 7, 3)) {
      CAPTURE(s);
      const long double gdot = 2.0L * s;  // simple shear: ||E'|| = |du/dy| / 2
      const long double exact = tau_y * -std::expm1(-m * s) + eta_0 * gdot;
      CHECK(relative_error(shear_stress(*model, s, 0.0), exact) < closed_form_tol);
    }
    // The ideal Bingham stress tau_y + eta_0 gdot once m s > 5: the regularised one falls short by
    // tau_y exp(-m s) <= 0.0067 tau_y, inside 1 %.
    for (Real ms : {5.0001, 6.0, 10.0, 100.0, 1e4}) {
      const Real s = ms / static_cast<Real>(m);
      const long double ideal = tau_y + eta_0 * 2.0L * s;
      CAPTURE(ms);
      CHECK(relative_error(shear_stress(*model, s, 0.0), ideal) < 0.01);
    }
    // ...and the 1 % check discriminates: at m s = 1 the shortfall is exp(-1) tau_y, far outside
    // (unless the viscous part dominates, which these cases avoid: eta_0 gdot < tau_y there).
    const Real s1 = 1.0 / static_cast<Real>(m);
    CHECK(relative_error(shear_stress(*model, s1, 0.0), tau_y + eta_0 * 2.0L * s1) > 0.01);
  }
}

TEST_CASE("rheology: herschel_bulkley with beta 1 is bingham, bit for bit") {
  const BuiltinRheologies b;
  Json hb = poiseuille_bingham();
  hb["beta"] = 1.0;
  hb["mu_s"] = 0.4;
  Json bp = poiseuille_bingham();
  bp["mu_s"] = 0.4;
  const auto h = b.make("herschel_bulkley", hb), g = b.make("bingham", bp);
  for (Real s : decades(-12, 6))
    for (Real p : {0.0, 10.0, 1e4}) {
      CAPTURE(s);
      CAPTURE(p);
      CHECK(evaluate_one(*h, s, p).viscosity == evaluate_one(*g, s, p).viscosity);
    }
}

TEST_CASE("rheology: herschel_bulkley beta 0.4 exponential is min(eta_max, the regularised law)") {
  const BuiltinRheologies b;
  // The paper's dry reference material (docs/paper_notes.md, "Dry reference model"): eta_0 = 1.5 Pa s^0.4, beta = 0.4, m = 50 s,
  // Drucker-Prager with theta_r = 22 deg (sin); the cap 1000 Pa s.
  const Json p{{"eta_0", 1.5}, {"beta", 0.4}, {"m", 50.0}, {"friction_angle_deg", 22.0}, {"eta_max", 1000.0}};
  const auto model = b.make("herschel_bulkley", p);
  const long double p_eff = 500.0L, tau_y = 0.374606593415912L * p_eff;  // sin(22 deg) p'
  // Both regimes: small s under the cap, large s on the law.
  check_capped_law(*model, static_cast<Real>(p_eff), 1000.0,
                   [&](Real s) { return exponential_hb(tau_y, 1.5L, 0.4L, 50.0L, s); });
  // At rest the law diverges (eta_0 s^(beta - 1)): the cap.
  CHECK(evaluate_one(*model, 0.0, 0.0).viscosity == 1000.0);
  CHECK(evaluate_one(*model, 0.0, 500.0).viscosity == 1000.0);
  CHECK(model->viscosity_bound() == 1000.0);
}

TEST_CASE(
    "rheology: herschel_bulkley shear-thickening (beta 1.5 and 2) is the regularised law, 0 at rest without yield "
    "stress") {
  const BuiltinRheologies b;
  for (const Real beta : {1.5, 2.0}) {
    CAPTURE(beta);
    SUBCASE("exponential, cohesion, no cap") {
      const auto model =
          b.make("herschel_bulkley", Json{{"eta_0", 0.2}, {"beta", beta}, {"m", 100.0}, {"cohesion", 2.0}});
      for (Real s : decades(-12, 6, 2)) {
        CAPTURE(s);
        CHECK(relative_error(evaluate_one(*model, s, 0.0).viscosity, exponential_hb(2.0L, 0.2L, beta, 100.0L, s)) <
              closed_form_tol);
      }
      // At rest: the exponential factor's limit m tau_y / 2; the consistency term vanishes.
      CHECK(evaluate_one(*model, 0.0, 0.0).viscosity == doctest::Approx(100.0 * 2.0 / 2).epsilon(1e-15));
      // Unbounded as s grows: no bound is known.
      CHECK(model->viscosity_bound() == inf);
      // In simple shear (||E'|| = gdot / 2) the stress is tau_y + eta_0 2^(1 - beta) gdot^beta once m s >> 1.
      const Real gdot = 50.0;
      CHECK(relative_error(shear_stress(*model, gdot / 2, 0.0),
                           2.0L + 0.2L * std::pow(2.0L, 1 - beta) * std::pow(static_cast<long double>(gdot), beta)) <
            1e-9);
    }
    SUBCASE("biviscous without yield stress: the floor at rest, the law between, the cap at large s") {
      const auto model = b.make(
          "herschel_bulkley",
          Json{{"regularisation", "biviscous"}, {"eta_0", 0.2}, {"beta", beta}, {"eta_max", 10.0}, {"eta_min", 1e-6}});
      CHECK(evaluate_one(*model, 0.0, 0.0).viscosity == 1e-6);
      // 0.2 s^(beta - 1) < 1e-6 below s = (5e-6)^(1 / (beta - 1)): 2.5e-11 (beta 1.5), 5e-6 (beta 2).
      CHECK(evaluate_one(*model, 1e-12, 0.0).viscosity == 1e-6);
      check_capped_law(*model, 0.0, 10.0,
                       [&](Real s) { return std::max(1e-6L, 0.2L * std::pow(static_cast<long double>(s), beta - 1)); });
      CHECK(model->viscosity_bound() == 10.0);
      // Without the floor (and without cohesion) the law would vanish at rest: refused, naming the key.
      const std::string e = b.error_of(
          "herschel_bulkley", Json{{"regularisation", "biviscous"}, {"eta_0", 0.2}, {"beta", beta}, {"eta_max", 10.0}});
      CHECK(e.find("eta_min: missing required key when beta > 1 without cohesion") != std::string::npos);
    }
  }
}

TEST_CASE("rheology: bi-viscous regularisation is min(eta_max, tau_y / (2 s) + eta_0 s^(beta - 1)), continuous") {
  const BuiltinRheologies b;
  SUBCASE("herschel_bulkley, beta 0.4, cohesion and friction") {
    const auto model = b.make("herschel_bulkley", Json{{"regularisation", "biviscous"},
                                                       {"eta_0", 1.5},
                                                       {"beta", 0.4},
                                                       {"eta_max", 1000.0},
                                                       {"cohesion", 10.0},
                                                       {"mu_s", 0.3}});
    const long double p_eff = 200.0L, tau_y = 10.0L + 0.3L * p_eff;
    check_capped_law(*model, static_cast<Real>(p_eff), 1000.0,
                     [&](Real s) { return tau_y / (2 * s) + 1.5L * std::pow(static_cast<long double>(s), -0.6L); });
    CHECK(evaluate_one(*model, 0.0, 200.0).viscosity == 1000.0);
    CHECK(model->viscosity_bound() == 1000.0);
  }
  SUBCASE("bingham: the stress min(2 eta_max s, tau_y + 2 eta_0 s) is continuous at the switch") {
    const auto model =
        b.make("bingham", Json{{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"cohesion", 1.0}, {"eta_max", 50.0}});
    // The switch: 2 eta_max s* = tau_y + 2 eta_0 s*.
    const Real s_star = 1.0 / (2.0 * (50.0 - 0.25));
    const long double stress_star = 2.0L * 50.0L * s_star;
    // Either side, 1e-9 away in s: the stress moves by at most 1e-9 relative (Lipschitz), so a jump
    // (a discontinuous bi-viscous law) would show; 1e-8 bounds that motion with margin.
    CHECK(relative_error(shear_stress(*model, s_star * (1 - 1e-9), 0.0), stress_star) < 1e-8);
    CHECK(relative_error(shear_stress(*model, s_star * (1 + 1e-9), 0.0), stress_star) < 1e-8);
    // Far on each side, the two branches exactly.
    CHECK(relative_error(shear_stress(*model, s_star / 10, 0.0), 2.0L * 50.0L * (s_star / 10)) < closed_form_tol);
    CHECK(relative_error(shear_stress(*model, s_star * 10, 0.0), 1.0L + 2.0L * 0.25L * (s_star * 10)) <
          closed_form_tol);
    CHECK(evaluate_one(*model, 0.0, 0.0).viscosity == 50.0);
  }
  SUBCASE("bingham without yield stress: the limit at rest is eta_0, never 0 / 0") {
    const auto model = b.make("bingham", Json{{"regularisation", "biviscous"}, {"eta_0", 0.25}, {"eta_max", 50.0}});
    CHECK(evaluate_one(*model, 0.0, 0.0).viscosity == 0.25);
    CHECK(evaluate_one(*model, 1e-300, 0.0).viscosity == 0.25);
  }
}

TEST_CASE("rheology: Drucker-Prager yield stress tau_y = c + mu_s p' with p' clamped at 0") {
  const BuiltinRheologies b;
  const Json base{{"eta_0", 0.25}, {"m", 200.0}, {"cohesion", 30.0}};
  // sin(22 deg) and tan(22 deg) to 16 digits, independent of the model's degree conversion; 1e-13
  // relative covers the last digit and a few ulps of std::sin / std::tan.
  constexpr long double sin22 = 0.374606593415912L, tan22 = 0.4040262258351568L;
  SUBCASE("friction angle, sin (the default) and tan") {
    Json sin_p = base, tan_p = base;
    sin_p["friction_angle_deg"] = 22.0;
    tan_p["friction_angle_deg"] = 22.0;
    tan_p["friction_law"] = "tan";
    const auto sin_m = b.make("bingham", sin_p), tan_m = b.make("bingham", tan_p);
    for (Real p : {1.0, 1000.0, 2.5e5}) {
      CAPTURE(p);
      CHECK(relative_error(evaluate_one(*sin_m, 1.0, p).yield_stress, 30.0L + sin22 * p) < 1e-13);
      CHECK(relative_error(evaluate_one(*tan_m, 1.0, p).yield_stress, 30.0L + tan22 * p) < 1e-13);
    }
    // The viscosity uses that yield stress: at rest eta_0 + m tau_y / 2.
    CHECK(relative_error(evaluate_one(*sin_m, 0.0, 1000.0).viscosity, 0.25L + 100.0L * (30.0L + sin22 * 1000)) <
          closed_form_tol);
    // p' < 0 (tension at a free surface) counts as 0: the cohesion alone, exactly.
    for (Real p : {-1e-300, -1.0, -1e6}) {
      CHECK(evaluate_one(*sin_m, 1.0, p).yield_stress == 30.0);
      CHECK(evaluate_one(*sin_m, 1.0, p).viscosity == evaluate_one(*sin_m, 1.0, 0.0).viscosity);
    }
    const auto fields = sin_m->fields().reads;
    CHECK(std::find(fields.begin(), fields.end(), "effective_pressure") != fields.end());
  }
  SUBCASE("mu_s given directly") {
    Json p = base;
    p["mu_s"] = 0.5;
    p["beta"] = 1.0;
    const auto model = b.make("herschel_bulkley", p);
    CHECK(evaluate_one(*model, 1.0, 400.0).yield_stress == 30.0 + 0.5 * 400.0);
    CHECK(evaluate_one(*model, 1.0, -400.0).yield_stress == 30.0);
  }
  SUBCASE("neither: a constant yield stress c, and p' is not required nor read") {
    const auto model = b.make("bingham", base);
    for (Real p : {0.0, 1e3, 1e6}) CHECK(evaluate_one(*model, 1.0, p).yield_stress == 30.0);
    const auto fields = model->fields().reads;
    CHECK(fields == std::vector<std::string>{"strain_rate"});
    // The core passes no p' array when no model asks for it.
    Real s = 2.0, eta = -1.0;
    wcmps::RheologyBlock blk;
    blk.count = 1;
    blk.strain_rate_norm = &s;
    blk.viscosity = &eta;
    model->evaluate(blk);
    CHECK(eta == evaluate_one(*model, 2.0, 1e6).viscosity);
  }
  SUBCASE("a friction angle of 0 gives mu_s = 0") {
    Json p = base;
    p["friction_angle_deg"] = 0.0;
    const auto model = b.make("bingham", p);
    CHECK(evaluate_one(*model, 1.0, 1e5).yield_stress == 30.0);
  }
}
