#pragma once
// The plugin ABI. Each plugin shared object exports one C-linkage function, wcmps_plugin_entry,
// returning a descriptor. The loader reads api_version and fingerprint first and refuses the
// plugin on any mismatch before it calls anything else; then it calls register_models with the
// host's registry (a plugin never touches host globals).
#include "wcmps/plugin/fingerprint.hpp"

#include <cstdint>

// std::isfinite must keep working for the run-time NaN guards, in the core and in every plugin.
#if defined(__FAST_MATH__)
#error "wcmps and its plugins must not be built with -ffast-math or -Ofast (the NaN guards would go blind)"
#endif

/// Bumped whenever the descriptor, the registry or a model interface changes incompatibly.
#define WCMPS_PLUGIN_API_VERSION 7u

namespace wcmps {
class Registry;
}

extern "C" {
/// What a plugin hands the host. The first member is the API version in every version.
struct wcmps_plugin_descriptor {
  std::uint32_t api_version;
  const char* fingerprint;
  const char* name;
  const char* version;
  void (*register_models)(wcmps::Registry& registry);
};
typedef const wcmps_plugin_descriptor* (*wcmps_plugin_entry_fn)();
}

#define WCMPS_PLUGIN_ENTRY_SYMBOL "wcmps_plugin_entry"

/// Defines the plugin's entry point. Use once per plugin shared object:
///   WCMPS_PLUGIN("newtonian", "1.0.0", register_models)
#define WCMPS_PLUGIN(NAME, VERSION, REGISTER_FN)                                                                      \
  extern "C" __attribute__((visibility("default"))) const wcmps_plugin_descriptor* wcmps_plugin_entry() {             \
    static const wcmps_plugin_descriptor descriptor{WCMPS_PLUGIN_API_VERSION, WCMPS_BUILD_FINGERPRINT, NAME, VERSION, \
                                                    &REGISTER_FN};                                                    \
    return &descriptor;                                                                                               \
  }
