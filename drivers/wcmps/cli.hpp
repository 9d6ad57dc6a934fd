#pragma once
// Command-line parsing of the wcmps driver.
#include "wcmps/simulation/run_size.hpp"

#include <optional>
#include <string>
#include <vector>

namespace wcmps::cli {

struct Options {
  std::string command;                  // run | check | sweep | plugins | version | help
  std::string scene;                    // run, check: the scene file; sweep: the sweep file
  std::string output;                   // run: -o OUT
  std::string plugin_name;              // plugins NAME
  std::string manifest_for;             // plugins --write-manifest PLUGIN.so
  std::optional<std::string> contract;  // plugins NAME --contract PARAMETERS_JSON
  std::vector<std::string> overrides;   // --set PATH=JSON
  std::optional<int> threads;
  std::optional<int> jobs;  // sweep: runs at a time
  std::optional<double> t_end;
  std::optional<long long> max_steps;
  std::optional<double> max_memory;    // --max-memory SIZE [bytes]: replaces the machine's figure
  std::optional<std::string> restart;  // --restart latest|PATH: continue the run in OUT from a checkpoint
  std::string log_level = "info";
  bool quiet = false;
  bool overwrite = false;
  bool fixed_threads = false;     // --fixed-threads: no fewer threads on a loaded machine
  bool check_only = false;        // sweep --check: check every run's scene, list the runs, run none
  std::vector<std::string> argv;  // the whole command line, for the record
};

/// Parses argv; throws InputError with a usage hint on a bad command line.
Options parse(int argc, char** argv);
/// The help text.
const char* usage();

/// The run's size estimated from the scene before anything is generated, with the memory limit it
/// was checked against (--max-memory, else the machine's); InputError when it cannot fit.
struct CheckedRunSize {
  RunSize size;
  std::optional<MemoryLimit> limit;
  std::string describe() const;  // one line for the log and `check`
};
/// The memory limit a run is held to: --max-memory, else the machine's (available_memory()).
std::optional<MemoryLimit> memory_limit(const Options& options);
/// The run's size from the scene and its boundary models (built from `registry`), held to the limit.
CheckedRunSize check_run_size(const Options& options, const Scene& scene, const Registry& registry);

int run_command(const Options& options);
int check_command(const Options& options);
int plugins_command(const Options& options);
int sweep_command(const Options& options);
int version_command();

}  // namespace wcmps::cli
