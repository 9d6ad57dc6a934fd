#pragma once
// What `wcmps sweep` reads back from one run's folder: its size and extent (summary.json, or the
// resolved scene and the diagnostics of a run that failed), and the figures its recorders wrote
// (deposit.csv of output.front, profile_summary.json of output.profile, the last surface profile).
#include "wcmps/measure/surface_profile.hpp"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace wcmps::cli {

struct RunFigures {
  RunFigures();                          // every figure of run_figure_names() NaN
  std::map<std::string, double> values;  // figure name -> value (NaN where the run has none)
  std::string stopped_by;                // t_end | max_steps | signal ("" without summary.json)
  std::vector<SurfacePoint> surface;     // the last surface profile: x, h_smooth [m]
};

/// The figure names a run may give, in the order sweep.csv lists them.
const std::vector<std::string>& run_figure_names();
/// The accuracy figures among them (those compared with the finest run and the reference).
const std::vector<std::string>& accuracy_figure_names();

/// Reads what there is; a file that is missing or unreadable leaves its figures NaN.
RunFigures read_run_figures(const std::filesystem::path& run);

}  // namespace wcmps::cli
