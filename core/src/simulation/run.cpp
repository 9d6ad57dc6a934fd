// The run loop (see run.hpp).
#include "wcmps/simulation/run.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/measure/recorder.hpp"
#include "wcmps/simulation/checkpoint.hpp"
#include "wcmps/simulation/thread_governor.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <variant>

namespace wcmps {

namespace {

using Clock = std::chrono::steady_clock;

// The columns of diagnostics.csv: the core's, then each hook's own figures (by their names).
std::vector<std::string> diagnostics_columns(const Scene& scene, const Diagnostics& d) {
  std::vector<std::string> c{"t", "step", "dt", "dt_limiter"};
  for (const auto& ph : scene.phases) c.push_back("count_" + ph.name);
  for (const char* k : {"kinetic_energy", "potential_energy", "max_speed", "mach", "max_density_error",
                        "wall_crossings", "max_wall_push_over_spacing"})
    c.emplace_back(k);
  for (const auto& h : d.hooks) c.push_back(h.name);
  for (const char* k : {"cg_iterations_per_solve", "cg_max_residual", "wall_seconds"}) c.emplace_back(k);
  return c;
}

template <int D>
void record_diagnostics(Simulation<D>& sim, output::RunOutput& out, Real wall) {
  const Diagnostics d = sim.diagnostics();
  const auto solver = sim.take_solver_stats();
  const Real per_solve = solver.solves ? static_cast<Real>(solver.iterations) / static_cast<Real>(solver.solves) : 0.0;
  std::vector<output::CsvValue> row{
      sim.time(), sim.steps(), sim.last_time_step().dt,
      sim.last_time_step().limiter.empty() ? std::string("-") : sim.last_time_step().limiter};
  for (auto c : d.count_per_phase) row.emplace_back(static_cast<Index>(c));
  row.insert(row.end(), {d.kinetic_energy, d.potential_energy, d.max_speed, d.max_speed / sim.sound_speed(),
                         d.max_density_error, d.wall_crossings, d.max_wall_push});
  for (const auto& h : d.hooks) std::visit([&](auto v) { row.emplace_back(v); }, h.value);
  row.insert(row.end(), {per_solve, solver.max_residual, wall});
  out.table("diagnostics.csv", diagnostics_columns(sim.scene(), d)).add_row(std::move(row));
  out.flush_tables();
}

// A warning that repeats only when its figure has grown by a quarter since the last one, so that
// a run hovering above the level logs a handful of lines, not one a step.
class GrowingWarning {
 public:
  explicit GrowingWarning(Real level) : level_(level) {}
  bool due(Real value) {
    if (!(value > level_) || !(value > 1.25 * last_)) return false;
    last_ = value;
    return true;
  }
  Real last() const { return last_; }
  void restore(Real last) { last_ = last; }

 private:
  Real level_ = 0, last_ = 0;
};

// The weakly compressible scheme's limits after a step (guards.max_mach, max_density_error): the
// fault with its remedy, or nothing; warnings above the warn_* levels.
template <int D>
std::optional<std::string> compressibility_fault(const Simulation<D>& sim, GrowingWarning& mach_warning,
                                                 GrowingWarning& density_warning) {
  const GuardSpec& g = sim.scene().guards;
  const Real c0 = sim.sound_speed(), mach = sim.last_step_mach(), error = sim.last_step_compression();
  const auto where = fmt::format("at step {}, t = {} s", sim.steps(), sim.time());
  // The sound speed that brings the figure down to the warning level: Mach ~ 1 / c0, and the
  // compression of Eq. (EOS) ~ 1 / c0^2 (p ~ rho c0^2 (n/n0 - 1)).
  const auto mach_remedy = [&]() {
    return fmt::format(
        "raise numerics.eos.sound_speed (now c0 = {:.4g} m/s) to at least {:.4g} m/s ({} times the speed of this "
        "step; unset, it is 10 sqrt(2 g H) with H the bodies' height), or lower time.cfl (now {}) if the speed is "
        "spurious",
        c0, mach * c0 / g.warn_mach, 1 / g.warn_mach, sim.scene().time.cfl);
  };
  const auto density_remedy = [&]() {
    return fmt::format(
        "raise numerics.eos.sound_speed (now c0 = {:.4g} m/s) to at least {:.4g} m/s, or lower time.cfl (now {})", c0,
        c0 * std::sqrt(error / g.warn_density_error), sim.scene().time.cfl);
  };
  if (mach > g.max_mach)
    return fmt::format("Mach number {:.3g} > guards.max_mach = {} {} (speed {:.4g} m/s): {}", mach, g.max_mach, where,
                       mach * c0, mach_remedy());
  if (error > g.max_density_error)
    return fmt::format("density error (compression n*/n0 - 1) {:.3g} > guards.max_density_error = {} {}: {}", error,
                       g.max_density_error, where, density_remedy());
  if (mach_warning.due(mach))
    spdlog::warn("Mach number {:.3g} > guards.warn_mach = {} {}: {}", mach, g.warn_mach, where, mach_remedy());
  if (density_warning.due(error))
    spdlog::warn("density error {:.3g} > guards.warn_density_error = {} {}: {}", error, g.warn_density_error, where,
                 density_remedy());
  return std::nullopt;
}

// The first of next, next + interval, next + 2 interval, ... beyond t: the output times a long
// step passed over are skipped in one jump, not one addition each (an interval of 1e-30 s, which
// vanishes next to t, made that loop endless). The common case, a step or two, adds as it always
// did. An interval below the rounding of t gives the time just after t: an output every step.
Real next_beyond(Real next, Real interval, Real t) {
  for (int k = 0; k < 4 && next <= t; ++k) next += interval;
  if (next > t) return next;
  const Real skipped = std::floor((t - next) / interval + 1);  // inf for an interval of 5e-324
  if (std::isfinite(skipped)) next += interval * skipped;
  if (next <= t) next += interval;
  if (!(next > t) || !std::isfinite(next)) next = std::nextafter(t, std::numeric_limits<Real>::infinity());
  return next;
}

template <int D>
RecordInput<D> record_input(const Simulation<D>& sim) {
  return RecordInput<D>{sim.time(), sim.particles(), sim.context()};
}

}  // namespace

template <int D>
RunSummary run_simulation(Simulation<D>& sim, output::RunOutput& out, const RunOptions& options) {
  const Scene& scene = sim.scene();
  const Real t_end = scene.time.t_end;
  const Real interval = scene.output.interval.value_or(scene.time.t_end / 100);
  const Real eps = 1e-12 * std::max<Real>(1, t_end);
  const auto start = Clock::now();
  auto wall = [&]() { return std::chrono::duration<Real>(Clock::now() - start).count(); };

  Index output_index = 0;
  // The measurements the scene names under output (none by default).
  auto recorders = make_recorders<D>(scene, sim.context());
  auto record = [&]() {
    out.write_particles(output_index++, sim.time(), sim.point_cloud());
    record_diagnostics(sim, out, wall());
    for (auto& r : recorders) r->record(record_input(sim), out);
  };
  Real last_output_time = sim.time();
  Real next_output = sim.time() + interval;
  GrowingWarning mach_warning(scene.guards.warn_mach), density_warning(scene.guards.warn_density_error);
  if (options.restart) {
    // Checked when it was read (restore_checkpoint): what is left is the recorders and the folder.
    for (std::size_t k = 0; k < recorders.size(); ++k)
      recorders[k]->restore_checkpoint_state(options.restart->recorders[k]);
    out.restore_checkpoint_state(options.restart->output);
    const RunProgress& p = options.restart->progress;
    output_index = p.output_index;
    next_output = p.next_output;
    last_output_time = p.last_output_time;
    mach_warning.restore(p.mach_warned);
    density_warning.restore(p.density_warned);
    spdlog::info("restarted from {} at step {}, t = {} s", options.restart->file.string(), sim.steps(), sim.time());
  } else {
    record();
  }
  if (options.started) options.started();
  Real next_progress = scene.output.progress_interval;
  Index steps_at_progress = 0;
  Real wall_at_progress = 0;
  RunSummary summary;
  summary.stopped_by = "t_end";
  const CheckpointSpec& cp = scene.output.checkpoint;
  Real next_checkpoint = cp.interval ? sim.time() + *cp.interval : std::numeric_limits<Real>::infinity();
  Real next_checkpoint_wall = cp.wall_interval > 0 ? cp.wall_interval : std::numeric_limits<Real>::infinity();
  auto checkpoint = [&]() {
    const RunProgress p{output_index, next_output, last_output_time, mach_warning.last(), density_warning.last()};
    summary.last_checkpoint = write_checkpoint<D>(sim, out, recorders, p, cp.keep);
    spdlog::info("checkpoint at step {}, t = {} s: {}", sim.steps(), sim.time(), summary.last_checkpoint->string());
  };

  auto fail = [&](const std::string& cause) {
    spdlog::error("{}", cause);
    out.write_failure_state(sim.time(), sim.point_cloud());
    record_diagnostics(sim, out, wall());
    throw NumericalError(cause);
  };

  // The thread count: OpenMP's at the start, at most; fewer while they are faster (a loaded machine).
  const int max_threads = omp_get_max_threads();
  ThreadGovernorSettings governor_settings;
  governor_settings.max_threads = options.adapt_threads ? max_threads : 1;
  ThreadGovernor governor(governor_settings);
  int threads = max_threads;
  while (sim.time() < t_end - eps) {
    if (options.max_steps && sim.steps() >= *options.max_steps) {
      summary.stopped_by = "max_steps";
      break;
    }
    if (options.stop_signal && options.stop_signal->load() != 0) {
      summary.stopped_by = "signal";
      summary.signal = options.stop_signal->load();
      break;
    }
    const auto step_start = Clock::now();
    sim.step(t_end - sim.time());
    if (options.adapt_threads && max_threads > 1) {
      std::optional<ThreadChange> kept;
      const int next = governor.record_step(std::chrono::duration<double>(Clock::now() - step_start).count(), &kept);
      if (kept)
        spdlog::info(
            "step {}: {} thread{} instead of {}: {:.3g} ms per step against {:.3g} ms (other processes are "
            "taking the cores, or they were given back)",
            sim.steps(), kept->to, kept->to == 1 ? "" : "s", kept->from, 1e3 * kept->seconds_per_step_to,
            1e3 * kept->seconds_per_step_from);
      if (next != threads) omp_set_num_threads(threads = next);
    }
    // The step's own limit (computed once, inside the step); a step cut to reach t_end is no collapse.
    const TimeStepLimit& limit = sim.last_time_step();
    if (limit.limiter != "t_end" && limit.dt < scene.guards.dt_min)
      fail(fmt::format("time-step collapse at step {}, t = {} s: the {} limit gave dt = {} s < guards.dt_min = {} s",
                       sim.steps(), sim.time(), limit.limiter, limit.dt, scene.guards.dt_min));
    if (sim.implicit_viscosity() && !sim.last_solve().converged)
      fail(
          fmt::format("implicit viscous solve did not converge at step {}, t = {} s: relative residual {:.3e} after {} "
                      "iterations (numerics.implicit.tolerance = {}, max_iterations = {})",
                      sim.steps(), sim.time(), sim.last_solve().relative_residual, sim.last_solve().iterations,
                      scene.numerics.implicit.tolerance, scene.numerics.implicit.max_iterations));
    if (scene.guards.stop_on_wall_crossing && sim.last_step_crossings() > 0)
      fail(fmt::format("{} particle(s) reached into a wall at step {}, t = {} s (guards.wall_crossing = stop)",
                       sim.last_step_crossings(), sim.steps(), sim.time()));
    if (auto fault = sim.check_guards())
      fail(fmt::format("{} at step {}, t = {} s: particle id {}: {}", fault->cause, sim.steps(), sim.time(),
                       fault->particle_id, fault->detail));
    if (auto fault = compressibility_fault(sim, mach_warning, density_warning)) fail(*fault);
    if (sim.time() >= next_output - eps) {
      record();
      last_output_time = sim.time();
      next_output = next_beyond(next_output, interval, sim.time() + eps);
    }
    const Real w = wall();
    if (sim.time() >= next_checkpoint - eps || w >= next_checkpoint_wall) {
      checkpoint();
      if (cp.interval) next_checkpoint = next_beyond(next_checkpoint, *cp.interval, sim.time() + eps);
      if (w >= next_checkpoint_wall) next_checkpoint_wall = w + cp.wall_interval;
    }
    if (options.progress && w >= next_progress) {
      const Real rate = static_cast<Real>(sim.steps() - steps_at_progress) / std::max<Real>(w - wall_at_progress, 1e-9);
      const Real sim_rate = sim.time() / std::max<Real>(w, 1e-9);
      const Real eta = sim_rate > 0 ? (t_end - sim.time()) / sim_rate : 0;
      spdlog::info("step {:>8}  t = {:.6g} s  dt = {:.3e} s ({})  {:.1f} steps/s  ETA {:.0f} s", sim.steps(),
                   sim.time(), sim.last_time_step().dt, sim.last_time_step().limiter, rate, eta);
      next_progress = w + scene.output.progress_interval;
      steps_at_progress = sim.steps();
      wall_at_progress = w;
    }
  }
  if (threads != max_threads) omp_set_num_threads(max_threads);  // the end-of-run files with every thread
  summary.threads_used =
      options.adapt_threads && max_threads > 1 ? governor.summary() : fmt::format("{} (fixed)", max_threads);
  // A signal that came during the last step of the run stops it all the same.
  if (summary.stopped_by == "t_end" && options.stop_signal && options.stop_signal->load() != 0) {
    summary.stopped_by = "signal";
    summary.signal = options.stop_signal->load();
  }
  // The final state is always written (unless the last output was at this very time).
  if (sim.time() > last_output_time + eps) {
    record();
    last_output_time = sim.time();
  }
  if (summary.stopped_by == "signal" || cp.at_end) checkpoint();
  for (auto& r : recorders) r->finish(record_input(sim), out);
  summary.steps = sim.steps();
  summary.time = sim.time();
  summary.wall_seconds = wall();
  summary.max_mach = sim.max_mach();
  summary.max_density_error = sim.max_compression();
  return summary;
}

template RunSummary run_simulation<2>(Simulation<2>&, output::RunOutput&, const RunOptions&);
template RunSummary run_simulation<3>(Simulation<3>&, output::RunOutput&, const RunOptions&);

}  // namespace wcmps
