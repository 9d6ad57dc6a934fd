// The OpenMP spin count of `wcmps run` (see wait_policy.hpp).
#include "wait_policy.hpp"

#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace wcmps::cli {

namespace {
constexpr const char* marker = "WCMPS_SPIN_COUNT_SET";  // set by the driver: it does not start itself twice
}

void apply_wait_policy(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "run") != 0) return;
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT") || std::getenv(marker)) return;
  if (::setenv("GOMP_SPINCOUNT", default_spin_count, 1) != 0 || ::setenv(marker, "1", 1) != 0) return;
  ::execv("/proc/self/exe", argv);  // returns only on failure: the run goes on with libgomp's default
  ::unsetenv("GOMP_SPINCOUNT");
}

const char* wait_policy_description() {
  static const std::string text = [] {
    const char* policy = std::getenv("OMP_WAIT_POLICY");
    const char* spin = std::getenv("GOMP_SPINCOUNT");
    const bool ours = std::getenv(marker) != nullptr;
    std::string t;
    if (policy) t += std::string("OMP_WAIT_POLICY=") + policy;
    if (spin) t += (t.empty() ? "" : ", ") + std::string("GOMP_SPINCOUNT=") + spin;
    if (t.empty()) return std::string("libgomp's default wait policy");
    return t + (ours && spin && !policy ? " (wcmps's default)" : " (from the environment)");
  }();
  return text.c_str();
}

}  // namespace wcmps::cli
