#pragma once
// The results of `wcmps sweep`: OUT/sweep.csv (a row per run: its overrides, size, cost, exit and
// reason, its figures, each against the finest run and against the reference), the Pareto front
// of error against wall time, and OUT/summary.md.
#include "sweep_figures.hpp"
#include "sweep_plan.hpp"

#include "wcmps/plugin/parameters.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace wcmps::cli {

/// What the sweep knows of one run: OUT/runs/NAME.json.
struct RunRecord {
  std::string status = "not_run";  // done | failed | interrupted | not_run
  int exit_code = -1;
  int signal = 0;
  std::string reason;       // why it ended: "t_end", "max_steps", or the error's first line
  double wall_seconds = 0;  // over every attempt
  double cpu_seconds = 0;   // over every attempt
  long peak_rss_kib = 0;    // the largest of the attempts'
  int attempts = 0;
  std::string run_as;                  // how its last attempt ran: "2 at a time, 1 thread each, fixed"
  std::vector<std::string> overrides;  // as run: a changed sweep file does not pass for this one
  Json to_json() const;
  static RunRecord from_json(const Json& j);  // std::exception on a malformed record
};

struct SweepRow {
  SweepRun run;
  RunRecord record;
  RunFigures figures;
};

/// The derived columns and the front, as written.
struct SweepResults {
  std::string finest;            // the run the others are compared with ("" when none finished)
  std::string error;             // the figure the front is drawn for ("" when none applies)
  std::vector<double> error_of;  // per row: that figure (NaN where none)
  std::vector<bool> on_front;    // per row
};

/// Compares, finds the front and writes OUT/sweep.csv and OUT/summary.md (atomically; IoError).
/// `machine`: the CPUs of this machine, for the summary; how each run ran is in its record.
SweepResults write_sweep_results(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                                 const std::filesystem::path& out, const std::string& machine,
                                 const std::string& plot_note);

}  // namespace wcmps::cli
