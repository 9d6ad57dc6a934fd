// Command-line parsing (see cli.hpp).
#include "cli.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/simulation/run_size.hpp"

#include <fmt/format.h>

#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace wcmps::cli {

const char* usage() {
  return "usage:\n"
         "  wcmps run SCENE.json -o OUT [--threads N] [--set PATH=JSON]... [--t-end T] [--max-steps N]\n"
         "            [--log-level trace|debug|info|warn|error] [--quiet] [--overwrite] [--max-memory SIZE]\n"
         "            [--restart latest|CHECKPOINT] [--fixed-threads]\n"
         "  wcmps check SCENE.json [--set PATH=JSON]... [--max-memory SIZE]\n"
         "  wcmps sweep SWEEP.json -o OUT [--jobs N] [--threads T] [--fixed-threads] [--max-memory SIZE] [--quiet]\n"
         "            (a scene over a grid or a list of overrides; again on the same OUT: resumes)\n"
         "  wcmps sweep SWEEP.json --check   (checks every run's scene and lists the runs)\n"
         "  wcmps plugins [NAME]\n"
         "  wcmps plugins --write-manifest PLUGIN.so   (what wcmps_add_plugin runs after a build)\n"
         "  wcmps plugins NAME --contract PARAMETERS_JSON   (checks a rheology model's contract)\n"
         "  wcmps --version\n"
         "exit codes: 0 done, 2 bad input, 3 numerical failure, 4 I/O failure, 128 + N stopped by signal N\n"
         "  (SIGINT 130, SIGTERM 143, SIGHUP 129: the run finished its step and wrote a checkpoint)\n";
}

namespace {
constexpr int threads_per_cpu_limit = 4;  // the largest oversubscription --threads accepts

[[noreturn]] void bad(const std::string& what) { throw InputError(fmt::format("command line: {}\n{}", what, usage())); }

// The option's value as a T; `accepted` says what the option takes ("an integer from 1 to 64"),
// for a number too large for T as for one out of the option's own range.
template <class T>
T number(const std::string& flag, const std::string& text, const std::string& accepted) {
  T value{};
  const char* end = text.data() + text.size();
  auto [ptr, ec] = std::from_chars(text.data(), end, value);
  const std::string shown = text.size() <= 40 ? text : text.substr(0, 40) + "...";  // a bounded message
  if (ec == std::errc::result_out_of_range && ptr == end)
    bad(fmt::format("{} {}: the number is out of range; expected {}", flag, shown, accepted));
  if (ec != std::errc() || ptr != end) bad(fmt::format("{}: expected {}, found '{}'", flag, accepted, shown));
  return value;
}
}  // namespace

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 0; i < argc; ++i) o.argv.emplace_back(argv[i]);
  if (argc < 2) bad("no command given");
  const std::string first = argv[1];
  if (first == "--version" || first == "version") {
    o.command = "version";
    return o;
  }
  if (first == "--help" || first == "-h" || first == "help") {
    o.command = "help";
    return o;
  }
  if (first != "run" && first != "check" && first != "sweep" && first != "plugins")
    bad(fmt::format("unknown command '{}'", first));
  o.command = first;
  std::vector<std::string> positional;
  for (int i = 2; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) bad(fmt::format("{} needs a value", a));
      return argv[++i];
    };
    if (a == "-o" || a == "--output")
      o.output = value();
    else if (a == "--set")
      o.overrides.push_back(value());
    else if (a == "--threads") {
      // More threads than CPUs only slows a step; thousands exhaust the thread stacks' memory.
      const int cpus = std::max(omp_get_num_procs(), 1), most = threads_per_cpu_limit * cpus;
      const int n = number<int>(a, value(),
                                fmt::format("an integer from 1 to {} ({} per CPU this process may run on, of which "
                                            "there are {})",
                                            most, threads_per_cpu_limit, cpus));
      if (n < 1) bad("--threads: expected an integer >= 1");
      if (n > most)
        bad(fmt::format("--threads {}: at most {} ({} per CPU this process may run on, of which there are {})", n, most,
                        threads_per_cpu_limit, cpus));
      o.threads = n;
    } else if (a == "--jobs" && o.command == "sweep") {
      const int cpus = std::max(omp_get_num_procs(), 1), most = threads_per_cpu_limit * cpus;
      const std::string accepted = fmt::format("an integer from 1 to {} ({} per CPU)", most, threads_per_cpu_limit);
      const int n = number<int>(a, value(), accepted);
      if (n < 1 || n > most) bad(fmt::format("--jobs: expected {}", accepted));
      o.jobs = n;
    } else if (a == "--check" && o.command == "sweep") {
      o.check_only = true;
    } else if (a == "--fixed-threads" && (o.command == "run" || o.command == "sweep")) {
      o.fixed_threads = true;
    } else if (a == "--t-end") {
      const double t = number<double>(a, value(), "a time > 0 [s]");
      if (!(t > 0) || !std::isfinite(t)) bad("--t-end: expected a time > 0 [s]");
      o.t_end = t;
    } else if (a == "--max-steps") {
      const long long n = number<long long>(a, value(), "an integer from 0 to 9223372036854775807");
      if (n < 0) bad("--max-steps: expected an integer >= 0");
      o.max_steps = n;
    } else if (a == "--restart" && o.command == "run") {
      o.restart = value();
      if (o.restart->empty()) bad("--restart: expected latest or a checkpoint file");
    } else if (a == "--max-memory") {
      const std::string text = value();
      const auto bytes = parse_memory_size(text);
      if (!bytes)
        bad(fmt::format("--max-memory: expected a size such as 8G, 512M or 1000000 (bytes), found '{}'", text));
      o.max_memory = *bytes;
    } else if (a == "--log-level") {
      o.log_level = value();
      if (o.log_level != "trace" && o.log_level != "debug" && o.log_level != "info" && o.log_level != "warn" &&
          o.log_level != "error")
        bad(fmt::format("--log-level: expected trace, debug, info, warn or error, found '{}'", o.log_level));
    } else if (a == "--quiet" || a == "-q")
      o.quiet = true;
    else if (a == "--overwrite")
      o.overwrite = true;
    else if (a == "--write-manifest" && o.command == "plugins")
      o.manifest_for = value();
    else if (a == "--contract" && o.command == "plugins")
      o.contract = value();
    else if (!a.empty() && a[0] == '-')
      bad(fmt::format("unknown option '{}'", a));
    else
      positional.push_back(a);
  }
  if (o.command == "plugins") {
    if (positional.size() > 1) bad("plugins takes at most one model name");
    if (!o.manifest_for.empty() && !positional.empty()) bad("plugins --write-manifest takes no model name");
    if (o.contract && positional.empty())
      bad("plugins --contract needs the model's name: plugins NAME --contract JSON");
    if (!positional.empty()) o.plugin_name = positional[0];
    return o;
  }
  if (positional.size() != 1)
    bad(fmt::format("{} needs exactly one {} file", o.command, o.command == "sweep" ? "sweep" : "scene"));
  o.scene = positional[0];
  if ((o.command == "run" || (o.command == "sweep" && !o.check_only)) && o.output.empty())
    bad(fmt::format("{} needs an output folder: -o OUT", o.command));
  if (o.command == "sweep" && (!o.overrides.empty() || o.t_end || o.max_steps || o.overwrite))
    bad("sweep takes its overrides, end time and step limit from the sweep file (set, max_steps); "
        "--set, --t-end, --max-steps and --overwrite are for run");
  if (o.restart && o.overwrite) bad("--restart continues the run in OUT: it cannot be combined with --overwrite");
  return o;
}

}  // namespace wcmps::cli
