// A granular layer on an inclined Coulomb wall (stepping/wall_friction.hpp): an infinite layer
// (periodic along the slope) of depth H on a floor with friction coefficient mu_w, under gravity
// tilted by theta. The floor must carry tau = rho g sin(theta) H to hold the layer, and a Coulomb
// floor carries at most mu_w p'_floor = mu_w rho g cos(theta) H. So
//   tan(theta) < mu_w:  the layer stays (as it does on a no-slip floor with no limit);
//   tan(theta) > mu_w:  it slides, and its mean velocity grows at a = g (sin(theta) - mu_w cos(theta)),
// whatever its inner deformation (the free top carries no stress). The material's own friction
// angle (40 deg) is above theta, so the layer does not yield inside: it can only move by sliding.
// Tolerance: 10 % on a. The limit acts on the particles within r_e of the floor, whose p' is below
// the floor's by up to rho g cos(theta) r_e (r_e = 2.1 dl, H = 20 dl): that alone lowers the
// friction by up to 10 %, and so raises a by up to 0.1 mu_w g cos(theta) / a = 12 % at theta = 20 deg.
#include "support/physics_support.hpp"
#include "wcmps/base/errors.hpp"

#include <algorithm>
#include <numbers>
#include <optional>

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

constexpr Real g0 = 9.81;
constexpr Real depth = 0.02;  // H

Json incline_scene(Real theta_deg, std::optional<Real> friction) {
  const Real th = theta_deg * std::numbers::pi / 180;
  Json s = Json::parse(R"({
    "dimension": 2,
    "particle_spacing": 0.001,
    "domain": { "min": [0.0, -0.004], "max": [0.02, 0.04] },
    "time": { "t_end": 0.1, "cfl": 0.2 },
    "phases": [ {
      "name": "beads", "kind": "granular", "grain_density": 2500.0, "phi0": 0.63,
      "rheology": { "model": "herschel_bulkley", "eta_0": 1.5, "beta": 0.4, "regularisation": "exponential",
                    "m": 50.0, "eta_max": 10000.0, "friction_angle_deg": 40.0, "friction_law": "sin", "cohesion": 0.0 }
    } ],
    "bodies": [ { "phase": "beads", "shape": "box", "min": [0.0, 0.0], "max": [0.02, 0.02] } ],
    "boundaries": [
      { "model": "periodic", "axis": "x" },
      { "model": "wall", "shape": "box", "min": [0.0, -0.004], "max": [0.02, 0.0] }
    ],
    "effective_pressure": { "model": "smoothed_dynamic" },
    "numerics": { "re_over_spacing": 2.1, "viscous_integration": "implicit", "viscous_operator": "harmonic_mean",
                  "eos": { "sound_speed": 10.0 } },
    "output": { "formats": [] }
  })");
  s["gravity"] = {g0 * std::sin(th), -g0 * std::cos(th)};
  if (friction) s["boundaries"][1]["friction"] = *friction;
  return s;
}

// Mean down-slope velocity of the layer after each step: (t, u) pairs.
std::vector<std::pair<Real, Real>> mean_velocity(Real theta_deg, std::optional<Real> friction) {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  auto sim = make_simulation<2>(incline_scene(theta_deg, friction), b, "coulomb_wall.json");
  std::vector<std::pair<Real, Real>> out;
  run_to_end(*sim, [&](const Simulation<2>& s) {
    const ParticleSet<2>& ps = s.particles();
    Real sum = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!ps.is_wall(i)) sum += ps.velocity()[i][0], ++n;
    out.emplace_back(s.time(), sum / static_cast<Real>(n));
  });
  return out;
}

// Least-squares slope of u(t) over t >= t_from.
Real slope(const std::vector<std::pair<Real, Real>>& tu, Real t_from) {
  Real st = 0, su = 0, stt = 0, stu = 0, n = 0;
  for (const auto& [t, u] : tu) {
    if (t < t_from) continue;
    st += t, su += u, stt += t * t, stu += t * u, n += 1;
  }
  return (n * stu - st * su) / (n * stt - st * st);
}

}  // namespace

TEST_CASE(
    "physics: a layer slides on a Coulomb floor at a = g (sin(theta) - mu_w cos(theta)), and stays below the limit") {
  const Real theta = 20, mu_w = 0.2;
  const Real th = theta * std::numbers::pi / 180;
  const Real exact = g0 * (std::sin(th) - mu_w * std::cos(th));  // 1.51 m/s^2
  const auto sliding = mean_velocity(theta, mu_w);
  const Real a = slope(sliding, 0.03);
  const Real u_end = sliding.back().second;
  MESSAGE("theta 20 deg, mu_w 0.2: a = " << a << " m/s^2 against " << exact << "; mean velocity at t = 0.1 s " << u_end
                                         << " m/s");
  CHECK(a == rel(exact, 0.10));

  // Below the limit (tan 20 deg = 0.36 < mu_w = 0.5), and on a no-slip floor with no limit, the
  // layer stays: its mean velocity at t = 0.1 s is under 2 % of the sliding layer's.
  const auto held = mean_velocity(theta, 0.5);
  const auto no_limit = mean_velocity(theta, std::nullopt);
  MESSAGE("mean velocity at t = 0.1 s: mu_w 0.5 " << held.back().second << " m/s, no limit " << no_limit.back().second
                                                  << " m/s");
  CHECK(std::abs(held.back().second) < 0.02 * u_end);
  CHECK(std::abs(no_limit.back().second) < 0.02 * u_end);
}

TEST_CASE("scene: a wall's friction needs a no-slip wall, operator II and an effective-pressure model") {
  Builtins b;
  Json free_slip = incline_scene(20, 0.2);
  free_slip["boundaries"][1]["slip"] = "free_slip";
  CHECK_THROWS_WITH_AS(make_simulation<2>(free_slip, b), doctest::Contains("friction"), InputError);
  Json op = incline_scene(20, 0.2);
  op["numerics"]["viscous_operator"] = "stress_divergence";
  op["numerics"]["viscous_integration"] = "explicit";
  CHECK_THROWS_WITH_AS(make_simulation<2>(op, b), doctest::Contains("harmonic_mean"), InputError);
  Json water = incline_scene(20, 0.2);
  water["phases"][0] = Json::parse(
      R"({ "name": "beads", "density": 1000.0, "rheology": { "model": "newtonian", "viscosity": 0.001 } })");
  water.erase("effective_pressure");
  CHECK_THROWS_WITH_AS(make_simulation<2>(water, b), doctest::Contains("effective_pressure"), InputError);
  Json negative = incline_scene(20, -0.1);
  CHECK_THROWS_WITH_AS(make_simulation<2>(negative, b), doctest::Contains("friction"), InputError);
  Json face = incline_scene(20, 0.2);
  face["boundaries"][1]["friction_faces"] = {"+w"};
  CHECK_THROWS_WITH_AS(make_simulation<2>(face, b), doctest::Contains("friction_faces[0]"), InputError);
  Json faces_alone = incline_scene(20, std::nullopt);
  faces_alone["boundaries"][1]["friction_faces"] = {"+y"};
  CHECK_THROWS_WITH_AS(make_simulation<2>(faces_alone, b), doctest::Contains("without friction"), InputError);
}

TEST_CASE("scene: friction_faces picks the ghosts by the direction of their wall normal") {
  Builtins b;
  // The floor block is 4 rows thick: its upper two rows, which the layer sees, have normal +y (out
  // of the block, into the flow), its lower two -y.
  Json up = incline_scene(20, 0.2);
  up["boundaries"][1]["friction_faces"] = {"+y"};
  const auto sim = make_simulation<2>(up, b);
  const ParticleSet<2>& ps = sim->particles();
  const auto& mu = ps.field<Real>("wall_friction");
  const auto& normal = ps.field<Vec<2>>("wall_normal");
  int limited = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (!ps.is_wall(i)) {
      CHECK(std::isinf(mu[i]));
      continue;
    }
    const bool upward = normal[i][1] > 0;
    CHECK(upward == (mu[i] == doctest::Approx(0.2)));
    limited += upward ? 1 : 0;
  }
  CHECK(limited == 40);  // two rows of 20
  // Only "+x": no ghost of this floor is on such a face, so no ghost's coupling is ever scaled.
  Json side = incline_scene(20, 0.2);
  side["boundaries"][1]["friction_faces"] = {"+x", "-x"};
  const auto plain = make_simulation<2>(side, b);
  const auto& scaled = plain->particles().field<std::uint8_t>("wall_coupling_scaled");
  CHECK(std::count(scaled.begin(), scaled.end(), 1) == 0);
}
