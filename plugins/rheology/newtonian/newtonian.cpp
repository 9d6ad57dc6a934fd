// Newtonian rheology: a constant viscosity eta = eta_f (Eq. ev, fluid phase).
#include "wcmps/sdk.hpp"

#include <algorithm>

namespace {

using namespace wcmps;

class Newtonian final : public RheologyModel {
 public:
  explicit Newtonian(const ParameterValues& p) : viscosity_(p.real("viscosity")) {}
  // Eq. (ev), i in Omega^f: eta_i = eta_f.
  void evaluate(const RheologyBlock& b) const noexcept override { std::fill_n(b.viscosity, b.count, viscosity_); }
  Real viscosity_bound() const noexcept override { return viscosity_; }

 private:
  Real viscosity_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("viscosity", "Pa s", std::nullopt, Range::non_negative(), "dynamic viscosity eta (water: 1e-3)");
  registry.add<Newtonian>("newtonian", "constant viscosity (Newtonian fluid)", std::move(t));
}

}  // namespace

WCMPS_PLUGIN("newtonian", "1.0.0", register_models)
