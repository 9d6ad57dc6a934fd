#pragma once
// The graceful stop (docs/robustness.md, "Stopping a run"): SIGINT, SIGTERM and SIGHUP ask the
// run to stop after its current step (it then writes the end-of-run files and a checkpoint, logs
// the cause and exits 128 + the signal); a second signal removes the temporary files being
// written and ends the process at once, with the same exit code.
#include <atomic>

namespace wcmps::cli {

/// Installs the handlers (once per process).
void install_stop_handlers();
/// The signal asked to stop the run (0: none yet).
const std::atomic<int>& stop_signal();
/// The signal's name, "SIGINT", "SIGTERM", "SIGHUP".
const char* signal_name(int signal);

}  // namespace wcmps::cli
