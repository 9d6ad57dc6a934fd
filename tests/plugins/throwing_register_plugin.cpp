// Test plugin: passes every check of the loader, then its register function registers one model
// and throws. The loader reports this as bad input naming the plugin file (see the
// test in tests/unit/plugin/test_loader.cpp).
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace {

using namespace wcmps;

class Half final : public RheologyModel {
 public:
  explicit Half(const ParameterValues&) {}
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, 0.5); }
};

void register_models(Registry& registry) {
  registry.add<Half>("half_registered", "registered before the plugin's register function throws", ParameterTable{});
  throw std::runtime_error("throwing_register_plugin: register_models failed on purpose");
}

}  // namespace

WCMPS_PLUGIN("throwing_register", "0.0.1", register_models)
