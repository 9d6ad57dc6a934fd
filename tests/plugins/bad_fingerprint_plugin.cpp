// Test plugin: the right plugin API version but a build fingerprint of another build (another
// compiler, Eigen, nlohmann-json and scalar type). The loader must refuse it, naming both
// fingerprints, before it calls register_models.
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
  registry.add<NeverRegistered>("bad_fingerprint_model", "must never be registered", ParameterTable{});
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const wcmps_plugin_descriptor* wcmps_plugin_entry() {
  static const wcmps_plugin_descriptor descriptor{WCMPS_PLUGIN_API_VERSION, WCMPS_TEST_BAD_FINGERPRINT,
                                                  "bad_fingerprint", "0.0.1", &register_models};
  return &descriptor;
}
