// `wcmps --version`: version, git revision, compiler, OpenMP threads available.
#include "cli.hpp"

#include "wcmps/base/version.hpp"
#include "wcmps/plugin/fingerprint.hpp"
#include "wcmps/plugin/plugin_api.hpp"

#include <fmt/format.h>

namespace wcmps::cli {

int version_command() {
  fmt::print("wcmps {} (git {})\n", version(), git_revision());
  fmt::print("compiler: {}\n", compiler_description());
  fmt::print("plugin API: {}; build fingerprint: {}\n", WCMPS_PLUGIN_API_VERSION, host_build_fingerprint());
  fmt::print("OpenMP threads available: {}\n", available_threads());
  return 0;
}

}  // namespace wcmps::cli
