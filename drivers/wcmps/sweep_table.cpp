// The results of `wcmps sweep` (see sweep_table.hpp; the columns: docs/sweep.md).
#include "sweep_table.hpp"

#include "wcmps/output/atomic_file.hpp"
#include "wcmps/output/csv_writer.hpp"
#include "wcmps/scene/json_text.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace wcmps::cli {

namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// (value - against) / |against|: the signed relative difference; NaN where either is missing or against is 0.
double relative(double value, double against) {
  if (!std::isfinite(value) || !std::isfinite(against) || against == 0) return nan;
  return (value - against) / std::abs(against);
}

std::string join(const std::vector<std::string>& parts, const char* sep) {
  std::string s;
  for (const auto& p : parts) s += (s.empty() ? "" : sep) + p;
  return s;
}

std::string cell(double v, const char* format = "{:.4g}") {
  return std::isfinite(v) ? fmt::format(fmt::runtime(format), v) : std::string("-");
}

// The run the others are compared with: the named one, else the finished run with the most phase
// particles (among equals the base run, else the first).
std::string finest_run(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
  if (!plan.finest.empty()) return plan.finest;
  const SweepRow* best = nullptr;
  for (const SweepRow& r : rows) {
    if (r.record.status != "done") continue;
    const double n = r.figures.values.at("phase_particles");
    if (!std::isfinite(n)) continue;
    const double best_n = best ? best->figures.values.at("phase_particles") : -1;
    if (!best || n > best_n || (n == best_n && r.run.knob == "base" && best->run.knob != "base")) best = &r;
  }
  return best ? best->run.name : std::string();
}

}  // namespace

Json RunRecord::to_json() const {
  return {{"status", status},
          {"exit_code", exit_code},
          {"signal", signal},
          {"reason", reason},
          {"wall_seconds", wall_seconds},
          {"cpu_seconds", cpu_seconds},
          {"peak_rss_kib", peak_rss_kib},
          {"attempts", attempts},
          {"run_as", run_as},
          {"overrides", overrides}};
}

RunRecord RunRecord::from_json(const Json& j) {
  RunRecord r;
  r.status = j.at("status").get<std::string>();
  r.exit_code = j.at("exit_code").get<int>();
  r.signal = j.at("signal").get<int>();
  r.reason = j.at("reason").get<std::string>();
  r.wall_seconds = j.at("wall_seconds").get<double>();
  r.cpu_seconds = j.at("cpu_seconds").get<double>();
  r.peak_rss_kib = j.at("peak_rss_kib").get<long>();
  r.attempts = j.at("attempts").get<int>();
  r.run_as = j.value("run_as", std::string());
  r.overrides = j.at("overrides").get<std::vector<std::string>>();
  return r;
}

SweepResults write_sweep_results(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                                 const std::filesystem::path& out, const std::string& machine,
                                 const std::string& plot_note) {
  SweepResults res;
  res.finest = finest_run(plan, rows);
  const SweepRow* finest = nullptr;
  for (const SweepRow& r : rows)
    if (r.run.name == res.finest) finest = &r;
  if (finest && finest->record.status != "done") finest = nullptr;  // a named finest run that failed

  // The columns compared: the accuracy figures some finished run has.
  std::vector<std::string> compared;
  for (const std::string& name : accuracy_figure_names())
    for (const SweepRow& r : rows)
      if (r.record.status == "done" && std::isfinite(r.figures.values.at(name))) {
        compared.push_back(name);
        break;
      }
  std::vector<std::string> referenced;  // reference values that name a figure
  for (const auto& [name, value] : plan.reference) {
    (void)value;
    referenced.push_back(name);
  }
  const bool have_surface = finest && !finest->figures.surface.empty();

  // The error of the front: the sweep's choice, else the runout against the reference, the
  // runout against the finest run, or the velocity profile's RMSE against its closed form.
  res.error = plan.error;
  if (res.error.empty()) {
    const bool runout = std::find(compared.begin(), compared.end(), "runout") != compared.end();
    if (runout && plan.reference.count("runout"))
      res.error = "runout_vs_reference";
    else if (runout && finest)
      res.error = "runout_vs_finest";
    else
      for (const SweepRow& r : rows)
        if (std::isfinite(r.figures.values.at("rmse_u_over_u0"))) res.error = "rmse_u_over_u0";
  }

  std::vector<std::string> columns{"name",         "knob",        "value",      "overrides",  "status",
                                   "exit_code",    "reason",      "stopped_by", "attempts",   "run_as",
                                   "wall_seconds", "cpu_seconds", "cores_used", "peak_rss_mb"};
  for (const std::string& name : run_figure_names()) columns.push_back(name);
  std::vector<std::string> derived_columns;  // the comparisons, in this order after the figures
  for (const std::string& name : compared) derived_columns.push_back(name + "_vs_finest");
  if (have_surface) derived_columns.push_back("surface_rmse_vs_finest");
  for (const std::string& name : referenced) derived_columns.push_back(name + "_vs_reference");
  columns.insert(columns.end(), derived_columns.begin(), derived_columns.end());
  columns.push_back("error");
  columns.push_back("pareto");

  // Every row's derived figures, then the front over (wall seconds, |error|) of the finished runs.
  std::vector<std::map<std::string, double>> derived(rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto& v = rows[k].figures.values;
    for (const std::string& name : compared)
      derived[k][name + "_vs_finest"] = finest ? relative(v.at(name), finest->figures.values.at(name)) : nan;
    if (have_surface)
      derived[k]["surface_rmse_vs_finest"] = profile_rmse(rows[k].figures.surface, finest->figures.surface);
    for (const auto& [name, ref] : plan.reference)
      derived[k][name + "_vs_reference"] = v.count(name) ? relative(v.at(name), ref) : nan;
    double e = nan;
    if (!res.error.empty()) {
      if (derived[k].count(res.error))
        e = derived[k][res.error];
      else if (v.count(res.error))
        e = v.at(res.error);
    }
    res.error_of.push_back(rows[k].record.status == "done" ? std::abs(e) : nan);
  }
  res.on_front.assign(rows.size(), false);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const double w = rows[k].record.wall_seconds, e = res.error_of[k];
    if (!std::isfinite(e)) continue;
    bool dominated = false;
    for (std::size_t m = 0; m < rows.size() && !dominated; ++m) {
      const double w2 = rows[m].record.wall_seconds, e2 = res.error_of[m];
      dominated = m != k && std::isfinite(e2) && w2 <= w && e2 <= e && (w2 < w || e2 < e);
    }
    res.on_front[k] = !dominated;
  }

  output::CsvTable table(columns, "sweep");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    std::vector<output::CsvValue> row{r.run.name,
                                      r.run.knob,
                                      r.run.value,
                                      join(r.run.overrides, " "),
                                      r.record.status,
                                      static_cast<Index>(r.record.exit_code),
                                      r.record.reason,
                                      r.figures.stopped_by,
                                      static_cast<Index>(r.record.attempts),
                                      r.record.run_as,
                                      r.record.wall_seconds,
                                      r.record.cpu_seconds,
                                      r.record.wall_seconds > 0 ? r.record.cpu_seconds / r.record.wall_seconds : nan,
                                      static_cast<double>(r.record.peak_rss_kib) / 1024.0};
    for (const std::string& name : run_figure_names()) row.emplace_back(r.figures.values.at(name));
    for (const std::string& name : derived_columns) row.emplace_back(derived[k][name]);
    row.emplace_back(res.error_of[k]);
    row.emplace_back(static_cast<Index>(res.on_front[k] ? 1 : 0));
    table.add_row(std::move(row));
  }
  table.write(out / "sweep.csv");

  // summary.md: what ran, the table, the front, the failures.
  std::string md = fmt::format("# Sweep {}\n\n", plan.file.filename().string());
  if (!plan.description.empty()) md += plan.description + "\n\n";
  std::vector<std::string> ways;  // how the runs ran, each way once
  for (const SweepRow& r : rows)
    if (!r.record.run_as.empty() && std::find(ways.begin(), ways.end(), r.record.run_as) == ways.end())
      ways.push_back(r.record.run_as);
  md += fmt::format("- scene: `{}`\n- runs: {}, run {} ({})\n", plan.scene.string(), rows.size(),
                    ways.empty() ? std::string("-") : join(ways, "; "), machine);
  md += finest
            ? fmt::format("- compared with: `{}` ({} phase particles){}\n", finest->run.name,
                          cell(finest->figures.values.at("phase_particles"), "{:.0f}"),
                          plan.finest.empty() ? ", the finished run with the most particles" : ", named by the sweep")
            : std::string("- compared with: no finished run to compare with\n");
  if (!plan.reference.empty()) {
    std::vector<std::string> refs;
    for (const auto& [name, value] : plan.reference) refs.push_back(fmt::format("{} = {:.6g}", name, value));
    md += fmt::format("- reference: {}{}\n", join(refs, ", "),
                      plan.reference_source.empty() ? "" : " (" + plan.reference_source + ")");
  }
  md += res.error.empty() ? "- error: none of the runs gives a figure to compare\n"
                          : fmt::format(
                                "- error: |{}| (`error` in sweep.csv); the Pareto front is of it against "
                                "the wall time\n",
                                res.error);
  md += fmt::format("- plot: {}\n\n", plot_note);
  md += "| run | knob | value | particles | steps | wall [s] | CPU [s] | peak [MB] | status | error | front |\n";
  md += "|---|---|---|---:|---:|---:|---:|---:|---|---:|---|\n";
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const SweepRow& r = rows[k];
    md += fmt::format(
        "| {} | {} | {} | {} | {} | {:.2f} | {:.2f} | {:.1f} | {} | {} | {} |\n", r.run.name, r.run.knob,
        r.run.value.empty() ? "-" : r.run.value, cell(r.figures.values.at("phase_particles"), "{:.0f}"),
        cell(r.figures.values.at("steps"), "{:.0f}"), r.record.wall_seconds, r.record.cpu_seconds,
        static_cast<double>(r.record.peak_rss_kib) / 1024.0,
        r.record.status == "done" ? r.record.status : r.record.status + ": " + shorten(r.record.reason, 100),
        cell(res.error_of[k]), res.on_front[k] ? "yes" : "");
  }
  std::vector<std::size_t> front;
  for (std::size_t k = 0; k < rows.size(); ++k)
    if (res.on_front[k]) front.push_back(k);
  std::sort(front.begin(), front.end(),
            [&](std::size_t a, std::size_t b) { return rows[a].record.wall_seconds < rows[b].record.wall_seconds; });
  if (!front.empty()) {
    md += "\nThe Pareto front, cheapest first (no other run is both as fast and as accurate):\n\n";
    for (std::size_t k : front)
      md += fmt::format("- `{}`: {:.2f} s, error {}\n", rows[k].run.name, rows[k].record.wall_seconds,
                        cell(res.error_of[k]));
  }
  std::string failures;
  for (const SweepRow& r : rows)
    if (r.record.status != "done")
      failures += fmt::format("- `{}`: {} (exit {}): {}\n", r.run.name, r.record.status, r.record.exit_code,
                              r.record.reason.empty() ? "-" : r.record.reason);
  if (!failures.empty()) md += "\nRuns that did not finish:\n\n" + failures;
  output::write_file_atomically(out / "summary.md", md);
  return res;
}

}  // namespace wcmps::cli
