// The shipped dam break (configs/dam_break.json: a 0.1 x 0.2 m water column against the left wall
// of a 0.5 m tank, free-slip walls), shortened: mass conservation, bitwise determinism across
// thread counts, and walls never crossed through the impact on the right wall.
#include <doctest/doctest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "support/physics_support.hpp"
#include "wcmps/measure/front_tracker.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

constexpr Real inf = std::numeric_limits<Real>::infinity();

// Total mass sum rho_i dl^D of the phase particles, summed in id order (the particle order
// changes with every reordering, and a floating-point sum depends on its order; in id order the
// sum is a fixed sequence of the same numbers, so "exactly constant" can be tested with ==).
template <int D>
Real total_mass(const PhaseState<D>& s, Real dl) {
  Real m = 0;
  for (Real r : s.rho) m += r * std::pow(dl, D);
  return m;
}

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("physics: dam break conserves the phase particle count and the total mass exactly") {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  const Builtins b;
  // The shipped scene at its own resolution (3200 water particles); 200 steps (about 5 ms of
  // flow) cover 20 reorderings (sort_interval 10) and the start of the collapse, where every
  // particle moves and the neighbour grid is rebuilt twice per step: enough to catch a particle
  // lost or duplicated by the sort, the wrap or the wall push-back.
  auto sim = make_simulation<2>(config("dam_break.json"), b, "dam_break.json");
  const Real dl = sim->scene().spacing;
  const PhaseState<2> s0 = phase_state(*sim);
  const std::size_t n0 = s0.id.size();
  REQUIRE(n0 == 3200);  // 40 x 80 on dl = 2.5 mm
  const Real m0 = total_mass(s0, dl);
  CHECK(m0 == rel(1000.0 * 0.1 * 0.2, 1e-12));  // rho L 2L per metre of depth
  for (int k = 0; k < 200; ++k) {
    sim->step(inf);
    const Diagnostics d = sim->diagnostics();
    REQUIRE(d.count_per_phase.size() == 1);
    REQUIRE(d.count_per_phase[0] == n0);
  }
  const PhaseState<2> s = phase_state(*sim);
  REQUIRE(s.id.size() == n0);
  CHECK(s.id == s0.id);    // the same particles: none lost, none duplicated
  CHECK(s.rho == s0.rho);  // each particle keeps its density
  CHECK(total_mass(s, dl) == m0);
  // The flow did start (so the run was not trivially static): the column has begun to fall.
  CHECK(sim->diagnostics().max_speed > 0.05);
  MESSAGE("dam break after 200 steps: t = " << sim->time() << " s, max speed " << sim->diagnostics().max_speed
                                            << " m/s");
}

TEST_CASE("physics: dam break is bitwise identical on 1 and 2 threads") {
  const Builtins b;
  // 100 steps: 10 reorderings by cell, every loop of the step (viscosity, viscous term, pressure
  // gradient twice, number density, ghosts, push-back) runs split over the threads. A result
  // that depends on the thread count (a scatter, an atomic, a parallel sum) shows within a few
  // steps in the last bits; 100 steps also let a difference grow from round-off.
  const int steps = 100;
  auto run = [&](int threads, const Json& scene) {
    const ThreadCount tc(threads);
    REQUIRE(omp_get_max_threads() == threads);
    auto sim = make_simulation<2>(scene, b, "dam_break.json");
    for (int k = 0; k < steps; ++k) sim->step(inf);
    return phase_state(*sim);
  };
  auto same_on_1_and_2_threads = [&](const Json& scene) {
    const PhaseState<2> a = run(1, scene), c = run(2, scene);
    REQUIRE(a.id == c.id);
    CHECK(bitwise_equal(a.x, c.x));
    CHECK(bitwise_equal(a.u, c.u));
    CHECK(bitwise_equal(a.p, c.p));
    CHECK(bitwise_equal(a.n, c.n));
  };
  SUBCASE("as shipped") {
    const Json scene = config("dam_break.json");
    same_on_1_and_2_threads(scene);
  }
  SUBCASE("with artificial viscosity and operator III") {
    // The other code paths of the step: the artificial viscosity hook and the two-pass stress
    // divergence; at dl = 5 mm (800 particles, a quarter of the cost): thread-count dependence
    // does not need many particles, only more than one per thread and per cell row.
    const Json scene =
        with_overrides(config("dam_break.json"),
                       {"particle_spacing=0.005", "hooks=[{\"model\":\"artificial_viscosity\",\"alpha\":0.1}]",
                        "numerics.viscous_operator=stress_divergence"});
    same_on_1_and_2_threads(scene);
  }
}

TEST_CASE("physics: dam break phase particles never enter the tank walls through the impact") {
  const ThreadCount one_thread(1);  // 200 particles: threads are overhead only (10x slower on a loaded machine)
  const Builtins b;
  // dl = 1 cm instead of 2.5 mm (200 water particles, 10 x 20): the wall treatment (ghost layers
  // ceil(r_e/dl) thick, hydrostatic ghost pressure, push-back) is defined relative to dl, so the
  // coarse run tests the same mechanism, and it affords the whole story in ~1.5 s: the collapse,
  // the surge along the floor (the fast, thin front tongue is where particles first reach into
  // the floor's ghost layer: measured first push-back at t = 0.15 s), the impact on the right
  // wall (measured t = 0.266 s at this resolution, when the front passes x = 0.49 m; Martin &
  // Moyce's Z = 5 at T = t sqrt(2g/L) ~ 3.4 gives 0.24 s) and 0.05 s of run-up. It stops at
  // t = 0.32 s because the run-up jet (5 m/s up the wall) leaves the shipped domain through its
  // top (y = 0.4 m) at t = 0.345 s: a guard fault that is the scene's, not the walls'.
  // At dl = 5 mm the same run takes ~18 s (impact at 0.257 s): too dear for this suite.
  const Json scene = with_overrides(config("dam_break.json"), {"particle_spacing=0.01", "time.t_end=0.32"});
  auto sim = make_simulation<2>(scene, b, "dam_break.json");
  const Real x_lo = 0.0, y_lo = 0.0, x_hi = 0.5;  // the tank interior (boundaries[0].min/max), top open
  const std::size_t n_phase = sim->generation().phase_particles;
  REQUIRE(n_phase == 200);
  const Stopwatch sw;
  Index first_bad_step = -1;
  std::string first_bad;
  Real front = 0, t_impact = -1;
  Index steps_with_pushback = 0;
  Real first_fault_t = -1, first_pushback_t = -1;
  while (sim->time() < 0.32) {
    sim->step(0.32 - sim->time());
    if (sim->last_step_crossings() > 0) {
      if (steps_with_pushback++ == 0) first_pushback_t = sim->time();
    }
    const auto& ps = sim->particles();
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.is_wall(i)) continue;
      const Vec<2>& x = ps.position()[i];
      front = std::max(front, x[0]);
      if (!(x[0] >= x_lo && x[1] >= y_lo && x[0] <= x_hi) && first_bad_step < 0) {
        first_bad_step = sim->steps();
        first_bad = "particle id " + std::to_string(ps.id()[i]) + " at (" + std::to_string(x[0]) + ", " +
                    std::to_string(x[1]) + ")";
      }
    }
    if (t_impact < 0 && front > x_hi - sim->scene().spacing) t_impact = sim->time();
    REQUIRE(sim->diagnostics().count_per_phase[0] == n_phase);
    if (first_fault_t < 0 && sim->check_guards()) first_fault_t = sim->time();
  }
  CAPTURE(first_bad);
  CHECK(first_bad_step == -1);
  CHECK(first_fault_t < 0);  // no guard fault after any step
  const auto fault = sim->check_guards();
  CHECK_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : std::string()));
  // The impact happened within the run (else the test did not test the right wall).
  CHECK(t_impact > 0);
  CHECK(t_impact < 0.3);  // measured 0.266 s; the run must contain the impact and some run-up
  MESSAGE("coarse dam break: impact on the right wall at t = "
          << t_impact << " s; " << sim->steps() << " steps in " << sw.seconds()
          << " s; wall push-backs: " << sim->diagnostics().wall_crossings << " in " << steps_with_pushback
          << " steps (first at t = " << first_pushback_t << " s); max Mach " << sim->max_mach()
          << "; first guard fault at t = " << first_fault_t);
}
