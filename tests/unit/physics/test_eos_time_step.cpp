// Tait's equation of state (paper Eq. EOS) and the time-step limit (Eq. CFL), as closed forms:
//   p = rho c0^2 / gamma ((n / n0)^gamma - 1), clamped at 0 by default (docs/paper_notes.md, "Negative pressure"),
//   dt = C_r min(dl / (c0 + |u|max), rho dl^2 / (2 D eta_max)), capped by time.dt_max.
// Tolerances: the closed forms are evaluated here with the same operations in a possibly
// different order (pow, products), so they agree to a few ulps; 1e-14 relative covers that and
// is far below any modelling error a wrong formula would make (a wrong gamma, a missing c0^2 or
// a missing 2D shifts the result by O(1)).
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "support/physics_support.hpp"
#include "wcmps/stepping/equation_of_state.hpp"
#include "wcmps/stepping/time_step.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {
constexpr Real rel_tol = 1e-14;

Real tait(Real rho, Real c0, Real gamma, Real n, Real n0) {
  return rho * c0 * c0 / gamma * (std::pow(n / n0, gamma) - 1);
}
}  // namespace

TEST_CASE("physics: Tait EOS follows its closed form with and without the clamp") {
  const Real rho = 1000, c0 = 19.8, gamma = 7, n0 = 2.2414;
  TaitEos clamped{c0, gamma, n0, true};
  TaitEos free{c0, gamma, n0, false};

  // At n = n0 the pressure is zero, either way.
  CHECK(clamped.pressure(rho, n0) == 0);
  CHECK(free.pressure(rho, n0) == 0);

  // Compression (n > n0): both give the closed form, and it is positive.
  for (Real ratio : {1.0001, 1.001, 1.01, 1.05}) {
    const Real n = ratio * n0;
    const Real expected = tait(rho, c0, gamma, n, n0);
    CHECK(expected > 0);
    CHECK(clamped.pressure(rho, n) == rel(expected, rel_tol));
    CHECK(free.pressure(rho, n) == rel(expected, rel_tol));
  }
  // Linearisation check of the scale: for small strain e, p ~ rho c0^2 e (the bulk modulus is
  // rho c0^2, independent of gamma); at e = 1e-4 the gamma-dependent correction is (gamma-1)e/2.
  {
    const Real e = 1e-4;
    const Real p = free.pressure(rho, (1 + e) * n0);
    CHECK(p == rel(rho * c0 * c0 * e * (1 + (gamma - 1) * e / 2), 1e-7));  // O(e^2) left
  }
  // Expansion (n < n0): the unclamped EOS is negative and follows the closed form; the clamp
  // makes it exactly zero. A lone particle (n = 0) gets -rho c0^2 / gamma without the clamp.
  for (Real ratio : {0.999, 0.99, 0.9, 0.5, 0.0}) {
    const Real n = ratio * n0;
    const Real expected = tait(rho, c0, gamma, n, n0);
    CHECK(expected < 0);
    CHECK(free.pressure(rho, n) == rel(expected, rel_tol));
    CHECK(clamped.pressure(rho, n) == 0);
  }
  CHECK(free.pressure(rho, 0) == rel(-rho * c0 * c0 / gamma, rel_tol));

  // The density enters linearly (granular particles carry their bulk density).
  CHECK(free.pressure(2 * rho, 1.01 * n0) == rel(2 * free.pressure(rho, 1.01 * n0), rel_tol));
  // Another gamma.
  TaitEos g1{c0, 1, n0, false};
  CHECK(g1.pressure(rho, 1.01 * n0) == rel(rho * c0 * c0 * 0.01, 1e-12));
}

TEST_CASE("physics: time_step_limit picks and names the acoustic - viscous - dt_max limit") {
  const Real cfl = 0.2, dl = 0.005, c0 = 20;
  // Acoustic: dl / (c0 + |u|max), inviscid (rho/eta = +inf), no dt_max.
  {
    const TimeStepLimit l = time_step_limit(cfl, dl, 2, c0, 1.5, std::numeric_limits<Real>::infinity(), std::nullopt);
    CHECK(l.limiter == "acoustic");
    CHECK(l.dt == rel(cfl * dl / (c0 + 1.5), rel_tol));
  }
  // Viscous: rho dl^2 / (2 D eta); water 1000 kg/m^3 with eta = 50 Pa s gives 0.2 * 20 * 2.5e-5 / 4
  // = 2.5e-5 s < acoustic 5e-5 s; in 3-D the factor 2D = 6.
  for (int dim : {2, 3}) {
    const Real rho_over_eta = 1000.0 / 50.0;
    const TimeStepLimit l = time_step_limit(cfl, dl, dim, c0, 0, rho_over_eta, std::nullopt);
    CHECK(l.limiter == "viscous");
    CHECK(l.dt == rel(cfl * rho_over_eta * dl * dl / (2.0 * dim), rel_tol));
  }
  // dt_max below both.
  {
    const TimeStepLimit l = time_step_limit(cfl, dl, 2, c0, 0, 20.0, 1e-6);
    CHECK(l.limiter == "dt_max");
    CHECK(l.dt == 1e-6);
  }
  // dt_max above the acoustic limit does not bind.
  {
    const TimeStepLimit l = time_step_limit(cfl, dl, 2, c0, 0, std::numeric_limits<Real>::infinity(), 1.0);
    CHECK(l.limiter == "acoustic");
    CHECK(l.dt == rel(cfl * dl / c0, rel_tol));
  }
}

TEST_CASE("physics: Simulation time_step_limit uses the scene sound speed - viscosity and dt_max") {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  const Builtins b;
  // The shipped hydrostatic column, without its artificial viscosity (which has a limit of its
  // own, nu_av = alpha_av c0 dl, checked below).
  Json base = config("hydrostatic.json");
  base.erase("hooks");
  const Real dl = base["particle_spacing"].get<Real>();
  {
    auto sim = make_simulation<2>(base, b);
    // c0 derived as 10 sqrt(2 g H) with H the column height (0.2 m) (docs/paper_notes.md, "Sound speed").
    CHECK(sim->sound_speed() == rel(10 * std::sqrt(2 * 9.81 * 0.2), 1e-12));
    const TimeStepLimit l = sim->time_step_limit();
    CHECK(l.limiter == "acoustic");
    CHECK(l.dt == rel(0.2 * dl / sim->sound_speed(), rel_tol));  // at rest: |u|max = 0
  }
  {
    // eta = 100 Pa s with the paper's explicit viscous term: viscous limit
    // 0.2 * 1000/100 * 2.5e-5 / 4 = 1.25e-5 s < acoustic 5e-5 s.
    auto sim = make_simulation<2>(
        with_overrides(base, {"phases[0].rheology.viscosity=100", "numerics.viscous_integration=explicit"}), b);
    const TimeStepLimit l = sim->time_step_limit();
    CHECK(l.limiter == "viscous");
    CHECK(l.dt == rel(0.2 * (1000.0 / 100.0) * dl * dl / 4, rel_tol));
    sim->step(std::numeric_limits<Real>::infinity());
    CHECK(sim->last_time_step().limiter == "viscous");
  }
  {
    // The same with viscous_integration = auto (the default): the viscous limit would bind, so
    // the predictor's viscous part is implicit and the acoustic limit sets dt.
    auto sim = make_simulation<2>(with_overrides(base, {"phases[0].rheology.viscosity=100"}), b);
    CHECK(sim->scene().resolved["numerics"]["viscous_integration_used"] == "implicit");
    const TimeStepLimit l = sim->time_step_limit();
    CHECK(l.limiter == "acoustic");
    CHECK(l.dt == rel(0.2 * dl / sim->sound_speed(), rel_tol));
  }
  {
    auto sim = make_simulation<2>(with_overrides(base, {"time.dt_max=1e-6"}), b);
    const TimeStepLimit l = sim->time_step_limit();
    CHECK(l.limiter == "dt_max");
    CHECK(l.dt == 1e-6);
    sim->step(std::numeric_limits<Real>::infinity());
    CHECK(sim->last_time_step().limiter == "dt_max");
    CHECK(sim->time() == 1e-6);
  }
  {
    // The artificial viscosity's own explicit limit: dl^2 / (2D nu_av) C_r, nu_av = alpha c0 dl.
    // With alpha_av = 1: nu_av = 19.8 * 0.005 = 0.099 m^2/s, limit 0.2 * 2.5e-5 / (4 * 0.099)
    // = 1.26e-5 s < acoustic 5.05e-5 s. It is reported as "viscous".
    auto sim =
        make_simulation<2>(with_overrides(base, {"hooks=[{\"model\":\"artificial_viscosity\",\"alpha\":1}]"}), b);
    const Real nu_av = 1.0 * sim->sound_speed() * dl;
    const TimeStepLimit l = sim->time_step_limit();
    CHECK(l.limiter == "viscous");
    CHECK(l.dt == rel(0.2 * dl * dl / (4 * nu_av), 1e-12));
  }
}
