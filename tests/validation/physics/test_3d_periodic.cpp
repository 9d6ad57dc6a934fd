// A small 3-D hydrostatic tank, and a periodic-in-x fluid layer between two wall boxes.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>

#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {
constexpr Real inf = std::numeric_limits<Real>::infinity();

// 3-D: an 8 x 8 x 8 water cube (dl = 1 cm) in a tank 8 x 8 x 12 cm, open top, default kernel
// (r_e = 3.1 dl, 4 ghost layers): 512 water and 3328 wall particles. 200 steps at dt = 0.2 dl / c0
// (c0 = 10 sqrt(2 g 0.08) = 12.5 m/s) are 0.032 s, five acoustic transits of the 8 cm column:
// the impulsive start of gravity has loaded the bottom and every 3-D loop (cubic neighbourhoods,
// 3-D ghosts of the faces, edges and corners, the z-gravity) has been exercised many times.
Json tank3d() {
  return Json::parse(R"({
    "dimension": 3,
    "particle_spacing": 0.01,
    "domain": { "min": [-0.05, -0.05, -0.05], "max": [0.13, 0.13, 0.2] },
    "time": { "t_end": 1.0 },
    "phases": [ { "name": "water", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 0.001 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.0, 0.0, 0.0], "max": [0.08, 0.08, 0.08] } ],
    "boundaries": [ { "model": "wall", "shape": "tank", "min": [0.0, 0.0, 0.0], "max": [0.08, 0.08, 0.12] } ],
    "hooks": [ { "model": "artificial_viscosity", "alpha": 0.1 } ],
    "output": { "formats": ["csv"] }
  })");
}

// Periodic in x: a 5 cm long (10 dl, dl = 5 mm; the shortest period the grid allows is 3 cells
// of r_e = 1.55 cm), 3 cm deep water layer between a bottom and a top wall box (free-slip),
// flowing at U = 0.5 m/s. 0.15 s moves every particle 7.5 cm, 1.5 periods, so every particle
// crosses x = L at least once and is wrapped. 60 water and 80 wall particles: each particle is
// within r_e of a wall, so the walls' ends at x = 0 and x = L (where the periodic images meet)
// are seen by every particle near the seam.
Json periodic_layer() {
  return Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.005,
    "domain": { "min": [0.0, -0.03], "max": [0.05, 0.06] },
    "time": { "t_end": 0.15 },
    "phases": [ { "name": "water", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 0.001 } } ],
    "bodies": [ { "phase": "water", "shape": "box", "min": [0.0, 0.0], "max": [0.05, 0.03], "velocity": [0.5, 0.0] } ],
    "boundaries": [
      { "model": "periodic", "axis": "x" },
      { "model": "wall", "shape": "box", "min": [0.0, -0.02], "max": [0.05, 0.0], "slip": "free_slip" },
      { "model": "wall", "shape": "box", "min": [0.0, 0.03], "max": [0.05, 0.05], "slip": "free_slip" }
    ],
    "output": { "formats": ["csv"] }
  })");
}
constexpr int layer_columns = 10, layer_rows = 6;
constexpr Real layer_L = 0.05, layer_depth = 0.03, layer_U = 0.5;
}  // namespace

TEST_CASE("physics: 3-D hydrostatic tank runs 200 steps with finite fields inside the tank") {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  const Builtins b;
  auto sim = make_simulation<3>(tank3d(), b, "tank3d.json");
  REQUIRE(sim->generation().phase_particles == 512);
  MESSAGE("3-D tank: " << sim->generation().phase_particles << " water + " << sim->generation().wall_particles
                       << " wall particles; n0 = " << sim->context().n0);
  const Stopwatch sw;
  for (int k = 0; k < 200; ++k) {
    sim->step(inf);
    const auto fault = sim->check_guards();
    REQUIRE_MESSAGE(!fault.has_value(), (fault ? fault->cause + " " + fault->detail : std::string()));
  }
  const PhaseState<3> s = phase_state(*sim);
  REQUIRE(s.id.size() == 512);
  Real bottom_p = 0, max_dn = 0;
  int bottom = 0;
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    CHECK(s.x[k].allFinite());
    CHECK(s.u[k].allFinite());
    CHECK(std::isfinite(s.p[k]));
    CHECK(std::isfinite(s.n[k]));
    // Inside the tank interior [0, 0.08]^2 x [0, 0.12) (the water is 8 cm deep; nothing may
    // splash 4 cm above it in a column at rest).
    for (int a = 0; a < 2; ++a) {
      CHECK(s.x[k][a] >= 0.0);
      CHECK(s.x[k][a] <= 0.08);
    }
    CHECK(s.x[k][2] >= 0.0);
    CHECK(s.x[k][2] < 0.12);
    max_dn = std::max(max_dn, std::abs(s.n[k] / sim->context().n0 - 1));
    if (s.x[k][2] < 0.01) {
      bottom_p += s.p[k];
      ++bottom;
    }
  }
  bottom_p /= bottom;
  // The bottom layer's hydrostatic pressure rho g (H - dl/2) = 736 Pa. After five transits the
  // column still rings (artificial viscosity 0.1 damps it over ~0.5 s, see the 2-D column), and
  // an impulsively loaded elastic column overshoots to at most twice the static load: require
  // the mean bottom pressure to lie in (0, 2 rho g H) = (0, 1570 Pa).
  MESSAGE("3-D tank after 200 steps (t = " << sim->time() << " s, " << sw.seconds() << " s wall): mean bottom pressure "
                                           << bottom_p << " Pa (static 736 Pa), max |n/n0 - 1| = " << max_dn);
  CHECK(bottom_p > 0);
  CHECK(bottom_p < 2 * 1000 * 9.81 * 0.08);
  CHECK(sim->diagnostics().count_per_phase[0] == 512);
}

TEST_CASE("physics: periodic layer between two wall boxes wraps positions and keeps its particles") {
  const ThreadCount one_thread(1);  // 140 particles: threads are overhead only
  const Builtins b;
  auto sim = make_simulation<2>(periodic_layer(), b, "periodic_layer.json");
  const std::size_t n_phase = sim->generation().phase_particles;
  REQUIRE(n_phase == layer_columns * layer_rows);
  const Real L = layer_L, t_end = 0.15;
  // Translation invariance: at t = 0 every particle of a row has the same number density,
  // including the first and last columns whose neighbours lie across x = 0 / x = L (minimum
  // image). Without the periodic search the end columns would miss 3 columns of neighbours
  // (n lower by ~20 %).
  {
    const PhaseState<2> s = phase_state(*sim);
    for (std::size_t k = 0; k < s.id.size(); ++k) {
      const std::size_t row_middle = k - k % layer_columns + layer_columns / 2;  // ids run along x first
      CHECK(s.n[k] == rel(s.n[row_middle], 1e-12));  // same sums in another order: round-off
    }
  }
  // Unwrapped travel of each particle, summed from the per-step minimum-image moves.
  PhaseState<2> prev = phase_state(*sim);
  std::vector<Real> travelled(n_phase, 0.0);
  Index wraps = 0;
  const Stopwatch sw;
  while (sim->time() < t_end) {
    sim->step(t_end - sim->time());
    const PhaseState<2> s = phase_state(*sim);
    REQUIRE(s.id.size() == n_phase);
    REQUIRE(sim->diagnostics().count_per_phase[0] == n_phase);
    for (std::size_t k = 0; k < n_phase; ++k) {
      // Wrapped into [0, L) along x; between the walls along y.
      REQUIRE(s.x[k][0] >= 0.0);
      REQUIRE(s.x[k][0] < L);
      REQUIRE(s.x[k][1] >= 0.0);
      REQUIRE(s.x[k][1] <= layer_depth);
      Real dx = s.x[k][0] - prev.x[k][0];
      if (dx < -L / 2) {
        dx += L;
        ++wraps;
      }
      if (dx > L / 2) {
        dx -= L;
        ++wraps;
      }
      travelled[k] += dx;
    }
    prev = s;
  }
  CHECK_FALSE(sim->check_guards().has_value());
  Real mean = 0, lo = inf, hi = -inf;
  for (Real d : travelled) {
    mean += d;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  mean /= static_cast<Real>(n_phase);
  MESSAGE("periodic layer: " << sim->steps() << " steps in " << sw.seconds() << " s; " << wraps
                             << " wraps; travel min/mean/max = " << lo << " / " << mean << " / " << hi
                             << " m (U t = " << layer_U * sim->time() << " m)");
  // Every particle crossed the seam at least once (it travelled more than L), and the wraps
  // were counted: at least one per particle.
  CHECK(lo > L);
  CHECK(wraps >= static_cast<Index>(n_phase));
  // The layer is carried along: the mean travel is U t within 2 %. Measured: -0.1 % (the
  // particle walls are not perfectly smooth: the flow lattice sliding over the ghost lattice
  // feels a small drag).
  CHECK(mean == rel(layer_U * sim->time(), 0.02));
}

// A wall box that spans a periodic axis has no faces where its periodic images join (x = 0 and
// x = L): its ghosts' normals are (0, +-1), so a free-slip wall copies the flow's tangential
// velocity, and a particle found inside the box is put back on the real face, never through the
// seam. (Before SceneContext<D>::periodic existed, 20 of the 60 ghosts within r_e of the flow had
// normals like (-1, 0) and constrain() could leave a particle inside the wall.)
TEST_CASE("physics: wall boxes spanning a periodic axis have no faces at the seam") {
  const ThreadCount one_thread(1);
  const Builtins b;
  SUBCASE("free-slip ghosts copy the tangential flow velocity") {
    auto sim = make_simulation<2>(periodic_layer(), b, "periodic_layer.json");
    // One tiny step: the ghosts take the Shepard average of the flow velocity, (U, 0) everywhere
    // (the flow is uniform along x; gravity has changed v by g dt = 1e-4 m/s at most, and the
    // free-slip projection removes v).
    sim->step(1e-5);
    const auto& ps = sim->particles();
    const auto& normal = ps.field<Vec<2>>("wall_normal");
    const Real re = sim->kernel().re;
    int checked = 0;
    for (std::size_t i = 0; i < ps.size(); ++i) {
      if (!ps.is_wall(i)) continue;
      // Only ghosts with a flow particle within r_e take the flow's velocity (the others keep the
      // wall velocity 0 and are nobody's neighbour). Distances by the minimum image along x.
      bool seen = false;
      for (std::size_t j = 0; j < ps.size() && !seen; ++j)
        if (!ps.is_wall(j) && sim->grid().displacement(ps.position()[i], ps.position()[j]).norm() < re) seen = true;
      if (!seen) continue;
      ++checked;
      const Vec<2>& x = ps.position()[i];
      CAPTURE(x[0]);
      CAPTURE(x[1]);
      // The wall normal is +-y (its sign does not matter: the ghost velocity uses n n^T only; the
      // box's far face, 4 dl below, gives some deep ghosts -y, which is harmless).
      CHECK(normal[i][0] == 0.0);
      CHECK(std::abs(normal[i][1]) == 1.0);
      // Free slip: the tangential (x) velocity is the flow's, the normal velocity is zero.
      CHECK(std::abs(ps.velocity()[i][0] - layer_U) < 1e-9);  // the flow is uniform to round-off in x
      CHECK(std::abs(ps.velocity()[i][1]) < 1e-9);
    }
    CHECK(checked == 2 * 3 * layer_columns);  // 3 ghost rows of each box lie within r_e = 3.1 dl of the flow
  }
  SUBCASE("a particle inside the bottom box near the seam is pushed out through the top face") {
    auto sim = make_simulation<2>(periodic_layer(), b, "periodic_layer.json");
    // Put the first particle of the bottom row 4 mm deep into the bottom box, 0.4 mm from the
    // seam x = 0, at rest, and step by 1 microsecond (it moves by < 1e-9 m before the push-back).
    const Index i = index_of_id(*sim, 0);
    REQUIRE(i >= 0);
    const auto ui = static_cast<std::size_t>(i);
    sim->particles().position()[ui] = Vec<2>(0.0004, -0.004);
    sim->particles().velocity()[ui] = Vec<2>::Zero();
    sim->step(1e-6);
    const Index j = index_of_id(*sim, 0);
    const Vec<2> x = sim->particles().position()[static_cast<std::size_t>(j)];
    CAPTURE(x[0]);
    CAPTURE(x[1]);
    CHECK(x[1] >= 0.0);                     // back on (or above) the wall surface y = 0
    CHECK(std::abs(x[0] - 0.0004) < 1e-6);  // not moved along the periodic axis
  }
}
