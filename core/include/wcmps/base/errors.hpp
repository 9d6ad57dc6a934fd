#pragma once
// Error classes and the driver's exit codes. Bad input is reported before anything is simulated;
// numerical and I/O faults at run time carry their cause to the driver, which maps them to exit codes.
#include <stdexcept>
#include <string>

namespace wcmps {

/// Process exit codes of the driver (README, "Exit codes").
enum ExitCode : int { exit_ok = 0, exit_usage = 1, exit_bad_input = 2, exit_numerical = 3, exit_io = 4 };

/// Bad input: scene file, command line, plugin. Nothing was simulated and nothing was written.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A run-time numerical fault (NaN, particle through a wall, pressure bound, time-step collapse).
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A failure to write or read a file while running (disk full, permission).
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace wcmps
