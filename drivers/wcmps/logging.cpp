// Logging set-up (see logging.hpp).
#include "logging.hpp"

#include "wcmps/base/errors.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <fmt/format.h>

namespace wcmps::cli {

void setup_console_logging(const std::string& level, bool quiet) {
  spdlog::sink_ptr console;
  if (isatty(STDOUT_FILENO))
    console = std::make_shared<spdlog::sinks::stdout_color_sink_mt>();
  else
    console = std::make_shared<spdlog::sinks::stdout_sink_mt>();
  console->set_level(quiet ? spdlog::level::warn : spdlog::level::from_str(level));
  auto logger = std::make_shared<spdlog::logger>("wcmps", console);
  logger->set_level(spdlog::level::from_str(level));
  logger->set_pattern("[%H:%M:%S.%e] [%^%l%$] %v");
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

void add_log_file(const std::filesystem::path& file, bool append) {
  try {
    auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), !append);
    sink->set_level(spdlog::default_logger()->level());
    sink->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
    spdlog::default_logger()->sinks().push_back(sink);
  } catch (const spdlog::spdlog_ex& e) {
    throw IoError(fmt::format("{}: cannot be written: {}", file.string(), e.what()));
  }
}

}  // namespace wcmps::cli
