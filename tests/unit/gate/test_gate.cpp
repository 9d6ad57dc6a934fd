// The moving gate (plugins/boundary/gate): a plate of ghost particles whose position follows the
// time alone (placement + offset(t), constant velocity or piecewise-linear path, from start_time),
// through every reordering of the particles by cell; its ghosts' velocity (plate velocity plus
// the slip condition); a water column held by the gate and released when it is lifted (the
// paper's gate, Sec. 4.2 and Table 1); removal; and the errors of bad parameters.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "support/physics_support.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

constexpr Real inf = std::numeric_limits<Real>::infinity();
constexpr Real dl = 0.01;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// A 10 x 20 cm water column (dl = 1 cm, 200 particles) against the left wall of a 50 cm tank
// (free-slip, as configs/dam_break.json), c0 = 35 m/s; boundaries[1] is the gate given.
Json dam_with_gate(const Json& gate) {
  Json s = Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.01,
    "domain": { "min": [-0.05, -0.05], "max": [0.55, 0.45] },
    "gravity": [0.0, -9.81],
    "time": { "t_end": 1.0, "cfl": 0.2 },
    "phases": [ { "name": "water", "kind": "fluid", "density": 1000.0,
                  "rheology": { "model": "newtonian", "viscosity": 0.001 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.0, 0.0], "max": [0.1, 0.2] } ],
    "boundaries": [ { "model": "wall", "shape": "tank", "min": [0.0, 0.0], "max": [0.5, 0.4], "slip": "free_slip" } ],
    "numerics": { "eos": { "sound_speed": 35.0 } },
    "output": { "formats": ["csv"] }
  })");
  Json g = gate;
  g["model"] = "gate";
  s["boundaries"].push_back(g);
  return s;
}

// The gate's ghosts (boundary index 1) by particle id: position and velocity.
struct GhostView {
  std::map<Index, Vec<2>> x, u, normal;
};
GhostView gate_ghosts(const Simulation<2>& sim, std::int32_t boundary = 1) {
  const ParticleSet<2>& ps = sim.particles();
  const auto& n = ps.field<Vec<2>>("wall_normal");
  GhostView v;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.is_wall(i) || ps.phase()[i] != boundary) continue;
    v.x[ps.id()[i]] = ps.position()[i];
    v.u[ps.id()[i]] = ps.velocity()[i];
    v.normal[ps.id()[i]] = n[i];
  }
  return v;
}

// The plate's offset and velocity as the gate defines them (the same arithmetic, so that "equal"
// can be tested with ==): a constant velocity from start on, or a piecewise-linear path.
struct Motion {
  Real start = 0;
  Vec<2> velocity = Vec<2>::Zero();
  std::vector<Real> t;    // path times (from start); empty: constant velocity
  std::vector<Vec<2>> d;  // path offsets
  Vec<2> offset(Real time) const {
    const Real tau = time - start;
    if (t.empty()) return tau > 0 ? Vec<2>(velocity * tau) : Vec<2>::Zero();
    if (tau <= t.front()) return d.front();
    if (tau >= t.back()) return d.back();
    const std::size_t k = segment(tau);
    const Real s = (tau - t[k]) / (t[k + 1] - t[k]);
    return d[k] + s * (d[k + 1] - d[k]);
  }
  Vec<2> plate_velocity(Real time) const {
    const Real tau = time - start;
    if (t.empty()) return tau >= 0 ? velocity : Vec<2>::Zero();
    if (tau < t.front() || tau >= t.back()) return Vec<2>::Zero();
    const std::size_t k = segment(tau);
    return (d[k + 1] - d[k]) / (t[k + 1] - t[k]);
  }
  std::size_t segment(Real tau) const {
    return static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin()) - 1;
  }
};

// True when the ghost at x has a phase particle within r_e.
bool has_phase_neighbour(const Simulation<2>& sim, const Vec<2>& x) {
  bool any = false;
  sim.grid().for_each_neighbour_of_point(sim.particles().position(), x, sim.kernel().re,
                                         [&](Index j, const Vec<2>&, Real) {
                                           if (!sim.particles().is_wall(static_cast<std::size_t>(j))) any = true;
                                         });
  return any;
}

// Steps the simulation to t_end, checking after every step that every ghost of the gate sits at
// its initial position + offset(t) of the step's start (move() places the ghosts at the start of
// the step) exactly, and that ghosts without a phase neighbour move with the plate velocity at
// the end of the step (the last update_ghosts is at t + dt). Returns the number of steps.
Index follow_motion(Simulation<2>& sim, const Motion& m, Real t_end, const std::map<Index, Vec<2>>& x0, Real& max_error,
                    Index& velocity_checks) {
  Index steps = 0;
  max_error = 0;
  velocity_checks = 0;
  while (sim.time() < t_end) {
    const Real t = sim.time();
    sim.step(inf);
    ++steps;
    const GhostView g = gate_ghosts(sim);
    REQUIRE(g.x.size() == x0.size());
    const Vec<2> off = m.offset(t);
    bool exact = true;
    for (const auto& [id, x] : g.x) {
      const Vec<2> want = x0.at(id) + off;
      exact = exact && x == want;
      max_error = std::max(max_error, (x - want).cwiseAbs().maxCoeff());
    }
    REQUIRE_MESSAGE(exact,
                    "step " << steps << ", t = " << t << ": ghosts off their path by up to " << max_error << " m");
    const Vec<2> v = m.plate_velocity(sim.time());
    bool plate_velocity = true;
    for (const auto& [id, u] : g.u) {
      if (has_phase_neighbour(sim, g.x.at(id))) continue;
      plate_velocity = plate_velocity && u == v;
      ++velocity_checks;
    }
    REQUIRE_MESSAGE(plate_velocity, "step " << steps << ", t = " << sim.time()
                                            << ": a ghost away from the flow does not move with the plate");
  }
  return steps;
}

std::string input_error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

}  // namespace

TEST_CASE("gate: ghosts follow placement + v t exactly through reorderings every step") {
  const ThreadCount one_thread(1);
  const Builtins b;
  // A plate off the floor, clear of the water, moving diagonally up and left; particles sorted by
  // cell every step (sort_interval 1), so the ghosts change index at nearly every step.
  Json scene = dam_with_gate(Json::parse(R"({ "shape": "box", "min": [0.3, 0.05], "max": [0.34, 0.15],
                                              "velocity": [-0.3, 0.8] })"));
  scene["numerics"]["sort_interval"] = 1;
  auto sim = make_simulation<2>(scene, b, "gate.json");
  const GhostView g0 = gate_ghosts(*sim);
  REQUIRE(g0.x.size() == 40);  // 4 x 10 lattice points in [0.3, 0.34] x [0.05, 0.15]
  for (const auto& [id, x] : g0.x) {
    // The wall lattice: x_k = (k + 1/2) dl.
    CHECK(std::abs(x[0] / dl - 0.5 - std::round(x[0] / dl - 0.5)) < 1e-9);
    CHECK(std::abs(x[1] / dl - 0.5 - std::round(x[1] / dl - 0.5)) < 1e-9);
    CHECK(x[0] > 0.3);
    CHECK(x[0] < 0.34);
  }
  Motion m;
  m.velocity = Vec<2>(-0.3, 0.8);
  // 0.03 s: ~500 steps, 500 reorderings; the plate moves by (-9, 24) mm.
  Real max_error = 0;
  Index velocity_checks = 0;
  const Index steps = follow_motion(*sim, m, 0.03, g0.x, max_error, velocity_checks);
  CHECK(steps > 400);
  CHECK(max_error == 0.0);
  CHECK(velocity_checks > 0);
  const auto fault = sim->check_guards();
  CHECK_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : std::string()));
  // The origins are a particle field that moves with the particles.
  CHECK(sim->particles().has_field("gate_origin_1"));
  MESSAGE("constant velocity: " << steps << " steps (each one a reordering), t = " << sim->time()
                                << " s, largest deviation from placement + v t: " << max_error << " m");
}

TEST_CASE(
    "gate: a piecewise-linear path with a start time - before the start - on each segment - after the last point") {
  const ThreadCount one_thread(1);
  const Builtins b;
  // Rests until 0.01 s, then along the path (times from start_time): right 2 cm in 10 ms, up
  // 3 cm in 15 ms, then at rest at (2, 3) cm.
  Json scene = dam_with_gate(Json::parse(R"({ "shape": "box", "min": [0.3, 0.05], "max": [0.34, 0.15],
                                              "start_time": 0.01,
                                              "path": [[0.0, 0.0, 0.0], [0.01, 0.02, 0.0], [0.025, 0.02, 0.03]] })"));
  scene["numerics"]["sort_interval"] = 1;
  auto sim = make_simulation<2>(scene, b, "gate.json");
  const GhostView g0 = gate_ghosts(*sim);
  REQUIRE(g0.x.size() == 40);
  Motion m;
  m.start = 0.01;
  m.t = {0.0, 0.01, 0.025};
  m.d = {Vec<2>(0, 0), Vec<2>(0.02, 0), Vec<2>(0.02, 0.03)};
  // Checks at the phases of the motion, then everything in between.
  CHECK(m.plate_velocity(0.005)[0] == 0.0);
  CHECK(m.plate_velocity(0.015)[0] == doctest::Approx(2.0));
  CHECK(m.plate_velocity(0.025)[1] == doctest::Approx(2.0));
  CHECK(m.plate_velocity(0.04) == Vec<2>::Zero());
  Real max_error = 0;
  Index velocity_checks = 0;
  const Index steps = follow_motion(*sim, m, 0.045, g0.x, max_error, velocity_checks);
  CHECK(max_error == 0.0);
  CHECK(velocity_checks > 0);
  // At the end (after the last point) the plate rests at the last offset.
  const GhostView g = gate_ghosts(*sim);
  for (const auto& [id, x] : g.x) {
    CHECK(x[0] == doctest::Approx(g0.x.at(id)[0] + 0.02).epsilon(1e-12));
    CHECK(x[1] == doctest::Approx(g0.x.at(id)[1] + 0.03).epsilon(1e-12));
    if (!has_phase_neighbour(*sim, x)) CHECK(g.u.at(id) == Vec<2>::Zero());
  }
  MESSAGE("path: " << steps << " steps to t = " << sim->time() << " s, largest deviation " << max_error << " m");
}

TEST_CASE(
    "gate: ghost velocity is the plate velocity plus the mirrored (no-slip) or copied (free-slip) tangential flow") {
  const ThreadCount one_thread(1);
  const Builtins b;
  // The gate against the water column's right side, lifted at 1 m/s from t = 0. At construction
  // the water is at rest, so near the plate the flow's velocity relative to the plate is
  // rel = -v_g: no-slip mirrors its tangential part (u_g = v_g - rel_t = 2 v_g on the side face),
  // free-slip copies it (u_g = v_g + rel_t = 0 there); the normal part is always the plate's.
  for (const std::string slip : {"no_slip", "free_slip"}) {
    CAPTURE(slip);
    Json gate = Json::parse(R"({ "shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3], "velocity": [0.0, 1.0] })");
    gate["slip"] = slip;
    auto sim = make_simulation<2>(dam_with_gate(gate), b, "gate.json");
    const Vec<2> vg(0.0, 1.0);
    const GhostView g = gate_ghosts(*sim);
    Index near = 0, side = 0;
    for (const auto& [id, x] : g.x) {
      const Vec<2>& n = g.normal.at(id);
      const Vec<2>& u = g.u.at(id);
      if (!has_phase_neighbour(*sim, x)) {
        CHECK(u == vg);
        continue;
      }
      ++near;
      const Vec<2> rel = -vg;
      const Vec<2> tangential = rel - rel.dot(n) * n;
      const Vec<2> want = slip == "no_slip" ? Vec<2>(vg - tangential) : Vec<2>(vg + tangential);
      CHECK(u[0] == doctest::Approx(want[0]).epsilon(1e-12));
      CHECK(u[1] == doctest::Approx(want[1]).epsilon(1e-12));
      if (n == Vec<2>(-1.0, 0.0)) {
        ++side;
        CHECK(u[1] == doctest::Approx(slip == "no_slip" ? 2.0 : 0.0).epsilon(1e-12));
      }
    }
    CHECK(near > 20);
    CHECK(side > 10);
    // During the flow, the ghosts' velocity relative to the plate has no normal component.
    for (int k = 0; k < 50; ++k) sim->step(inf);
    const GhostView h = gate_ghosts(*sim);
    Real max_normal = 0;
    for (const auto& [id, u] : h.u) max_normal = std::max(max_normal, std::abs((u - vg).dot(h.normal.at(id))));
    CHECK(max_normal < 1e-12);
  }
}

TEST_CASE("gate: a water column is held while the gate rests and released when it is lifted") {
  const ThreadCount one_thread(1);
  const Builtins b;
  // The paper's gate (Sec. 4.2): a plate 4 dl thick at x = l0 = 0.1 m on the floor, 0.3 m high,
  // in front of the 0.2 m column; at rest until 0.1 s, then lifted at 1 m/s (Table 1's v_g for
  // S1/S2). Its bottom clears the column top at 0.3 s; the run ends at 0.35 s.
  const Real l0 = 0.1, w = 0.04, h = 0.3, H = 0.2, vg = 1.0, t0 = 0.1, t_end = 0.35;
  Json gate = Json::parse(R"({ "shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3], "velocity": [0.0, 1.0],
                               "start_time": 0.1 })");
  // Artificial viscosity 0.1 (as configs/hydrostatic.json) damps the start-up oscillation of the
  // column: measured largest displacement while held 1.5 mm with it, 4.6 mm without (and the
  // same, bitwise, against a fixed wall box: see the next test).
  Json scene = dam_with_gate(gate);
  scene["hooks"] = Json::parse(R"([{ "model": "artificial_viscosity", "alpha": 0.1 }])");
  auto sim = make_simulation<2>(scene, b, "gate.json");
  REQUIRE(sim->generation().phase_particles == 200);
  const PhaseState<2> s0 = phase_state(*sim);
  Real held_front = 0, held_displacement = 0, front_at_clear = -1, t_past_gate = -1;
  Index inside = 0;
  std::string first_inside;
  const Stopwatch sw;
  while (sim->time() < t_end) {
    sim->step(t_end - sim->time());
    const Real t = sim->time();
    // The plate's region now (constrain uses the plate at the end of the step).
    const Real bottom = t > t0 ? vg * (t - t0) : 0.0;
    const auto& ps = sim->particles();
    Real front = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (ps.is_wall(i)) continue;
      const Vec<2>& x = ps.position()[i];
      front = std::max(front, x[0]);
      if (x[0] > l0 && x[0] < l0 + w && x[1] > bottom && x[1] < bottom + h) {
        if (inside++ == 0) first_inside = "id " + std::to_string(ps.id()[i]) + " at t = " + std::to_string(t);
      }
    }
    if (t <= t0) {
      held_front = std::max(held_front, front);
      const PhaseState<2> s = phase_state(*sim);
      for (std::size_t k = 0; k < s.x.size(); ++k)
        held_displacement = std::max(held_displacement, (s.x[k] - s0.x[k]).norm());
    }
    if (t_past_gate < 0 && front > l0 + w + dl) t_past_gate = t;
    if (front_at_clear < 0 && bottom >= H) front_at_clear = front;
    REQUIRE(sim->diagnostics().count_per_phase[0] == 200);
  }
  CAPTURE(first_inside);
  CHECK(inside == 0);
  // Held: nothing beyond the plate's face, the column barely moved (weak compressibility).
  CHECK(held_front <= l0);
  CHECK(held_displacement < 0.5 * dl);
  // Released: the water flows out under the lifted plate; when the plate's bottom clears the
  // column top the front is well past the gate.
  CHECK(t_past_gate > t0);
  CHECK(front_at_clear > l0 + w + 0.05);
  const auto fault = sim->check_guards();
  CHECK_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : std::string()));
  MESSAGE("gate dam: held to t = " << t0 << " s (front " << held_front << " m, largest displacement "
                                   << held_displacement << " m); front past the gate at t = " << t_past_gate
                                   << " s; front " << front_at_clear << " m when the plate cleared the column (t = "
                                   << t0 + H / vg << " s); " << sim->steps() << " steps in " << sw.seconds()
                                   << " s; wall push-backs " << sim->diagnostics().wall_crossings);
}

TEST_CASE("gate: a gate at rest acts exactly as a fixed wall box") {
  const ThreadCount one_thread(1);
  const Builtins b;
  // The same plate as a resting gate and as the wall plugin's solid box (both no-slip): the same
  // ghosts on the same lattice points with the same normals, so the flow is bitwise the same.
  const Json plate = Json::parse(R"({ "shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3] })");
  auto gate_sim = make_simulation<2>(dam_with_gate(plate), b, "gate.json");
  Json wall_scene = dam_with_gate(plate);
  wall_scene["boundaries"][1]["model"] = "wall";
  auto wall_sim = make_simulation<2>(wall_scene, b, "gate.json");
  REQUIRE(gate_sim->generation().wall_particles == wall_sim->generation().wall_particles);
  for (int k = 0; k < 300; ++k) {
    gate_sim->step(inf);
    wall_sim->step(inf);
  }
  const PhaseState<2> a = phase_state(*gate_sim), c = phase_state(*wall_sim);
  REQUIRE(a.id == c.id);
  CHECK(a.x == c.x);
  CHECK(a.u == c.u);
  CHECK(a.p == c.p);
  CHECK(gate_sim->time() == wall_sim->time());
}

TEST_CASE("gate: a lifted gate gives bitwise the same flow on 1 and 2 threads") {
  const Builtins b;
  // move() is serial, update_ghosts and constrain are gather-only: the thread count must not show.
  const Json scene = dam_with_gate(Json::parse(R"({ "shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3],
                                                    "velocity": [0.0, 1.6] })"));
  auto run = [&](int threads) {
    const ThreadCount tc(threads);
    auto sim = make_simulation<2>(scene, b, "gate.json");
    for (int k = 0; k < 100; ++k) sim->step(inf);
    return phase_state(*sim);
  };
  const PhaseState<2> a = run(1), c = run(2);
  REQUIRE(a.id == c.id);
  CHECK(a.x == c.x);
  CHECK(a.u == c.u);
  CHECK(a.p == c.p);
}

TEST_CASE("gate: remove_after parks the plate beyond the grid where it touches nothing") {
  const ThreadCount one_thread(1);
  const Builtins b;
  Json gate = Json::parse(R"({ "shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3], "velocity": [0.0, 1.0],
                               "remove_after": 0.05 })");
  auto sim = make_simulation<2>(dam_with_gate(gate), b, "gate.json");
  const GhostView g0 = gate_ghosts(*sim);
  const Real re = sim->kernel().re;
  bool parked_checked = false;
  while (sim->time() < 0.08) {
    const Real t = sim->time();
    sim->step(inf);
    const GhostView g = gate_ghosts(*sim);
    if (t < 0.05) continue;
    parked_checked = true;
    bool parked = true;
    for (const auto& [id, x] : g.x) {
      parked = parked && x[0] == g0.x.at(id)[0];  // parked straight up
      parked = parked && x[1] >= sim->grid().upper()[1] + 2 * re - 1e-12;
      parked = parked && !has_phase_neighbour(*sim, x);
      parked = parked && g.u.at(id) == Vec<2>::Zero();
    }
    REQUIRE_MESSAGE(parked, "t = " << t << ": a ghost of the removed gate is not parked");
    REQUIRE(sim->diagnostics().count_per_phase[0] == 200);
  }
  CHECK(parked_checked);
  const auto fault = sim->check_guards();
  CHECK_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : std::string()));
}

TEST_CASE("gate: a 3-D plate follows its path") {
  const ThreadCount one_thread(1);
  const Builtins b;
  Json scene = Json::parse(R"({
    "dimension": 3,
    "particle_spacing": 0.01,
    "domain": { "min": [-0.05, -0.05, -0.05], "max": [0.13, 0.13, 0.2] },
    "time": { "t_end": 1.0 },
    "phases": [ { "name": "water", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 0.001 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.0, 0.0, 0.0], "max": [0.04, 0.08, 0.04] } ],
    "boundaries": [ { "model": "wall", "shape": "tank", "min": [0.0, 0.0, 0.0], "max": [0.08, 0.08, 0.12] },
                    { "model": "gate", "shape": "box", "min": [0.04, 0.0, 0.0], "max": [0.08, 0.08, 0.08],
                      "path": [[0.0, 0.0, 0.0, 0.0], [0.01, 0.0, 0.0, 0.01]] } ],
    "numerics": { "sort_interval": 1 },
    "output": { "formats": ["csv"] }
  })");
  auto sim = make_simulation<3>(scene, b, "gate3d.json");
  const ParticleSet<3>& ps = sim->particles();
  std::map<Index, Vec<3>> x0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.is_wall(i) && ps.phase()[i] == 1) x0[ps.id()[i]] = ps.position()[i];
  REQUIRE(x0.size() == 4 * 8 * 8);  // 4 x 8 x 8 lattice points (all within 4 layers of a face)
  Index steps = 0;
  while (sim->time() < 0.015) {
    const Real t = sim->time();
    sim->step(inf);
    ++steps;
    const Real dz = std::min(t, 0.01);  // up 1 cm in 10 ms, then at rest
    Real err = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.is_wall(i) || ps.phase()[i] != 1) continue;
      const Vec<3>& a = x0.at(ps.id()[i]);
      err = std::max({err, std::abs(ps.position()[i][0] - a[0]), std::abs(ps.position()[i][1] - a[1]),
                      std::abs(ps.position()[i][2] - (a[2] + dz))});
    }
    REQUIRE_MESSAGE(err < 1e-15, "t = " << t << ": 3-D plate off its path by " << err << " m");
  }
  CHECK(steps > 10);
  const auto fault = sim->check_guards();
  CHECK_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : std::string()));
}

TEST_CASE("gate: bad parameters are InputErrors naming the key") {
  const Builtins b;
  auto error = [&](const std::string& gate_json) {
    return input_error_of([&] { (void)make_simulation<2>(dam_with_gate(Json::parse(gate_json)), b, "gate.json"); });
  };
  const std::string box = R"("shape": "box", "min": [0.1, 0.0], "max": [0.14, 0.3])";
  std::string e = error("{" + box + R"(, "velocity": [0.0, 1.0], "path": [[0, 0, 0], [1, 0, 1]] })");
  CAPTURE(e);
  CHECK(contains(e, "boundaries[1].path"));
  CHECK(contains(e, "not both"));
  e = error("{" + box + R"(, "path": [[0, 0, 0], [0.5, 0, 1], [0.5, 0, 2]] })");
  CHECK(contains(e, "boundaries[1].path[2]"));
  CHECK(contains(e, "increase"));
  e = error("{" + box + R"(, "path": [[0, 0, 0], [0.5, 0, 1], [0.2, 0, 2]] })");
  CHECK(contains(e, "boundaries[1].path[2]"));
  e = error("{" + box + R"(, "path": [[0, 0, 0], [0.5, 1]] })");
  CHECK(contains(e, "boundaries[1].path[1]"));
  CHECK(contains(e, "[t, dx, dy]"));
  e = error("{" + box + R"(, "path": [[0, 0, 0], "up"] })");
  CHECK(contains(e, "boundaries[1].path[1]"));
  e = error("{" + box + R"(, "path": [[0, 0, 0.1], [1, 0, 1]] })");
  CHECK(contains(e, "boundaries[1].path[0]"));
  CHECK(contains(e, "zero offset"));
  e = error("{" + box + R"(, "path": [[-1, 0, 0], [1, 0, 1]] })");
  CHECK(contains(e, "boundaries[1].path[0]"));
  e = error("{" + box + R"(, "path": [[0, 0, 0]] })");
  CHECK(contains(e, "boundaries[1].path"));
  CHECK(contains(e, "at least 2"));
  e = error("{" + box + R"(, "path": 3 })");
  CHECK(contains(e, "boundaries[1].path"));
  e = error("{" + box + R"(, "velocity": [0.0, 1.0, 0.0] })");
  CHECK(contains(e, "boundaries[1].velocity"));
  e = error("{" + box + R"(, "velocity": [0.0, 1.0], "start_time": -1 })");
  CHECK(contains(e, "boundaries[1].start_time"));
  e = error("{" + box + R"(, "velocity": [0.0, 1.0], "remove_after": -1 })");
  CHECK(contains(e, "boundaries[1].remove_after"));
  e = error(R"({ "shape": "box", "max": [0.14, 0.3] })");
  CHECK(contains(e, "boundaries[1].min"));
  e = error(R"({ "shape": "box", "min": [0.14, 0.0], "max": [0.1, 0.3] })");
  CHECK(contains(e, "boundaries[1]"));
  CHECK(contains(e, "max > min"));
  e = error("{" + box + R"(, "velocty": [0.0, 1.0] })");
  CHECK(contains(e, "boundaries[1].velocty"));
  CHECK(contains(e, "velocity"));  // did you mean
  e = error("{" + box + R"(, "slip": "sticky" })");
  CHECK(contains(e, "boundaries[1].slip"));
  // A resting plate (neither velocity nor path) is valid.
  CHECK(error("{" + box + "}") == "(no InputError)");
}
