// An out-of-tree rheology plugin: the Cross model of a shear-thinning fluid,
//   eta(gdot) = eta_inf + (eta_0 - eta_inf) / (1 + (K gdot)^n),   gdot = 2 ||E'||
// (in simple shear ||E'|| = |du/dy| / 2, so gdot is the shear rate), with the zero-shear
// viscosity eta_0, the infinite-shear viscosity eta_inf <= eta_0, the time constant K [s] and the
// rate index n. Built against an installed wcmps with find_package(wcmps) and wcmps_add_plugin
// (CMakeLists.txt beside this file); a scene names the folder of libcross_rheology.so in its
// plugin_paths and the model as "cross" (scene.json).
#include "wcmps/sdk.hpp"

#include <algorithm>
#include <cmath>

namespace {

using namespace wcmps;

class Cross final : public RheologyModel {
 public:
  explicit Cross(const ParameterValues& p)
      : eta_0_(p.real("eta_0")), eta_inf_(p.real("eta_inf")), k_(p.real("time_constant")), n_(p.real("rate_index")) {
    // A rule across two keys of numbers, which a parameter table does not state: an InputError
    // names the key's place in the scene.
    if (!(eta_inf_ <= eta_0_))
      throw InputError(
          fmt::format("{}.eta_inf: expected at most eta_0 = {} Pa s (the Cross model thins with the "
                      "shear rate), found {}",
                      p.path(), eta_0_, eta_inf_));
  }

  // Called once per block of particles of the phase, from several threads at once: const, noexcept,
  // and each call writes only its own block.
  void evaluate(const RheologyBlock& b) const noexcept override {
    for (std::size_t i = 0; i < b.count; ++i) {
      const Real gdot = 2.0 * b.strain_rate_norm[i];
      b.viscosity[i] = eta_inf_ + (eta_0_ - eta_inf_) / (1.0 + std::pow(k_ * gdot, n_));
    }
  }

  // The core computes ||E'|| only for models that read it.
  FieldUse fields() const override { return {{std::string(fields::strain_rate.name)}, {}}; }

  // The largest viscosity the model gives (at rest), for the viscous time-step limit and for the
  // choice of implicit viscosity.
  Real viscosity_bound() const noexcept override { return eta_0_; }

 private:
  Real eta_0_, eta_inf_, k_, n_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  t.real("eta_0", "Pa s", std::nullopt, Range::positive(), "zero-shear viscosity")
      .real("eta_inf", "Pa s", 0.0, Range::non_negative(), "infinite-shear viscosity, at most eta_0")
      .real("time_constant", "s", std::nullopt, Range::positive(), "time constant K of (K gdot)^n")
      .real("rate_index", "-", 1.0, Range::open_closed(0, 2), "rate index n of (K gdot)^n");
  registry.add<Cross>("cross", "Cross model of a shear-thinning fluid (example plugin, out of tree)", std::move(t));
}

}  // namespace

WCMPS_PLUGIN("cross_rheology", "1.0.0", register_models)
