// Test plugin: a well-formed plugin built "for another plugin API version". The entry point is
// written by hand (not through WCMPS_PLUGIN) so that it can return api_version 999; the loader
// must refuse it before it calls register_models, so the model below must never be registered.
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"

#include "test_plugin_constants.hpp"

#include <algorithm>

namespace {

using namespace wcmps;

class NeverRegistered final : public RheologyModel {
 public:
  explicit NeverRegistered(const ParameterValues&) {}
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, 1.0); }
};

void register_models(Registry& registry) {
  registry.add<NeverRegistered>("bad_api_model", "must never be registered", ParameterTable{});
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const wcmps_plugin_descriptor* wcmps_plugin_entry() {
  static const wcmps_plugin_descriptor descriptor{WCMPS_TEST_BAD_API_VERSION, WCMPS_BUILD_FINGERPRINT,
                                                  "bad_api_version", "0.0.1", &register_models};
  return &descriptor;
}
