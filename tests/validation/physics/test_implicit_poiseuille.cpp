// Implicit viscosity on Newtonian plane Poiseuille flow (configs/poiseuille_newtonian.json):
// with a viscosity that puts the explicit limit ~160 times below the acoustic one, the implicit
// scheme steps at the acoustic limit, stays stable and reaches u(y) = f (h^2 - y^2) / (2 eta);
// at a lower viscosity, implicit and explicit agree, closer as dt shrinks.
#include "wcmps/base/errors.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <map>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

Scene poiseuille(Registry& registry, PluginLoader& loader, std::vector<std::string> overrides) {
  return load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs/poiseuille_newtonian.json", overrides, registry, loader);
}

// Runs to t_end; returns vx by particle id.
std::map<Index, Real> run_to_end(Simulation<2>& sim) {
  const Real t_end = sim.scene().time.t_end;
  while (sim.time() < t_end - 1e-12) {
    sim.step(t_end - sim.time());
    REQUIRE_FALSE(sim.check_guards().has_value());
    if (sim.implicit_viscosity()) REQUIRE(sim.last_solve().converged);
  }
  std::map<Index, Real> vx;
  const auto& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i)) vx[ps.id()[i]] = ps.velocity()[i][0];
  return vx;
}

}  // namespace

TEST_CASE("implicit viscosity: high-viscosity Poiseuille reaches the analytic profile at 100x the explicit limit") {
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = poiseuille(registry, loader, {});
  Simulation<2> sim(scene, registry);
  CHECK(sim.implicit_viscosity());  // "auto" chose implicit
  CHECK(sim.scene().resolved["numerics"]["viscous_integration_used"] == "implicit");
  run_to_end(sim);
  const Real rho = 1, eta = 10, f = 80, h = 0.5, dl = scene.spacing, cfl = scene.time.cfl;
  const Real explicit_limit = cfl * rho * dl * dl / (2 * 2 * eta);
  CHECK(sim.last_time_step().limiter != "viscous");
  CHECK(sim.steps() < 300);
  // Every step but the last (cut to t_end) at least 100 times the explicit limit.
  CHECK(scene.time.t_end / static_cast<Real>(sim.steps() - 1) >= 100 * explicit_limit);
  const Real u0 = f * h * h / (2 * eta);
  Real sq = 0, vmax = 0;
  std::size_t n = 0;
  const auto& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.is_wall(i)) continue;
    const Real y = ps.position()[i][1];
    const Real exact = f * (h * h - y * y) / (2 * eta);
    sq += std::pow((ps.velocity()[i][0] - exact) / u0, 2);
    vmax = std::max(vmax, std::abs(ps.velocity()[i][1]));
    ++n;
  }
  const Real rmse = std::sqrt(sq / static_cast<Real>(n));
  MESSAGE("RMSE of u/u0 = " << rmse << " after " << sim.steps() << " steps; max |v| / u0 = " << vmax / u0);
  // Measured 0.0042 (20 particles across the half-width; the wall layer dominates). The start
  // from rest has decayed to exp(-pi^2 nu t / (4 h^2)) < 1e-4 by t = 0.1.
  CHECK(rmse < 0.01);
  CHECK(vmax < 0.01 * u0);  // no cross-flow: stable
}

TEST_CASE("implicit viscosity: agrees with explicit on Poiseuille start-up, closer as dt shrinks") {
  // eta = 0.5, f = 4 (u0 = 1 at steady state): at t = 0.05 the flow is still accelerating, so
  // the time-integration error shows. Explicit runs at its own viscous limit (6.25e-5 s).
  const std::vector<std::string> common{"phases[0].rheology.viscosity=0.5", "gravity=[4,0]", "time.t_end=0.05"};
  Registry registry;
  PluginLoader loader(registry);
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> o = common;
    o.insert(o.end(), extra.begin(), extra.end());
    return poiseuille(registry, loader, o);
  };
  Simulation<2> ex(with({"numerics.viscous_integration=explicit"}), registry);
  CHECK_FALSE(ex.implicit_viscosity());
  const auto u_ex = run_to_end(ex);
  Real umax = 0;
  for (const auto& [id, v] : u_ex) umax = std::max(umax, std::abs(v));
  std::vector<Real> diffs;
  for (const char* dt : {"time.dt_max=0.0005", "time.dt_max=0.00025", "time.dt_max=0.000125"}) {
    Simulation<2> im(with({"numerics.viscous_integration=implicit", dt}), registry);
    const auto u_im = run_to_end(im);
    Real sq = 0;
    for (const auto& [id, v] : u_ex) sq += std::pow(u_im.at(id) - v, 2);
    diffs.push_back(std::sqrt(sq / static_cast<Real>(u_ex.size())) / umax);
    MESSAGE(std::string(dt) << ": RMS difference / max u = " << diffs.back());
  }
  // Measured 8.0e-4, 5.3e-4, 3.3e-4: first order in dt, approaching the explicit run's own error.
  CHECK(diffs[0] < 2e-3);
  CHECK(diffs[1] < 0.75 * diffs[0]);
  CHECK(diffs[2] < 0.8 * diffs[1]);
}

TEST_CASE("implicit viscosity: refused for operators I and III with a clear message") {
  Registry registry;
  PluginLoader loader(registry);
  for (const char* op : {"target_viscosity", "stress_divergence"}) {
    try {
      poiseuille(registry, loader,
                 {"numerics.viscous_integration=implicit", std::string("numerics.viscous_operator=") + op});
      FAIL("expected InputError");
    } catch (const InputError& e) {
      const std::string msg = e.what();
      CHECK(msg.find("numerics.viscous_integration") != std::string::npos);
      CHECK(msg.find("harmonic_mean") != std::string::npos);
      CHECK(msg.find(op) != std::string::npos);
    }
  }
  // "auto" falls back to explicit for them.
  Simulation<2> sim(poiseuille(registry, loader, {"numerics.viscous_operator=stress_divergence"}), registry);
  CHECK_FALSE(sim.implicit_viscosity());
}

TEST_CASE("implicit viscosity: a solve that cannot converge is reported, never accepted") {
  Registry registry;
  PluginLoader loader(registry);
  Simulation<2> sim(
      poiseuille(registry, loader, {"numerics.implicit.max_iterations=1", "numerics.implicit.tolerance=1e-14"}),
      registry);
  sim.step(1.0);
  CHECK_FALSE(sim.last_solve().converged);
  CHECK(sim.last_solve().iterations == 1);
  CHECK(sim.last_solve().relative_residual > 1e-14);
}

TEST_CASE("implicit viscosity: agrees with explicit on the dam break, within 2 % of the viscous effect") {
  // Water (eta = 1e-3): both integrations step at the same acoustic limit, so they differ only by
  // how the (small) viscous term is integrated. Compared by particle id after t = 0.02 s (about
  // 700 steps), at the scene's CFL number and at half of it, against the viscous effect itself: the
  // explicit run with eta = 1e-9 Pa s. The solve is converged to 1e-11 of ||rhs||, so that its own
  // error (about the tolerance times |u| per step, rhs ~ rho u / dt) is not what is compared.
  // Measured (2026-12-17): the viscous effect 2.63e-4 of the largest speed, implicit - explicit
  // 1.75e-6 at CFL 0.2 and 2.34e-6 at 0.1, i.e. 0.7 % and 0.9 % of it. That difference does not
  // shrink with dt: this test used to assert that it did, and passed only because at the default
  // tolerance the CG error of the u^t start (1.06e-6 at CFL 0.1) happened to cancel part of it;
  // docs/benchmarks.md, "The implicit solve's warm start". What makes up the 0.7 % is not known.
  Registry registry;
  PluginLoader loader(registry);
  auto velocities = [&](const char* cfl, const char* integration, const char* viscosity) {
    const Scene scene = load_scene(
        fs::path(WCMPS_SOURCE_DIR) / "configs/dam_break.json",
        {"particle_spacing=0.005", "time.t_end=0.02", cfl, "numerics.implicit.tolerance=1e-11", integration, viscosity},
        registry, loader);
    Simulation<2> sim(scene, registry);
    while (sim.time() < 0.02 - 1e-12) {
      sim.step(0.02 - sim.time());
      REQUIRE_FALSE(sim.check_guards().has_value());
    }
    std::map<Index, Vec<2>> u;
    const auto& ps = sim.particles();
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (!ps.is_wall(i)) u[ps.id()[i]] = ps.velocity()[i];
    return u;
  };
  auto difference = [](const std::map<Index, Vec<2>>& a, const std::map<Index, Vec<2>>& b) {
    Real worst = 0, umax = 0;
    for (const auto& [id, v] : a) {
      worst = std::max(worst, (b.at(id) - v).norm());
      umax = std::max(umax, v.norm());
    }
    return worst / umax;
  };
  const char* water = "phases[0].rheology.viscosity=0.001";
  for (const char* cfl : {"time.cfl=0.2", "time.cfl=0.1"}) {
    const auto explicit_u = velocities(cfl, "numerics.viscous_integration=explicit", water);
    const auto implicit_u = velocities(cfl, "numerics.viscous_integration=implicit", water);
    const auto inviscid_u =
        velocities(cfl, "numerics.viscous_integration=explicit", "phases[0].rheology.viscosity=1e-9");
    const Real diff = difference(explicit_u, implicit_u), effect = difference(explicit_u, inviscid_u);
    MESSAGE(std::string(cfl) << ": implicit - explicit " << diff << ", the viscous effect " << effect
                             << " (of the largest speed)");
    CHECK(effect > 1e-4);  // the comparison means something only if viscosity acts
    CHECK(diff < 0.02 * effect);
  }
}
