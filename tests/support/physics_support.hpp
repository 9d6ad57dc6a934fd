#pragma once
// Helpers of the physics acceptance tests: the built-in plugins in a registry, the shipped scenes
// (configs/*.json, read at run time so the tests follow the current configs), a Simulation built
// from a raw JSON scene, and per-particle views by particle id (particles are reordered by cell
// every sort_interval steps, so index i is not a stable name for a particle; the id is).
#include <doctest/doctest.h>

#include <omp.h>
#include "support/thread_count.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/json_text.hpp"
#include "wcmps/scene/scene.hpp"
#include "wcmps/scene/scene_override.hpp"
#include "wcmps/simulation/simulation.hpp"

namespace wcmps::physics_test {

/// A registry holding the built-in models (newtonian, wall, periodic, ...).
struct Builtins {
  Registry registry;
  PluginLoader loader{registry};
  Builtins() { loader.load_directory(WCMPS_PLUGIN_DIR); }
};

/// A shipped scene, configs/<name>, as raw JSON.
inline Json config(const std::string& name) {
  return read_json_file(std::filesystem::path(WCMPS_SOURCE_DIR) / "configs" / name);
}

/// Applies `--set`-style overrides (PATH=VALUE) in order.
inline Json with_overrides(Json scene, const std::vector<std::string>& sets) {
  for (const auto& s : sets) apply_override(scene, s);
  return scene;
}

/// A simulation of the raw scene (validated against the built-in models).
template <int D>
std::unique_ptr<Simulation<D>> make_simulation(const Json& raw, const Builtins& b,
                                               const std::string& name = "physics_test.json") {
  const Scene scene =
      validate_scene(raw, std::filesystem::path(WCMPS_SOURCE_DIR) / "tests" / "data" / "physics" / name, b.registry);
  return std::make_unique<Simulation<D>>(scene, b.registry);
}

/// Steps the simulation to its t_end. After every step: no run-time fault, a converged implicit
/// solve, then after_step(sim).
template <int D, class F>
void run_to_end(Simulation<D>& sim, F&& after_step) {
  const Real t_end = sim.scene().time.t_end;
  while (sim.time() < t_end - 1e-12) {
    sim.step(t_end - sim.time());
    const auto fault = sim.check_guards();
    REQUIRE_MESSAGE(!fault.has_value(), (fault ? fault->cause + ": " + fault->detail : ""));
    REQUIRE(sim.last_solve().converged);
    after_step(sim);
  }
}

/// The state of the phase particles, keyed (sorted) by particle id.
template <int D>
struct PhaseState {
  std::vector<Index> id;
  std::vector<Vec<D>> x, u;
  std::vector<Real> p, n, rho;
};

template <int D>
PhaseState<D> phase_state(const Simulation<D>& sim) {
  const ParticleSet<D>& ps = sim.particles();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i)) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps.id()[a] < ps.id()[b]; });
  PhaseState<D> s;
  for (std::size_t i : order) {
    s.id.push_back(ps.id()[i]);
    s.x.push_back(ps.position()[i]);
    s.u.push_back(ps.velocity()[i]);
    s.p.push_back(ps.pressure()[i]);
    s.n.push_back(ps.number_density()[i]);
    s.rho.push_back(ps.density()[i]);
  }
  return s;
}

/// The index (in the current order) of the phase particle with this id; -1 if there is none.
template <int D>
Index index_of_id(const Simulation<D>& sim, Index id) {
  const ParticleSet<D>& ps = sim.particles();
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (ps.id()[i] == id) return static_cast<Index>(i);
  return -1;
}

/// doctest::Approx(v).epsilon(e) is NOT relative for small values: it accepts
/// |x - v| < e (1 + max(|x|, |v|)), an absolute e near zero. rel(v, e) is the purely relative
/// |x - v| < e max(|x|, |v|) (v must not be 0).
inline doctest::Approx rel(double value, double eps) { return doctest::Approx(value).epsilon(eps).scale(0); }

/// Sets the OpenMP thread count for the guard's lifetime and restores it after.
/// The physics tests run on one thread, except the determinism test, which compares 1 and 2
/// threads and requires bitwise-identical results: that test is what makes a 1-thread run
/// representative of any thread count, so the others lose no coverage. One thread is chosen
/// for robustness of the run time: on a shared machine whose cores are busy, a second OpenMP
/// thread that is descheduled stalls every parallel region of every step. Measured here on two
/// cores under load: the 3200-particle dam-break mass test took 0.8 s on one thread, 0.5 s on
/// two when the cores were free and 13.5 s on two when they were not (free fall, 1 particle:
/// 0.5 s on one thread, 7.5 s on two).
using wcmps::testing::ThreadCount;

/// Wall-clock seconds since construction (for the run-time figures the tests report).
struct Stopwatch {
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); }
};

}  // namespace wcmps::physics_test
