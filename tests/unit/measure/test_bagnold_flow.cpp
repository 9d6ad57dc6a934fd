// The Bagnold profile of a mu(I) layer on an incline (measure/bagnold_flow.hpp) against the law
// itself: at each height the shear rate that the plugin's mu(I) (plugins/rheology/mu_i/mu_i_law.hpp)
// needs to carry tau = rho_b g sin(theta) (h - z) at p = rho_b g cos(theta) (h - z), found by
// bisection, integrated up from the bed by Simpson's rule.
#include "wcmps/measure/bagnold_flow.hpp"

#include "plugins/rheology/mu_i/mu_i_law.hpp"

#include <doctest/doctest.h>

#include <cmath>

using namespace wcmps;

namespace {

// Glass beads of Jop, Forterre & Pouliquen 2005/2006 (docs/reference_data.md section 5).
constexpr Real mu_s = 0.3819, mu_2 = 0.6435, I0 = 0.279, d = 0.5e-3, rho_g = 2450.0, phi = 0.6;

// The shear rate at which mu(I) p = tau (mu grows with gdot: bisection over 0 .. 1e6 1/s).
Real shear_rate(Real tau, Real p) {
  Real lo = 0, hi = 1e6;
  for (int k = 0; k < 200; ++k) {
    const Real mid = 0.5 * (lo + hi);
    (rheology::mu_of_inertial_number(mu_s, mu_2, I0, d, rho_g, mid, p) * p > tau ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

Real integrated_velocity(const BagnoldFlow& f, Real z) {
  const Real rho_b = phi * rho_g;
  auto rate = [&](Real s) {
    const Real depth = f.thickness - s;
    if (depth <= 0) return Real(0);
    return shear_rate(rho_b * f.g * std::sin(f.theta) * depth, rho_b * f.g * std::cos(f.theta) * depth);
  };
  const int n = 2000;
  const Real step = z / n;
  Real sum = rate(0) + rate(z);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * rate(k * step);
  return sum * step / 3.0;
}

}  // namespace

TEST_CASE("measure: the Bagnold profile equals the integrated mu(I) law on slopes between mu_s and mu_2") {
  for (const Real deg : {22.0, 25.0, 28.0}) {
    const BagnoldFlow f{mu_s, mu_2, I0, d, phi, 9.81, deg * M_PI / 180.0, 0.01};
    CAPTURE(deg);
    REQUIRE(f.flows());
    // mu(I) at the uniform inertial number is tan(theta).
    CHECK((mu_s + (mu_2 - mu_s) / (1 + I0 / f.inertial_number())) == doctest::Approx(std::tan(f.theta)).epsilon(1e-12));
    for (const Real z : {0.001, 0.004, 0.0075, 0.01}) {
      CAPTURE(z);
      CHECK(f.velocity(z) == doctest::Approx(integrated_velocity(f, z)).epsilon(1e-6));
    }
    CHECK(f.velocity(0) == 0.0);
    CHECK(f.velocity(0.02) == f.surface_velocity());
  }
  // 25 deg, h = 20 d = 1 cm: I = 0.1330, u(h) = 0.4095 m/s (the figure of configs/incline_mu_i.json).
  const BagnoldFlow f{mu_s, mu_2, I0, d, phi, 9.81, 25.0 * M_PI / 180.0, 0.01};
  CHECK(f.inertial_number() == doctest::Approx(0.1330).epsilon(1e-3));
  CHECK(f.surface_velocity() == doctest::Approx(0.4095).epsilon(1e-3));
}

TEST_CASE("measure: no steady Bagnold flow outside mu_s < tan(theta) < mu_2") {
  CHECK_FALSE((BagnoldFlow{mu_s, mu_2, I0, d, phi, 9.81, 20.0 * M_PI / 180.0, 0.01}.flows()));
  CHECK_FALSE((BagnoldFlow{mu_s, mu_2, I0, d, phi, 9.81, 33.0 * M_PI / 180.0, 0.01}.flows()));
}
