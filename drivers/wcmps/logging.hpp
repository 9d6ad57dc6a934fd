#pragma once
// Console and file logging of the driver (spdlog).
#include <filesystem>
#include <string>

namespace wcmps::cli {

/// Console logger at the given level ("warn" when quiet). Colour only on a terminal; never a carriage return.
void setup_console_logging(const std::string& level, bool quiet);
/// Adds OUT/log.txt (every message at the chosen level or above) to the logger; `append` (a
/// restart) keeps what the earlier part of the run logged.
void add_log_file(const std::filesystem::path& file, bool append = false);

}  // namespace wcmps::cli
