// Version information (see version.hpp).
#include "wcmps/base/version.hpp"

#include <fmt/format.h>
#include <omp.h>

namespace wcmps {

const char* version() { return WCMPS_VERSION; }
const char* git_revision() { return WCMPS_GIT_REVISION; }

std::string compiler_description() {
#if defined(__clang__)
  return fmt::format("clang {}.{}.{}", __clang_major__, __clang_minor__, __clang_patchlevel__);
#elif defined(__GNUC__)
  return fmt::format("gcc {}.{}.{}", __GNUC__, __GNUC_MINOR__, __GNUC_PATCHLEVEL__);
#else
  return "unknown compiler";
#endif
}

int available_threads() { return omp_get_max_threads(); }

}  // namespace wcmps
