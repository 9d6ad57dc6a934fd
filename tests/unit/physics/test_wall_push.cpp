// The farthest push-back (Simulation::max_wall_push, diagnostics.csv's max_wall_push_over_spacing)
// against its closed form: a lone particle thrown at a tank's floor without gravity. Its pressure
// is 0 (under-dense, clamped) and so is every ghost's (extrapolated from it, no gravity), so there
// is no pressure gradient. A ghost's velocity has no normal part, so the viscous sum slows the
// particle as it nears the floor: its viscosity is 1e-12 Pa s here, which leaves that under 1e-12
// of its speed. So the particle flies straight, r^{n+1} = r^n + dt u, until the step that takes it
// below the floor at y = 0; the wall puts it back onto the floor, by exactly the depth it reached,
// and removes its velocity into the floor. No later step pushes it again.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

TEST_CASE("wall push-back: a particle thrown at the floor is put back by the depth it reached, once") {
  const Json scene = Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.01,
    "domain": { "min": [-0.1, -0.1], "max": [1.1, 1.1] },
    "gravity": [0.0, 0.0],
    "time": { "t_end": 1.0, "cfl": 0.2 },
    "phases": [ { "name": "water", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 1e-12 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.5, 0.1], "max": [0.51, 0.11], "velocity": [0.0, -1.0] } ],
    "boundaries": [ { "model": "wall", "shape": "tank", "min": [0.0, 0.0], "max": [1.0, 1.0], "slip": "free_slip" } ],
    "numerics": { "eos": { "sound_speed": 10.0 } },
    "output": { "formats": ["csv"] }
  })");
  const Builtins b;
  auto sim = make_simulation<2>(scene, b, "wall_push.json");
  REQUIRE(sim->generation().phase_particles == 1);
  const auto phase = [&] {
    for (std::size_t i = 0; i < sim->particles().size(); ++i)
      if (!sim->particles().is_wall(i)) return i;
    return std::size_t{0};
  };
  Real y = sim->particles().position()[phase()][1];  // 0.105 m: lattice point (k + 0.5) dl
  REQUIRE(y == doctest::Approx(0.105));
  Real expected = 0;
  Index pushes = 0;
  for (int step = 0; step < 2000 && sim->time() < 0.2; ++step) {
    sim->step(std::numeric_limits<Real>::infinity());
    const Real dt = sim->last_time_step().dt;
    const Real free = y - dt * 1.0;  // where the straight flight would have taken it
    const std::size_t i = phase();
    const Vec<2>& x = sim->particles().position()[i];
    if (free < 0) {
      // the crossing step: back on the floor, no velocity into it
      CHECK(sim->last_step_crossings() == 1);
      CHECK(x[1] == 0.0);
      CHECK(sim->particles().velocity()[i][1] == 0.0);
      expected = -free;
      ++pushes;
      break;
    }
    CHECK(sim->last_step_crossings() == 0);
    CHECK(x[1] == doctest::Approx(free).epsilon(1e-12));
    y = x[1];
  }
  REQUIRE(pushes == 1);
  CHECK(expected > 0);
  CHECK(sim->max_wall_push() == doctest::Approx(expected).epsilon(1e-9));
  CHECK(sim->diagnostics().max_wall_push == doctest::Approx(expected / 0.01).epsilon(1e-9));
  // At rest on the floor: no further push, the farthest stays.
  for (int step = 0; step < 20; ++step) sim->step(std::numeric_limits<Real>::infinity());
  CHECK(sim->diagnostics().wall_crossings == 1);
  CHECK(sim->max_wall_push() == doctest::Approx(expected).epsilon(1e-9));
}
