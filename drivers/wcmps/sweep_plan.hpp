#pragma once
// The sweep file of `wcmps sweep` (docs/sweep.md): one base scene, the overrides every run gets,
// and the runs, as one knob varied at a time ("vary"), the product of several ("grid") or a list
// ("runs"); plus what the runs' figures are compared with.
#include "wcmps/plugin/parameters.hpp"

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace wcmps::cli {

/// One run of a sweep.
struct SweepRun {
  std::string name;                    // its folder under OUT/runs: "NNN_label"
  std::string knob;                    // the key it varies ("base" for the base run, "grid", "list")
  std::string value;                   // the knob's value as JSON text ("" for the base run)
  std::vector<std::string> overrides;  // PATH=JSON, the sweep's "set" first
  std::string origin;                  // where in the sweep file it comes from, for messages
};

struct SweepPlan {
  std::filesystem::path file;   // the sweep file
  std::filesystem::path scene;  // the base scene, absolute
  std::string description;
  std::vector<SweepRun> runs;
  std::optional<long long> max_steps;       // each run's --max-steps
  std::map<std::string, double> reference;  // figure name -> reference value ("reference")
  std::string reference_source;             // where the reference values come from
  std::string finest;                       // the run the others are compared with ("" : by particle count)
  std::string error;                        // the figure the Pareto front is drawn for ("" : chosen)
  Json as_json() const;                     // the expanded plan, as OUT/sweep_plan.json records it
};

/// Reads and checks the sweep file's form: every key known, every value of the expected type, run
/// names unique. InputError naming the file and the key's path. Whether each run's scene is valid
/// is checked by the caller (the loader's message, with the run's origin).
SweepPlan read_sweep_plan(const std::filesystem::path& file);

}  // namespace wcmps::cli
