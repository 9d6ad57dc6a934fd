// Free fall of a lone particle: no walls, no neighbours, so n = 0, p = 0 (clamped), every
// gradient and viscous sum is empty. Algorithm 1 as implemented (simulation.cpp) then reduces to
//   predictor  u* = u^n + dt g,  r* = r^n + dt u*,
//   corrector  u^{n+1} = u* - alpha dt grad p^{n+1} = u*   (empty sum),
//              r^{n+1} = r^n + dt u^{n+1}                  (erratum 2: from r^n, not from r*),
// i.e. semi-implicit Euler, whose closed form at constant dt is
//   u^n = n dt g,   r^n = r^0 + g dt^2 n (n + 1) / 2 = r^0 + g t^2 / 2 + g dt t / 2   (t = n dt).
// So the scheme's error against the exact g t^2 / 2 is exactly g dt t / 2: first order, and it
// halves when dt halves. (Explicit Euler, r^{n+1} = r^n + dt u^n, would give n (n - 1) / 2 and
// the opposite sign; a double position update r^{n+1} = r* + dt u^{n+1} would double the drift:
// both fail here.)
// dt is held constant by time.dt_max, chosen below the acoustic limit C_r dl / (c0 + |u|) for
// the whole fall (see the scene below), and the limiter is checked to be "dt_max" at every step.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

// dl = 1 cm, c0 = 10 m/s given: the acoustic limit is 0.2 * 0.01 / (10 + |u|) >= 1.34e-4 s for
// |u| <= g * 0.5 s = 4.9 m/s, above both dt_max used (1e-4 and 5e-5 s). The domain holds the
// 1.23 m drop of 0.5 s with room to spare.
Json lone_particle_scene(Real dt_max) {
  Json s = Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.01,
    "domain": { "min": [0.0, -2.0], "max": [1.0, 1.0] },
    "gravity": [0.0, -9.81],
    "time": { "t_end": 0.5, "cfl": 0.2 },
    "phases": [ { "name": "water", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 0.001 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.5, 0.5], "max": [0.51, 0.51] } ],
    "boundaries": [],
    "numerics": { "eos": { "sound_speed": 10.0 } },
    "output": { "formats": ["csv"] }
  })");
  s["time"]["dt_max"] = dt_max;
  return s;
}

struct FallResult {
  Real y_error_vs_exact = 0;    // y_sim - (y0 + g t^2 / 2) at t_end
  Real max_dev_discrete_y = 0;  // max over steps of |y_sim - y_discrete|
  Real max_dev_discrete_u = 0;  // max over steps of |v_sim - v_discrete|
  Real max_dev_recurrence = 0;  // max over steps of |(x, y, u, v)_sim - same recurrence replayed here|
  bool always_dt_max = true;
  Real x_drift = 0;
};

FallResult fall(Real dt, Real t_end) {
  const Builtins b;
  auto sim = make_simulation<2>(lone_particle_scene(dt), b, "free_fall.json");
  REQUIRE(sim->generation().phase_particles == 1);
  REQUIRE(sim->generation().wall_particles == 0);
  const Vec<2> x0 = sim->particles().position()[0];
  const Real g = -9.81;
  const auto steps = static_cast<Index>(std::llround(t_end / dt));
  FallResult r;
  // The same recurrence, operation by operation (simulation.cpp: u += dt * (g + 0 - 0); x = x0 + dt u).
  Vec<2> xr = x0, ur = Vec<2>::Zero();
  const Vec<2> gv(0.0, g);
  for (Index n = 1; n <= steps; ++n) {
    sim->step(std::numeric_limits<Real>::infinity());
    if (sim->last_time_step().limiter != "dt_max" || sim->last_time_step().dt != dt) r.always_dt_max = false;
    ur += dt * gv;
    xr = xr + dt * ur;
    const Vec<2>& x = sim->particles().position()[0];
    const Vec<2>& u = sim->particles().velocity()[0];
    const Real nn = static_cast<Real>(n);
    const Real y_discrete = x0[1] + g * dt * dt * nn * (nn + 1) / 2;
    const Real v_discrete = nn * dt * g;
    r.max_dev_discrete_y = std::max(r.max_dev_discrete_y, std::abs(x[1] - y_discrete));
    r.max_dev_discrete_u = std::max(r.max_dev_discrete_u, std::abs(u[1] - v_discrete));
    r.max_dev_recurrence =
        std::max({r.max_dev_recurrence, (x - xr).cwiseAbs().maxCoeff(), (u - ur).cwiseAbs().maxCoeff()});
    r.x_drift = std::max(r.x_drift, std::abs(x[0] - x0[0]) + std::abs(u[0]));
  }
  const Real t = static_cast<Real>(steps) * dt;
  CHECK(sim->time() == rel(t, 1e-12));  // sum of equal dt: round-off only
  CHECK(sim->steps() == steps);
  r.y_error_vs_exact = sim->particles().position()[0][1] - (x0[1] + 0.5 * g * t * t);
  CHECK_FALSE(sim->check_guards().has_value());
  CHECK(sim->particles().pressure()[0] == 0);
  CHECK(sim->particles().number_density()[0] == 0);
  return r;
}

}  // namespace

TEST_CASE("physics: free fall follows the discrete solution of Algorithm 1 and converges at first order") {
  const ThreadCount one_thread(1);  // one particle: threads are overhead only
  const Real t_end = 0.5, g = 9.81;
  const FallResult coarse = fall(1e-4, t_end);  // 5000 steps
  const FallResult fine = fall(5e-5, t_end);    // 10000 steps
  for (const FallResult* r : {&coarse, &fine}) {
    CHECK(r->always_dt_max);
    // Round-off: y ~ 1 m accumulated over <= 1e4 steps of ~1e-16 relative each: <= 1e-12 m; the
    // closed forms n dt g and n (n+1)/2 dt^2 g are evaluated in another order, so allow 1e-10 m
    // (and 1e-10 m/s), still 6 orders of magnitude below the O(dt) drift 1.2e-4 m being tested.
    CHECK(r->max_dev_discrete_y < 1e-10);
    CHECK(r->max_dev_discrete_u < 1e-10);
    // The recurrence replayed with the same operations: round-off only (1e-12: the core may be
    // compiled with other contraction flags than the test).
    CHECK(r->max_dev_recurrence < 1e-12);
    // Gravity is along -y only: the particle never moves in x.
    CHECK(r->x_drift == 0);
  }
  // Error against g t^2 / 2 is - g dt t / 2 (the particle is ahead: it has fallen further).
  MESSAGE("free fall at t = 0.5 s: error vs g t^2/2 = "
          << coarse.y_error_vs_exact << " m (dt = 1e-4 s), " << fine.y_error_vs_exact
          << " m (dt = 5e-5 s); max deviation from "
          << "the discrete solution y, v: " << coarse.max_dev_discrete_y << " m, " << coarse.max_dev_discrete_u
          << " m/s (dt = 1e-4 s), " << fine.max_dev_discrete_y << " m, " << fine.max_dev_discrete_u
          << " m/s (dt = 5e-5 s); from the replayed recurrence: "
          << std::max(coarse.max_dev_recurrence, fine.max_dev_recurrence));
  CHECK(coarse.y_error_vs_exact == rel(-g * 1e-4 * t_end / 2, 1e-6));
  CHECK(fine.y_error_vs_exact == rel(-g * 5e-5 * t_end / 2, 1e-6));
  // First order: the error halves when dt halves (to round-off: 1e-6 of the ratio).
  CHECK(coarse.y_error_vs_exact / fine.y_error_vs_exact == rel(2.0, 1e-6));
}
