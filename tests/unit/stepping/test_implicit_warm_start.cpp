// numerics.implicit.initial_guess: the implicit solve starts from u^t (last_velocity) or from
// u^t + dt a, a = (u* - u^t)/dt of the last step (extrapolated, simulation.cpp predict_implicit).
// Closed form: a free-falling block with uniform velocity has a zero viscous term and (away from
// round-off) no pressure gradient, so u* = u^t + dt g exactly; from the second step on the
// extrapolated guess is the solution, and CG must stop before its first iteration. A real flow
// (D1 at d_p = 2 d_g, the gate lifting) needs fewer iterations with it and reaches the same
// velocities to within the solver's tolerance.
#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

// A 10 x 10 block of a viscous fluid in free fall, no walls; dt fixed by dt_max.
Json falling_block(const char* guess) {
  Json s = Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.01,
    "domain": { "min": [0.0, -1.0], "max": [1.0, 1.0] },
    "gravity": [0.0, -9.81],
    "time": { "t_end": 0.5, "cfl": 0.2, "dt_max": 1e-4 },
    "phases": [ { "name": "oil", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 50.0 } } ],
    "bodies": [ { "phase": "oil", "shape": "box", "min": [0.4, 0.4], "max": [0.5, 0.5] } ],
    "boundaries": [],
    "numerics": { "viscous_integration": "implicit", "eos": { "sound_speed": 10.0 } },
    "output": { "formats": ["csv"] }
  })");
  s["numerics"]["implicit"]["initial_guess"] = guess;
  return s;
}

}  // namespace

TEST_CASE("implicit warm start: a uniformly accelerating block is solved by the extrapolated guess alone") {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  auto extrapolated = make_simulation<2>(falling_block("extrapolated"), b, "falling_block.json");
  auto last_velocity = make_simulation<2>(falling_block("last_velocity"), b, "falling_block.json");
  REQUIRE(extrapolated->generation().phase_particles == 100);
  for (int k = 0; k < 20; ++k) {
    extrapolated->step(1.0);
    last_velocity->step(1.0);
    REQUIRE(extrapolated->last_solve().converged);
    REQUIRE(last_velocity->last_solve().converged);
    CHECK(last_velocity->last_solve().iterations >= 1);  // u^t is not the solution: gravity acts
    if (k > 0) CHECK(extrapolated->last_solve().iterations == 0);
  }
  // Both are the same discrete solution: u = n dt g for every particle (a zero viscous term).
  const auto ue = phase_state<2>(*extrapolated).u, ul = phase_state<2>(*last_velocity).u;
  const Real expected = 20 * 1e-4 * 9.81;
  for (std::size_t i = 0; i < ue.size(); ++i) {
    CHECK(ue[i].y() == doctest::Approx(-expected).epsilon(1e-8));
    CHECK(ul[i].y() == doctest::Approx(-expected).epsilon(1e-8));
    CHECK(std::abs(ue[i].x()) < 1e-10);
  }
}

TEST_CASE("implicit warm start: D1 needs fewer CG iterations and reaches the same velocities") {
  const ThreadCount one_thread(1);
  Builtins b;
  std::vector<std::vector<Vec<2>>> u;
  std::vector<Index> iterations;
  for (const char* guess : {"extrapolated", "last_velocity"}) {
    auto sim = make_simulation<2>(
        with_overrides(config("dry_collapse_d1.json"),
                       {"particle_spacing=0.0023", std::string("numerics.implicit.initial_guess=") + guess}),
        b, "dry_collapse_d1.json");
    Index total = 0;
    for (int k = 0; k < 60; ++k) {
      sim->step(1.0);
      REQUIRE(sim->last_solve().converged);
      total += sim->last_solve().iterations;
    }
    iterations.push_back(total);
    u.push_back(phase_state<2>(*sim).u);
  }
  MESSAGE("CG iterations over 60 steps: extrapolated " << iterations[0] << ", last_velocity " << iterations[1]);
  CHECK(iterations[0] < iterations[1]);
  Real diff = 0, umax = 0;
  for (std::size_t i = 0; i < u[0].size(); ++i) {
    diff = std::max(diff, (u[0][i] - u[1][i]).norm());
    umax = std::max(umax, u[1][i].norm());
  }
  REQUIRE(umax > 0);
  CHECK(diff / umax < 1e-5);  // two solves to 1e-8 of ||rhs||, 60 steps apart from the same start
}
