// The run loop (see run.hpp).
#include "wcmps/simulation/run.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/measure/surface_profile.hpp"
#include "wcmps/measure/velocity_profile.hpp"
#include "wcmps/simulation/front_tracker.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>

namespace wcmps {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<std::string> diagnostics_columns(const Scene& scene) {
  std::vector<std::string> c{"t", "step", "dt", "dt_limiter"};
  for (const auto& ph : scene.phases) c.push_back("count_" + ph.name);
  for (const char* k : {"kinetic_energy", "potential_energy", "max_speed", "mach", "max_density_error", "wall_crossings",
                        "cg_iterations_per_solve", "cg_max_residual", "wall_seconds"})
    c.emplace_back(k);
  return c;
}

template <int D>
void record_diagnostics(Simulation<D>& sim, output::RunOutput& out, Real wall) {
  const Diagnostics d = sim.diagnostics();
  const auto solver = sim.take_solver_stats();
  const Real per_solve = solver.solves ? static_cast<Real>(solver.iterations) / static_cast<Real>(solver.solves) : 0.0;
  std::vector<output::CsvValue> row{sim.time(), sim.steps(), sim.last_time_step().dt,
                                    sim.last_time_step().limiter.empty() ? std::string("-") : sim.last_time_step().limiter};
  for (auto c : d.count_per_phase) row.emplace_back(static_cast<Index>(c));
  row.insert(row.end(), {d.kinetic_energy, d.potential_energy, d.max_speed, d.max_speed / sim.sound_speed(),
                         d.max_density_error, d.wall_crossings, per_solve, solver.max_residual, wall});
  out.table("diagnostics.csv", diagnostics_columns(sim.scene())).add_row(std::move(row));
  out.flush_tables();
}

// The kinetic energy of one phase, sum 1/2 rho dl^D |u|^2 [J] (per metre of depth in 2-D).
template <int D>
Real phase_kinetic_energy(const Simulation<D>& sim, int phase) {
  const auto& ps = sim.particles();
  const Real volume = std::pow(sim.scene().spacing, D);
  Real ke = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i) && ps.phase()[i] == phase) ke += 0.5 * ps.density()[i] * volume * ps.velocity()[i].squaredNorm();
  return ke;
}

// output.front: front.csv, profiles/surface_NNNNNN.csv (+ index.csv) at every output, and at the
// end deposit.csv (issue "Granular collapse", measurements).
template <int D>
class CollapseRecorder {
 public:
  explicit CollapseRecorder(const Simulation<D>& sim) : spec_(sim.scene().output.front) {
    if (spec_) time_scale_ = std::sqrt(*spec_->h0 / sim.context().gravity.norm());
  }

  void record(const Simulation<D>& sim, output::RunOutput& out) {
    if (!spec_) return;
    const Real dl = sim.scene().spacing;
    const FrontMeasure m = measure_front<D>(sim.particles(), spec_->phase_index, spec_->axis, spec_->link_over_spacing * dl,
                                            sim.context().domain_min, sim.context().domain_max);
    const Real t = sim.time(), T = t / time_scale_;
    const Real L = m.front + 0.5 * dl - *spec_->origin, H = m.max_height + 0.5 * dl - *spec_->base;
    const Real ke = phase_kinetic_energy(sim, spec_->phase_index);
    out.table("front.csv", {"t", "T", "front", "runout", "height", "bulk_particles", "kinetic_energy"})
        .add_row({t, T, L, (L - *spec_->l0) / *spec_->l0, H, static_cast<Index>(m.bulk_size), ke});
    last_profile_ = surface_profile<D>(sim.particles(), m.members, spec_->axis, *spec_->origin, *spec_->base, dl);
    const std::string file = fmt::format("surface_{:06d}.csv", profiles_written_++);
    output::CsvTable profile({"x", "h"}, "profiles/" + file);
    for (const SurfacePoint& p : last_profile_) profile.add_row({p.x, p.h});
    std::error_code ec;
    std::filesystem::create_directories(out.dir() / "profiles", ec);
    if (ec) throw IoError(fmt::format("{}: cannot be created: {}", (out.dir() / "profiles").string(), ec.message()));
    profile.write(out.dir() / "profiles" / file);
    out.table("profiles/index.csv", {"file", "t", "T"}).add_row({file, t, T});
    history_.push_back({t, ke});
    last_ = {L, H};
    out.flush_tables();
  }

  // deposit.csv: the last profile's length, height and area, and when the flow stopped.
  void finish(const Simulation<D>& sim, output::RunOutput& out) const {
    if (!spec_ || history_.empty()) return;
    const Real dl = sim.scene().spacing;
    std::size_t peak = 0;
    for (std::size_t k = 0; k < history_.size(); ++k)
      if (history_[k].second > history_[peak].second) peak = k;
    // The first output after the peak from which the energy stays below stop_fraction of the peak.
    std::optional<Real> t_stop;
    for (std::size_t k = history_.size(); k-- > peak;) {
      if (history_[k].second >= spec_->stop_fraction * history_[peak].second) break;
      t_stop = history_[k].first;
    }
    const Real area = profile_area(last_profile_, dl), initial = *spec_->l0 * *spec_->h0;
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    out.table("deposit.csv", {"t_end", "t_stop", "T_stop", "L", "runout", "H", "area", "initial_area", "area_ratio"})
        .add_row({sim.time(), t_stop.value_or(nan), t_stop ? *t_stop / time_scale_ : nan, last_.first,
                  (last_.first - *spec_->l0) / *spec_->l0, last_.second, area, initial, area / initial});
    out.flush_tables();
    spdlog::info("deposit: runout (L - l0)/l0 = {:.4g}, height {:.4g} m, area {:.3f} of the column's; {}",
                 (last_.first - *spec_->l0) / *spec_->l0, last_.second, area / initial,
                 t_stop ? fmt::format("stopped at t = {:.4g} s ([T] = {:.3g})", *t_stop, *t_stop / time_scale_)
                        : std::string("still moving at the end"));
  }

 private:
  std::optional<FrontSpec> spec_;
  Real time_scale_ = 1;  // sqrt(h0 / g)
  std::vector<std::pair<Real, Real>> history_;  // (t, kinetic energy of the phase)
  std::vector<SurfacePoint> last_profile_;
  std::pair<Real, Real> last_{0, 0};  // L, H
  Index profiles_written_ = 0;
};

// output.profile: profile.csv (and profile_summary.json with the error against the reference).
template <int D>
void write_profile(const Simulation<D>& sim, output::RunOutput& out) {
  const auto& spec = sim.scene().output.profile;
  if (!spec) return;
  const Real width = spec->bin.value_or(sim.scene().spacing);
  ProfileSpec bins{spec->phase_index, spec->along, spec->across, 0, width, 0};
  if (spec->reference) {
    bins.lower = spec->reference->centre - spec->reference->half_width;
    bins.bins = static_cast<std::size_t>(std::ceil(2 * spec->reference->half_width / width - 1e-9));
  } else {
    bins.lower = sim.context().domain_min[spec->across];
    bins.bins = static_cast<std::size_t>(
        std::ceil((sim.context().domain_max[spec->across] - bins.lower) / width - 1e-9));
  }
  const auto& ps = sim.particles();
  const bool have_yielded = ps.has_field("yielded");
  const auto profile = velocity_profile<D>(ps, bins, have_yielded ? &ps.template field<std::uint8_t>("yielded") : nullptr);
  const char* axes = "xyz";
  std::vector<std::string> columns{std::string(1, axes[spec->across]), "u", "count"};
  if (spec->reference) columns.push_back("u_analytic");
  if (have_yielded) columns.push_back("yielded_fraction");
  output::CsvTable& table = out.table("profile.csv", columns);
  for (const ProfileBin& b : profile) {
    if (b.count == 0) continue;
    std::vector<output::CsvValue> row{b.position, b.velocity, static_cast<Index>(b.count)};
    if (spec->reference) row.emplace_back(spec->reference->velocity(b.position));
    if (have_yielded) row.emplace_back(b.yielded_fraction);
    table.add_row(std::move(row));
  }
  out.flush_tables();
  if (!spec->reference) return;
  const ProfileError e = profile_error(profile, *spec->reference, width, have_yielded);
  Json summary{{"t", sim.time()},
               {"rmse_u_over_u0", e.rmse},
               {"u0", e.reference_velocity},
               {"y0", spec->reference->plug_half_width()},
               {"bins", e.bins},
               {"bin_width", width}};
  summary["plug_half_width"] = e.plug_half_width;
  if (e.unyielded_half_width) summary["unyielded_half_width"] = *e.unyielded_half_width;
  out.write_json("profile_summary.json", summary);
  spdlog::info("velocity profile: RMSE of u/u0 = {:.4g} over {} bins (u0 = {:.5g}); plug half-width {:.4g}{} "
               "(analytic y0 = {:.4g})",
               e.rmse, e.bins, e.reference_velocity, e.plug_half_width,
               e.unyielded_half_width ? fmt::format(", unyielded half-width {:.4g}", *e.unyielded_half_width)
                                      : std::string(),
               spec->reference->plug_half_width());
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
  CollapseRecorder<D> collapse(sim);
  out.write_particles(output_index++, sim.time(), sim.point_cloud());
  record_diagnostics(sim, out, wall());
  collapse.record(sim, out);
  Real last_output_time = sim.time();
  Real next_output = sim.time() + interval;
  Real next_progress = scene.output.progress_interval;
  Index steps_at_progress = 0;
  Real wall_at_progress = 0;
  RunSummary summary;
  summary.stopped_by = "t_end";

  auto fail = [&](const std::string& cause) {
    spdlog::error("{}", cause);
    out.write_failure_state(sim.time(), sim.point_cloud());
    record_diagnostics(sim, out, wall());
    throw NumericalError(cause);
  };

  while (sim.time() < t_end - eps) {
    if (options.max_steps && sim.steps() >= *options.max_steps) {
      summary.stopped_by = "max_steps";
      break;
    }
    sim.step(t_end - sim.time());
    // The step's own limit (computed once, inside the step); a step cut to reach t_end is no collapse.
    const TimeStepLimit& limit = sim.last_time_step();
    if (limit.limiter != "t_end" && limit.dt < scene.guards.dt_min)
      fail(fmt::format("time-step collapse at step {}, t = {} s: the {} limit gave dt = {} s < guards.dt_min = {} s",
                       sim.steps(), sim.time(), limit.limiter, limit.dt, scene.guards.dt_min));
    if (sim.implicit_viscosity() && !sim.last_solve().converged)
      fail(fmt::format("implicit viscous solve did not converge at step {}, t = {} s: relative residual {:.3e} after {} "
                       "iterations (numerics.implicit.tolerance = {}, max_iterations = {})",
                       sim.steps(), sim.time(), sim.last_solve().relative_residual, sim.last_solve().iterations,
                       scene.numerics.implicit.tolerance, scene.numerics.implicit.max_iterations));
    if (scene.guards.stop_on_wall_crossing && sim.last_step_crossings() > 0)
      fail(fmt::format("{} particle(s) reached into a wall at step {}, t = {} s (guards.wall_crossing = stop)",
                       sim.last_step_crossings(), sim.steps(), sim.time()));
    if (auto fault = sim.check_guards())
      fail(fmt::format("{} at step {}, t = {} s: particle id {}: {}", fault->cause, sim.steps(), sim.time(),
                       fault->particle_id, fault->detail));
    if (sim.time() >= next_output - eps) {
      out.write_particles(output_index++, sim.time(), sim.point_cloud());
      record_diagnostics(sim, out, wall());
      collapse.record(sim, out);
      last_output_time = sim.time();
      while (next_output <= sim.time() + eps) next_output += interval;
    }
    const Real w = wall();
    if (options.progress && w >= next_progress) {
      const Real rate = static_cast<Real>(sim.steps() - steps_at_progress) / std::max<Real>(w - wall_at_progress, 1e-9);
      const Real sim_rate = sim.time() / std::max<Real>(w, 1e-9);
      const Real eta = sim_rate > 0 ? (t_end - sim.time()) / sim_rate : 0;
      spdlog::info("step {:>8}  t = {:.6g} s  dt = {:.3e} s ({})  {:.1f} steps/s  ETA {:.0f} s", sim.steps(), sim.time(),
                   sim.last_time_step().dt, sim.last_time_step().limiter, rate, eta);
      next_progress = w + scene.output.progress_interval;
      steps_at_progress = sim.steps();
      wall_at_progress = w;
    }
  }
  // The final state is always written (unless the last output was at this very time).
  if (sim.time() > last_output_time + eps) {
    out.write_particles(output_index++, sim.time(), sim.point_cloud());
    record_diagnostics(sim, out, wall());
    collapse.record(sim, out);
  }
  collapse.finish(sim, out);
  write_profile(sim, out);
  summary.steps = sim.steps();
  summary.time = sim.time();
  summary.wall_seconds = wall();
  summary.max_mach = sim.max_mach();
  return summary;
}

template RunSummary run_simulation<2>(Simulation<2>&, output::RunOutput&, const RunOptions&);
template RunSummary run_simulation<3>(Simulation<3>&, output::RunOutput&, const RunOptions&);

}  // namespace wcmps
