// Test plugin: a user's rheology model loaded from a scene's plugin_paths, exactly as a user's
// own plugin would be. Rheology "user_constant": eta = viscosity * factor, with a small table
// (a default, a bounded real, a choice) so that validation and defaults through a plugin's own
// table can be checked.
#include "wcmps/plugin/plugin_api.hpp"
#include "wcmps/plugin/registry.hpp"

#include <algorithm>

namespace {

using namespace wcmps;

class UserConstant final : public RheologyModel {
 public:
  explicit UserConstant(const ParameterValues& p) : eta_(p.real("viscosity") * p.real("factor")) {}
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, eta_); }
  Real viscosity_bound() const noexcept override { return eta_; }

 private:
  Real eta_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("viscosity", "Pa s", 0.002, Range::non_negative(), "dynamic viscosity eta_0")
      .real("factor", "-", 1.0, Range::open_closed(0, 10), "multiplier of eta_0")
      .choice("flavour", {"plain", "fancy"}, "plain", "a choice, for validation tests only");
  registry.add<UserConstant>("user_constant", "constant viscosity times a factor (test plugin)", std::move(t));
}

}  // namespace

WCMPS_PLUGIN("user_rheology", "2.3.4", register_models)
