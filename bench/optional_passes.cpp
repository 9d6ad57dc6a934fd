// wcmps_optional_passes: what each optional pass of the step costs, and what a scene pays for it.
//
// A Newtonian scene runs no granular pass and no hook; a scene pays for the strain rate, the
// volume fraction, the effective pressure, a hook, the implicit predictor only when it asks for
// them. For a list of scenarios (a shipped scene with --set overrides) it runs warm-up steps,
// then times a fixed number of steps and prints, per scenario, the step's cost per
// particle-step and the share of every stage, optional pass (StepTimers' passes) and hook; then
// one row per optional pass: its cost per particle-step in the scenario that turns it on,
// against the Newtonian dam break's whole step. bench/granular_passes_compiled_out.sh compares
// the dam break with a core built without the granular passes. It asserts nothing (not a test).
// Usage: wcmps_optional_passes --help.
#include "wcmps/base/errors.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

struct Scenario {
  std::string label;
  std::string config;                  // under configs/
  std::vector<std::string> overrides;  // --set PATH=VALUE
  long steps;
  std::string pass;  // the optional pass it is there for ("" for the baseline)
};

std::vector<Scenario> scenarios(double scale) {
  auto n = [&](long s) { return std::max<long>(2, static_cast<long>(s * scale)); };
  const std::string av = R"(hooks=[{"model":"artificial_viscosity","alpha":0.1}])";
  const std::string dpc = R"(hooks=[{"model":"particle_collision","distance":1.0}])";
  return {
      {"dam break, Newtonian (as shipped)", "dam_break.json", {}, n(300), ""},
      {"dam break + output strain_rate",
       "dam_break.json",
       {R"(output.fields=["viscosity","strain_rate"])"},
       n(300),
       "strain_rate"},
      {"dam break + output volume_fraction",
       "dam_break.json",
       {R"(output.fields=["viscosity","volume_fraction"])"},
       n(300),
       "volume_fraction"},
      {"dam break + artificial_viscosity hook", "dam_break.json", {av}, n(300), "hook:artificial_viscosity"},
      {"dam break + particle_collision hook", "dam_break.json", {dpc}, n(300), "hook:particle_collision"},
      {"dam break, implicit viscosity",
       "dam_break.json",
       {"numerics.viscous_integration=implicit"},
       n(300),
       "stage:predictor"},
      {"D1 at 2 d_g (granular, dry)",
       "dry_collapse_d1.json",
       {"particle_spacing=0.0023"},
       n(150),
       "effective_pressure"},
      {"S1 at 4 d_g (granular, submerged)",
       "submerged_collapse_s1.json",
       {"particle_spacing=0.0032"},
       n(100),
       "volume_fraction"},
  };
}

struct Result {
  std::string label, pass;
  std::size_t particles = 0;
  long steps = 0;
  double step_s = 0;  // inside Simulation::step over the timed steps
  StepTimers timers;
  std::vector<std::string> plugins;
};

double per_particle_step_us(double seconds, const Result& r) {
  return r.steps > 0 && r.particles > 0 ? 1e6 * seconds / (static_cast<double>(r.steps) * r.particles) : 0;
}

Result run(const Scenario& s, const fs::path& configs, long warmup) {
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(configs / s.config, s.overrides, registry, loader);
  if (scene.dimension != 2) throw InputError(s.config + ": the benchmark's scenarios are 2-D");
  Simulation<2> sim(scene, registry);
  Result r{s.label, s.pass, sim.particles().size(), 0, 0, {}, {}};
  for (const auto& p : sim.plugins_used()) r.plugins.push_back(p.name);
  const Real t_end = scene.time.t_end;
  for (long k = 0; k < warmup && sim.time() < t_end; ++k) sim.step(t_end - sim.time());
  sim.timers().reset();
  const auto start = std::chrono::steady_clock::now();
  for (; r.steps < s.steps && sim.time() < t_end; ++r.steps) sim.step(t_end - sim.time());
  r.step_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.timers = sim.timers();
  return r;
}

// Seconds of a pass, a hook ("hook:NAME") or a stage ("stage:NAME") in a result.
double seconds_of(const Result& r, const std::string& what) {
  if (what.rfind("hook:", 0) == 0) {
    for (std::size_t k = 0; k < r.timers.hook_names().size(); ++k)
      if ("hook:" + r.timers.hook_names()[k] == what) return r.timers.hook_seconds(k);
    return 0;
  }
  if (what.rfind("stage:", 0) == 0) {
    for (int k = 0; k < static_cast<int>(Stage::count); ++k)
      if ("stage:" + std::string(stage_name(static_cast<Stage>(k))) == what)
        return r.timers.seconds(static_cast<Stage>(k));
    return 0;
  }
  for (int k = 0; k < static_cast<int>(Pass::count); ++k)
    if (pass_name(static_cast<Pass>(k)) == what) return r.timers.seconds(static_cast<Pass>(k));
  return 0;
}

void print(const std::vector<Result>& results, int threads) {
  fmt::print("\n### Cost per particle-step of each scenario ({} thread{}; µs, and share of the step)\n\n", threads,
             threads == 1 ? "" : "s");
  fmt::print("| scenario | particles | steps | step [µs] |");
  for (int k = 0; k < static_cast<int>(Stage::count); ++k) fmt::print(" {} |", stage_name(static_cast<Stage>(k)));
  fmt::print(" passes of the viscosity stage | hooks | plugins opened |\n|---|---:|---:|---:|");
  for (int k = 0; k < static_cast<int>(Stage::count); ++k) fmt::print("---:|");
  fmt::print("---|---|---|\n");
  for (const Result& r : results) {
    auto share = [&](double s) { return fmt::format("{:.1f}%", r.step_s > 0 ? 100 * s / r.step_s : 0.0); };
    fmt::print("| {} | {} | {} | {:.3f} |", r.label, r.particles, r.steps, per_particle_step_us(r.step_s, r));
    for (int k = 0; k < static_cast<int>(Stage::count); ++k)
      fmt::print(" {} |", share(r.timers.seconds(static_cast<Stage>(k))));
    std::vector<std::string> passes, hooks;
    for (int k = 0; k < static_cast<int>(Pass::count); ++k)
      if (const double s = r.timers.seconds(static_cast<Pass>(k)); s > 0)
        passes.push_back(fmt::format("{} {}", pass_name(static_cast<Pass>(k)), share(s)));
    for (std::size_t k = 0; k < r.timers.hook_names().size(); ++k)
      hooks.push_back(fmt::format("{} {}", r.timers.hook_names()[k], share(r.timers.hook_seconds(k))));
    fmt::print(" {} | {} | {} |\n", passes.empty() ? "-" : fmt::format("{}", fmt::join(passes, ", ")),
               hooks.empty() ? "-" : fmt::format("{}", fmt::join(hooks, ", ")), fmt::join(r.plugins, ", "));
  }
  const Result& base = results.front();
  const double base_us = per_particle_step_us(base.step_s, base);
  fmt::print(
      "\n### Each optional pass: its cost per particle-step where a scenario turns it on, against the "
      "Newtonian dam break's whole step ({:.3f} µs)\n\n",
      base_us);
  fmt::print("| optional pass | scenario | µs / particle-step | against the Newtonian step |\n|---|---|---:|---:|\n");
  std::map<std::string, bool> printed;
  for (const Result& r : results) {
    std::vector<std::string> all;
    for (int k = 0; k < static_cast<int>(Pass::count); ++k)
      if (static_cast<Pass>(k) != Pass::rheology && r.timers.seconds(static_cast<Pass>(k)) > 0)
        all.emplace_back(pass_name(static_cast<Pass>(k)));
    for (const auto& h : r.timers.hook_names()) all.push_back("hook:" + h);
    if (!r.pass.empty() && r.pass.rfind("stage:", 0) == 0) all.push_back(r.pass);
    for (const auto& what : all) {
      const std::string key = what + "|" + r.label;
      if (printed[key]) continue;
      printed[key] = true;
      const double us = per_particle_step_us(seconds_of(r, what), r);
      fmt::print("| {} | {} | {:.3f} | {:.1f}% |\n", what, r.label, us, base_us > 0 ? 100 * us / base_us : 0.0);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_logger_mt("wcmps_optional_passes"));
  spdlog::set_level(spdlog::level::warn);
  int threads = 1;
  long warmup = 5;
  double scale = 1;
  fs::path configs = fs::path(WCMPS_SOURCE_DIR) / "configs";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError(a + " needs a value");
      return argv[++i];
    };
    try {
      if (a == "--help" || a == "-h") {
        fmt::print(
            "usage: wcmps_optional_passes [--threads N (1)] [--warmup N (5)] [--scale S (1: the steps of each "
            "scenario times S)] [--configs DIR]\n");
        return 0;
      } else if (a == "--threads")
        threads = std::stoi(value());
      else if (a == "--warmup")
        warmup = std::stol(value());
      else if (a == "--scale")
        scale = std::stod(value());
      else if (a == "--configs")
        configs = value();
      else
        throw InputError("unknown option '" + a + "'");
    } catch (const std::logic_error&) {
      fmt::print(stderr, "wcmps_optional_passes: {}: expected a number\n", a);
      return 2;
    } catch (const InputError& e) {
      fmt::print(stderr, "wcmps_optional_passes: {}\n", e.what());
      return 2;
    }
  }
  omp_set_num_threads(threads);
  fmt::print("## wcmps_optional_passes: wcmps {} (git {}), {}; {} thread(s), {} warm-up steps\n", version(),
             git_revision(), compiler_description(), threads, warmup);
  std::vector<Result> results;
  try {
    for (const Scenario& s : scenarios(scale)) {
      fmt::print(stderr, "wcmps_optional_passes: {} ...", s.label);
      std::fflush(stderr);
      results.push_back(run(s, configs, warmup));
      fmt::print(stderr, " {:.2f} s\n", results.back().step_s);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "wcmps_optional_passes: {}\n", e.what());
    return 2;
  }
  print(results, threads);
  return 0;
}
