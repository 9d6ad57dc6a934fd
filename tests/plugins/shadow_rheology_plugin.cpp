// Test plugin: registers rheology models under names other plugins already use ("newtonian" of
// the built-in plugin, "user_constant" of user_rheology_plugin) to test the shadowing rule: the
// first registration of a name wins, later ones are recorded in Registry::shadowed(). Its
// "newtonian" has the built-in's table, so a scene that picks it up still validates and runs.
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"

#include <algorithm>

namespace {

using namespace wcmps;

class ShadowConstant final : public RheologyModel {
 public:
  explicit ShadowConstant(const ParameterValues& p) : eta_(p.real("viscosity")) {}
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, eta_); }
  Real viscosity_bound() const noexcept override { return eta_; }

 private:
  Real eta_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("viscosity", "Pa s", std::nullopt, Range::non_negative(), "dynamic viscosity eta");
  registry.add<ShadowConstant>("newtonian", "shadow copy of newtonian (test plugin)", t);
  registry.add<ShadowConstant>("user_constant", "shadow copy of user_constant (test plugin)", t);
}

}  // namespace

WCMPS_PLUGIN("shadow_rheology", "0.9.0", register_models)
