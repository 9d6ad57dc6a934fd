#pragma once
// The child processes of `wcmps sweep`: each run is `wcmps run` in a process of its own (a run
// that fails or crashes takes nothing else with it), in a process group of its own (a Ctrl-C at
// the terminal reaches the sweep, which asks each run once to stop; a SIGTERM when the sweep dies),
// its console output to a file,
// and its wall time, CPU time and peak memory measured by the kernel (wait4).
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace wcmps::cli {

/// How a child ended.
struct ChildExit {
  pid_t pid = -1;
  int exit_code = -1;      // the exit status, or 128 + the signal that killed it
  int signal = 0;          // the signal that killed it (0: it exited)
  double cpu_seconds = 0;  // user + system
  long peak_rss_kib = 0;   // its largest resident set size
};

/// Starts `executable args...` with stdout and stderr appended to `console`; returns its pid.
/// IoError naming the file or the cause when it cannot start.
pid_t start_child(const std::filesystem::path& executable, const std::vector<std::string>& args,
                  const std::filesystem::path& console);

/// A child that has ended, if any (never blocks).
std::optional<ChildExit> poll_children();

/// Asks a child to stop after its step (SIGTERM: it writes a checkpoint and exits 143).
void ask_to_stop(pid_t pid);

}  // namespace wcmps::cli
