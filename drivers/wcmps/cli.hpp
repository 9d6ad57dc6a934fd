#pragma once
// Command-line parsing of the wcmps driver.
#include <optional>
#include <string>
#include <vector>

namespace wcmps::cli {

struct Options {
  std::string command;                  // run | check | plugins | version | help
  std::string scene;                    // run, check
  std::string output;                   // run: -o OUT
  std::string plugin_name;              // plugins NAME
  std::string manifest_for;             // plugins --write-manifest PLUGIN.so
  std::optional<std::string> contract;  // plugins NAME --contract PARAMETERS_JSON
  std::vector<std::string> overrides;   // --set PATH=JSON
  std::optional<int> threads;
  std::optional<double> t_end;
  std::optional<long long> max_steps;
  std::string log_level = "info";
  bool quiet = false;
  bool overwrite = false;
  std::vector<std::string> argv;  // the whole command line, for the record
};

/// Parses argv; throws InputError with a usage hint on a bad command line.
Options parse(int argc, char** argv);
/// The help text.
const char* usage();

int run_command(const Options& options);
int check_command(const Options& options);
int plugins_command(const Options& options);
int version_command();

}  // namespace wcmps::cli
