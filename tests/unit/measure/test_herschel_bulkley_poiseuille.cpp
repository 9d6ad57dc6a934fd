// The analytic Herschel-Bulkley Poiseuille profile: erratum 5 (Bingham) against docs/reference_data.md
// section 1, any beta against a numerical integration of the law; the binned velocity profile with its
// error measure.
#include "wcmps/measure/velocity_profile.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>

using namespace wcmps;

TEST_CASE("measure: Bingham Poiseuille matches the docs/reference_data.md table for the paper's three yield stresses") {
  struct Row {
    Real tau_y, y0, u0, u_half;
  };
  // docs/reference_data.md section 1 (h = 0.5, f_p = 6.667, eta_0 = 0.25); the table rounds to 4 decimals.
  for (const Row& r :
       {Row{1.0, 0.150, 1.6335, 1.5001}, Row{0.6, 0.090, 2.2415, 1.9001}, Row{0.0, 0.0, 3.3335, 2.5001}}) {
    const HerschelBulkleyPoiseuille b{6.667, 0.25, r.tau_y, 0.5, 0.0, 1.0};
    CAPTURE(r.tau_y);
    CHECK(b.plug_half_width() == doctest::Approx(r.y0).epsilon(1e-3));
    CHECK(std::abs(b.plug_velocity() - r.u0) < 1e-4);
    CHECK(std::abs(b.velocity(0.25) - r.u_half) < 1e-4);
    CHECK(std::abs(b.velocity(-0.25) - r.u_half) < 1e-4);  // symmetric
    CHECK(b.velocity(0.5) == 0.0);                         // no slip at the wall
    // Continuous at the yield line, and the shear stress there equals tau_y: f_p y0 = tau_y.
    CHECK(b.velocity(b.plug_half_width() + 1e-9) == doctest::Approx(b.plug_velocity()).epsilon(1e-7));
  }
}

TEST_CASE("measure: Bingham Poiseuille satisfies the momentum balance tau_xy = tau_y + eta_0 du/dy = f_p y") {
  const HerschelBulkleyPoiseuille b{6.667, 0.25, 0.6, 0.5, 0.1, 1.0};  // off-centre channel: centre 0.1
  for (Real y = b.plug_half_width() + 0.01; y < 0.49; y += 0.03) {
    const Real e = 1e-6;
    const Real dudy = (b.velocity(0.1 + y + e) - b.velocity(0.1 + y - e)) / (2 * e);
    // Shear stress magnitude from the law; equilibrium of the slab |y| < y: tau = f_p |y|.
    CHECK(b.yield_stress + b.eta_0 * std::abs(dudy) == doctest::Approx(b.force * y).epsilon(1e-6));
  }
}

// u(a) = integral from a to h of gdot(s) ds with gdot = ((f s - tau_y) / K)^(1/beta), the shear rate
// that Eq. (H-B) gives for the stress f s in simple shear (||E'|| = gdot / 2): composite Simpson on
// 20000 intervals, independent of the closed form's antiderivative.
Real integrated_velocity(const HerschelBulkleyPoiseuille& b, Real a) {
  const Real K = b.eta_0 * std::pow(2.0, 1.0 - b.beta);  // tau = tau_y + 2 eta_0 (gdot / 2)^beta
  auto rate = [&](Real s) { return std::pow(std::max<Real>(b.force * s - b.yield_stress, 0) / K, 1.0 / b.beta); };
  const int n = 20000;
  const Real h = (b.half_width - a) / n;
  Real sum = rate(a) + rate(b.half_width);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * rate(a + k * h);
  return sum * h / 3.0;
}

TEST_CASE("measure: Herschel-Bulkley Poiseuille equals the integrated law for beta from 0.3 to 2") {
  for (const Real beta : {0.3, 0.5, 1.0, 1.5, 2.0})
    for (const Real tau_y : {0.0, 0.4, 1.0}) {
      const HerschelBulkleyPoiseuille b{6.667, 0.15, tau_y, 0.5, -0.2, beta};
      CAPTURE(beta);
      CAPTURE(tau_y);
      for (const Real a : {0.0, 0.1, 0.2, 0.3, 0.45}) {
        const Real expected = integrated_velocity(b, std::max(a, b.plug_half_width()));
        CHECK(b.velocity(-0.2 + a) == doctest::Approx(expected).epsilon(1e-6));
        CHECK(b.velocity(-0.2 - a) == doctest::Approx(expected).epsilon(1e-6));  // symmetric
      }
      CHECK(b.velocity(0.3) == 0.0);  // the wall
      // The law itself: tau_y + K gdot^beta equals the slab's stress f a where it flows.
      const Real a = 0.4;
      CHECK(tau_y + b.consistency() * std::pow(b.shear_rate(a), beta) == doctest::Approx(b.force * a).epsilon(1e-12));
    }
}

TEST_CASE("measure: Herschel-Bulkley Poiseuille at beta = 1 is erratum 5's Bingham flow") {
  const HerschelBulkleyPoiseuille b{6.667, 0.25, 0.6, 0.5, 0.0, 1.0};
  for (Real y = -0.49; y < 0.5; y += 0.07) {
    const Real a = std::abs(y), y0 = 0.6 / 6.667;
    const Real bingham = a <= y0 ? 6.667 * (0.5 - y0) * (0.5 - y0) / (2 * 0.25)
                                 : 6.667 * (0.25 - a * a) / (2 * 0.25) - 0.6 * (0.5 - a) / 0.25;
    CHECK(b.velocity(y) == doctest::Approx(bingham).epsilon(1e-12));
  }
}

TEST_CASE("measure: the binned profile of the exact field has zero error and the plug width of the flags") {
  const HerschelBulkleyPoiseuille b{6.667, 0.25, 1.0, 0.5, 0.0, 1.0};
  ParticleSet<2> ps;
  const Real dl = 0.0125;
  const int rows = 80, cols = 4;
  ps.resize(static_cast<std::size_t>(rows * cols));
  auto& yielded = ps.add_field<std::uint8_t>("yielded");
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const auto i = static_cast<std::size_t>(r * cols + c);
      const Real y = -0.5 + (r + 0.5) * dl;
      ps.position()[i] = Vec<2>((c + 0.5) * dl, y);
      ps.velocity()[i] = Vec<2>(b.velocity(y), 0);
      yielded[i] = std::abs(y) > b.plug_half_width() ? 1 : 0;
    }
  const ProfileSpec spec{0, 0, 1, -0.5, dl, static_cast<std::size_t>(rows)};
  const auto profile = velocity_profile<2>(ps, spec, &yielded);
  REQUIRE(profile.size() == static_cast<std::size_t>(rows));
  for (const auto& bin : profile) CHECK(bin.count == static_cast<std::size_t>(cols));
  const ProfileError e = profile_error(profile, b, dl, true);
  CHECK(e.rmse < 1e-14);
  CHECK(e.bins == static_cast<std::size_t>(rows));
  REQUIRE(e.unyielded_half_width.has_value());
  // 24 rows have |y| <= 0.15 (centres at +-0.00625 ... +-0.14375): half-width 12 dl = 0.15.
  CHECK(*e.unyielded_half_width == doctest::Approx(0.15));
  // The kinematic measure agrees: the bin at 0.14375 is sheared by 5e-4 / (2 dl) = 0.02 1/s, below
  // 1 % of the wall's 8.9 1/s; the one at 0.15625 by 0.19 1/s, above.
  CHECK(e.plug_half_width == doctest::Approx(0.15));
  CHECK_FALSE(profile_error(profile, b, dl, false).unyielded_half_width.has_value());
  // A uniform error of 1 % of u0 is measured as RMSE 0.01.
  for (std::size_t i = 0; i < ps.size(); ++i) ps.velocity()[i][0] += 0.01 * b.plug_velocity();
  CHECK(profile_error(velocity_profile<2>(ps, spec, &yielded), b, dl, true).rmse == doctest::Approx(0.01));
}
