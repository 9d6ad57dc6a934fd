// `wcmps run SCENE.json -o OUT ...`: validates everything first (bad input: exit 2, nothing
// written), then creates OUT, records the resolved scene and runs to t_end.
#include "cli.hpp"

#include "logging.hpp"
#include "signals.hpp"
#include "wait_policy.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/checkpoint.hpp"
#include "wcmps/simulation/run.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <ctime>
#include <filesystem>

namespace wcmps::cli {

namespace {

std::string now_iso() {
  const std::time_t t = std::time(nullptr);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

template <int D>
int run_scene(const Options& o, const Scene& scene, const Registry& registry, const CheckedRunSize& size) {
  Simulation<D> sim(scene, registry);  // may throw InputError: OUT is still untouched
  // A checkpoint is read, checked whole and restored into the simulation before OUT is touched:
  // a refused restart leaves the folder as it was, its log included.
  std::optional<RestoredCheckpoint> restored;
  if (o.restart) restored = restore_checkpoint<D>(o.output, *o.restart, sim);
  output::RunOutput out(o.output, o.overwrite, scene.output.formats, restored.has_value());  // locks OUT
  add_log_file(out.dir() / "log.txt", restored.has_value());

  spdlog::info("wcmps {} (git {}), {}, {} OpenMP threads at most, {}", version(), git_revision(),
               compiler_description(), omp_get_max_threads(), wait_policy_description());
  spdlog::info("{}", size.describe());
  spdlog::info("scene {}: {}-D, {} phase particles, {} wall particles, dl = {} m, r_e = {} m", scene.source.string(), D,
               sim.generation().phase_particles, sim.generation().wall_particles, scene.spacing, sim.kernel().re);
  if (sim.generation().removed_inside_walls)
    spdlog::warn("{} body lattice points lie inside walls and were not filled", sim.generation().removed_inside_walls);
  if (sim.generation().removed_duplicates)
    spdlog::warn("{} lattice points belong to two bodies; the first body keeps them",
                 sim.generation().removed_duplicates);
  spdlog::info("n0 = {:.6g}, lambda = {:.6g} m^2, c0 = {:.6g} m/s{}", sim.context().n0, sim.context().lambda,
               sim.sound_speed(), scene.numerics.eos.sound_speed ? "" : " (derived: 10 sqrt(2 g H))");
  const TimeStepLimit dt0 = sim.time_step_limit();
  spdlog::info("viscosity integrated {}; initial time step {:.4g} s, set by the {} limit",
               sim.implicit_viscosity() ? "implicitly (backward Euler, CG)" : "explicitly", dt0.dt, dt0.limiter);
  if (scene.output.interval && *scene.output.interval < dt0.dt)
    spdlog::warn(
        "output.interval = {} s is below the initial time step ({:.4g} s): the run writes an output every step",
        *scene.output.interval, dt0.dt);

  Json resolved = sim.scene().resolved;
  Json run = Json::object();
  run["command_line"] = o.argv;
  run["scene"] = std::filesystem::absolute(sim.scene().source).string();
  run["version"] = version();
  run["git_revision"] = git_revision();
  run["compiler"] = compiler_description();
  run["threads"] = omp_get_max_threads();
  run["openmp_wait"] = wait_policy_description();
  run["threads_adapt"] = !o.fixed_threads;
  run["started"] = now_iso();
  run["phase_particles"] = sim.generation().phase_particles;
  run["wall_particles"] = sim.generation().wall_particles;
  run["estimate"] = {{"phase_particles", size.size.phase_particles},
                     {"wall_particles_at_most", size.size.wall_particles},
                     {"cells", size.size.cells},
                     {"bytes", size.size.bytes}};
  Json plugins = Json::array();
  for (const auto& p : sim.plugins_used()) {
    plugins.push_back({{"name", p.name}, {"version", p.version}, {"path", p.path}});
    spdlog::info("plugin {} {} from {}", p.name, p.version, p.path);
  }
  run["plugins_used"] = plugins;
  if (restored) run["restarted_from"] = std::filesystem::absolute(restored->file).string();
  resolved["run"] = run;

  RunOptions options;
  options.progress = true;
  if (o.max_steps) options.max_steps = static_cast<Index>(*o.max_steps);
  options.restart = restored ? &*restored : nullptr;
  options.stop_signal = &stop_signal();
  options.adapt_threads = !o.fixed_threads;
  // Written once the initial state is, or once the checkpoint has been restored: a checkpoint that
  // does not fit leaves the earlier run's record as it was.
  options.started = [&]() { out.write_json("resolved_scene.json", resolved); };
  install_stop_handlers();
  const RunSummary s = run_simulation<D>(sim, out, options);
  spdlog::info(
      "done: {} steps to t = {:.6g} s ({}) in {:.1f} s wall, {:.3g} particle-steps/s; max Mach {:.3f}, max density "
      "error {:.3g}",
      s.steps, s.time, s.stopped_by, s.wall_seconds,
      static_cast<double>(s.steps) * static_cast<double>(sim.particles().size()) / std::max(s.wall_seconds, 1e-9),
      s.max_mach, s.max_density_error);
  spdlog::info("threads: {}", s.threads_used);
  // What the run did, for scripts and `wcmps sweep`: written when it ends without a fault (also on a stop by signal).
  out.write_json("summary.json", {{"steps", s.steps},
                                  {"time", s.time},
                                  {"stopped_by", s.stopped_by},
                                  {"wall_seconds", s.wall_seconds},
                                  {"max_mach", s.max_mach},
                                  {"max_density_error", s.max_density_error},
                                  {"threads_used", s.threads_used},
                                  {"phase_particles", sim.generation().phase_particles},
                                  {"wall_particles", sim.generation().wall_particles}});
  std::string split;
  const StepTimers& t = sim.timers();
  const Real total = std::max(t.total(), 1e-12);
  for (int k = 0; k < static_cast<int>(Stage::count); ++k) {
    const auto stage = static_cast<Stage>(k);
    split += fmt::format(" {} {:.1f}%", stage_name(stage), 100.0 * t.seconds(stage) / total);
  }
  for (std::size_t k = 0; k < t.hook_names().size(); ++k)
    split += fmt::format(" hook:{} {:.1f}%", t.hook_names()[k], 100.0 * t.hook_seconds(k) / total);
  spdlog::info("time per stage of the step:{}", split);
  spdlog::info("results in {}", std::filesystem::absolute(out.dir()).string());
  if (s.stopped_by == "signal") {
    spdlog::warn(
        "stopped by {} after step {}, t = {} s; checkpoint {}; continue with: wcmps run {} -o {} --restart latest",
        signal_name(s.signal), s.steps, s.time, s.last_checkpoint ? s.last_checkpoint->string() : "(none)",
        scene.source.string(), o.output);
    return 128 + s.signal;
  }
  return exit_ok;
}

}  // namespace

int run_command(const Options& o) {
  setup_console_logging(o.log_level, o.quiet);
  if (o.threads) omp_set_num_threads(*o.threads);
  if (o.restart)
    output::RunOutput::check_resume_target(o.output);
  else
    output::RunOutput::check_target(o.output, o.overwrite);
  Registry registry;
  PluginLoader loader(registry);
  // --t-end is the override time.t_end=T: validated, recorded and used like any other.
  std::vector<std::string> overrides = o.overrides;
  if (o.t_end) overrides.push_back(fmt::format("time.t_end={}", *o.t_end));
  const Scene scene = load_scene(o.scene, overrides, registry, loader);
  const CheckedRunSize size = check_run_size(o, scene, registry);  // before anything is generated
  return scene.dimension == 2 ? run_scene<2>(o, scene, registry, size) : run_scene<3>(o, scene, registry, size);
}

}  // namespace wcmps::cli
