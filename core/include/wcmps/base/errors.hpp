#pragma once
// Error classes and the driver's exit codes. Bad input is reported before anything is simulated;
// numerical and I/O faults at run time carry their cause to the driver, which maps them to exit codes.
#include <stdexcept>
#include <string>
#include <string_view>

namespace wcmps {

/// Process exit codes of the driver (README, "Exit codes").
enum ExitCode : int { exit_ok = 0, exit_usage = 1, exit_bad_input = 2, exit_numerical = 3, exit_io = 4 };

/// `message` as a terminal should show it: control characters other than newline and tab written
/// as \xNN (a NUL from a scene's key would end the printed line early), at most 4000 characters.
std::string printable(std::string_view message);

/// Bad input: scene file, command line, plugin. Nothing was simulated and nothing was written.
struct InputError : std::runtime_error {
  explicit InputError(std::string_view what) : std::runtime_error(printable(what)) {}
};

/// A run-time numerical fault (NaN, particle through a wall, pressure bound, time-step collapse).
struct NumericalError : std::runtime_error {
  explicit NumericalError(std::string_view what) : std::runtime_error(printable(what)) {}
};

/// A failure to write or read a file while running (disk full, permission).
struct IoError : std::runtime_error {
  explicit IoError(std::string_view what) : std::runtime_error(printable(what)) {}
};

}  // namespace wcmps
