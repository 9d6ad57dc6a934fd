// The thread count of `wcmps run` (docs/benchmarks.md, "A loaded machine"): the log and
// resolved_scene.json say which OpenMP wait policy applied (the driver's short spin unless the
// user set one) and how many steps ran at each thread count; --fixed-threads keeps the count;
// the results do not depend on the count: the thread count changed at every step (as the thread
// governor may change it) gives the bits of one thread throughout, on an explicit Newtonian, an
// implicit granular (a CG over several blocks) and a two-phase scene.
#include <doctest/doctest.h>
#include <omp.h>
#include <nlohmann/json.hpp>

#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverOptions;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;

namespace {

std::vector<std::string> run_args(const fs::path& out, const std::string& threads) {
  return {"run",
          test_scene("tiny_collapse.json").string(),
          "-o",
          out.string(),
          "--quiet",
          "--threads",
          threads,
          "--max-steps",
          "40",
          "--set",
          "output.interval=1e-3",
          "--set",
          "output.formats=[\"csv\"]"};
}

DriverOptions clean_environment() {
  DriverOptions o;
  o.env = {{"OMP_WAIT_POLICY", std::nullopt}, {"GOMP_SPINCOUNT", std::nullopt}, {"WCMPS_SPIN_COUNT_SET", std::nullopt}};
  return o;
}

}  // namespace

TEST_CASE("threads: the driver's short spin unless the user set a wait policy, recorded in the log and the scene") {
  const OutputTestFolder tmp("threads_policy");
  {
    const auto r = run_driver(run_args(tmp / "default", "2"), clean_environment());
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    const auto resolved = nlohmann::json::parse(slurp(tmp / "default" / "resolved_scene.json"));
    CHECK(resolved["run"]["openmp_wait"] == "GOMP_SPINCOUNT=3000 (wcmps's default)");
    CHECK(resolved["run"]["threads_adapt"] == true);
    const std::string log = slurp(tmp / "default" / "log.txt");
    WCMPS_CHECK_CONTAINS(log, "GOMP_SPINCOUNT=3000 (wcmps's default)");
    WCMPS_CHECK_CONTAINS(log, "threads: 2 threads for");
  }
  {
    DriverOptions o = clean_environment();
    o.env[0].second = "passive";
    const auto r = run_driver(run_args(tmp / "user", "2"), o);
    REQUIRE(r.exit_code == 0);
    const auto resolved = nlohmann::json::parse(slurp(tmp / "user" / "resolved_scene.json"));
    CHECK(resolved["run"]["openmp_wait"] == "OMP_WAIT_POLICY=passive (from the environment)");
  }
  {
    std::vector<std::string> args = run_args(tmp / "fixed", "2");
    args.push_back("--fixed-threads");
    const auto r = run_driver(args, clean_environment());
    REQUIRE(r.exit_code == 0);
    const auto resolved = nlohmann::json::parse(slurp(tmp / "fixed" / "resolved_scene.json"));
    CHECK(resolved["run"]["threads_adapt"] == false);
    WCMPS_CHECK_CONTAINS(slurp(tmp / "fixed" / "log.txt"), "threads: 2 (fixed)");
  }
}

namespace {

struct State {
  std::vector<wcmps::Vec<2>> x, u;
  std::vector<wcmps::Real> p;
  wcmps::Real kinetic_energy = 0, potential_energy = 0, time = 0;
};

// `steps` steps of `config` with `overrides`, the thread count at step k threads_at(k).
template <class F>
State run_steps(const std::string& config, const std::vector<std::string>& overrides, int steps, F threads_at) {
  const wcmps::testing::ScopedEnv env("WCMPS_PLUGIN_PATH", std::nullopt);
  wcmps::Registry registry;
  wcmps::PluginLoader loader{registry};
  const wcmps::Scene scene =
      wcmps::load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs" / config, overrides, registry, loader);
  wcmps::Simulation<2> sim(scene, registry);
  const int saved = omp_get_max_threads();
  for (int k = 0; k < steps; ++k) {
    omp_set_num_threads(threads_at(k));
    sim.step(1.0);
  }
  omp_set_num_threads(saved);
  State s;
  s.x = sim.particles().position();
  s.u = sim.particles().velocity();
  s.p = sim.particles().pressure();
  const auto d = sim.diagnostics();
  s.kinetic_energy = d.kinetic_energy;
  s.potential_energy = d.potential_energy;
  s.time = sim.time();
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("threads: the thread count changed at every step gives the bits of one thread") {
  struct Case {
    std::string config;
    std::vector<std::string> overrides;
    int steps;
  };
  const std::vector<Case> cases{
      {"dam_break.json", {}, 40},
      {"dry_collapse_d1.json", {"particle_spacing=0.001725"}, 25},  // implicit: about 2000 rows
      {"dry_collapse_d1.json", {}, 10},                             // 4717 rows: two CG blocks
      {"submerged_collapse_s1.json", {"particle_spacing=0.004"}, 15},
  };
  for (const auto& c : cases) {
    CAPTURE(c.config);
    CAPTURE(c.overrides.empty() ? std::string("as shipped") : c.overrides[0]);
    const State one = run_steps(c.config, c.overrides, c.steps, [](int) { return 1; });
    const State changing = run_steps(c.config, c.overrides, c.steps, [](int k) { return 1 + (k % 3); });
    REQUIRE(one.time > 0);
    CHECK(one.time == changing.time);
    CHECK(same_bits(one.x, changing.x));
    CHECK(same_bits(one.u, changing.u));
    CHECK(same_bits(one.p, changing.p));
    CHECK(one.kinetic_energy == changing.kinetic_energy);
    CHECK(one.potential_energy == changing.potential_energy);
    CHECK(one.kinetic_energy > 0);
  }
}
