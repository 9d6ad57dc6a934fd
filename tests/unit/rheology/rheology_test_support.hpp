#pragma once
// Helpers of the rheology tests: the built-in plugins loaded through the real loader, a model
// built from JSON parameters exactly as a scene builds it, and one- or many-particle evaluation.
#include <doctest/doctest.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/plugin_test_support.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/models/rheology_model.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"

namespace wcmps::testing {

/// Where a phase's rheology sits in a scene; errors of the models name keys below it.
inline constexpr const char* rheology_path = "phases[0].rheology";

/// Every built-in plugin of WCMPS_PLUGIN_DIR, loaded by the real loader into a fresh registry.
struct BuiltinRheologies {
  Registry registry;
  PluginLoader loader{registry};
  BuiltinRheologies() { loader.load_directory(WCMPS_PLUGIN_DIR); }

  /// Validates `parameters` with the model's table (as the scene does) and builds the model.
  std::unique_ptr<RheologyModel> make(const std::string& model, const Json& parameters) const {
    const ModelEntry& entry = registry.find(ModelKind::rheology, model);
    const ParameterValues values = entry.parameters.validate(parameters, rheology_path, "test.json", 2);
    REQUIRE(entry.factories);
    auto built = entry.create<ModelKind::rheology, 2>(values, SceneContext<2>{});
    REQUIRE(built);
    return built;
  }
  /// The InputError text of validating and building the model ("" and a failed check if none).
  std::string error_of(const std::string& model, const Json& parameters) const {
    return input_error_of([&] { (void)make(model, parameters); });
  }
};

/// The outputs of one particle.
struct RheologyPoint {
  Real viscosity = std::numeric_limits<Real>::quiet_NaN();
  Real yield_stress = std::numeric_limits<Real>::quiet_NaN();
  std::uint8_t yielded = 7;  // 0 or 1 once the model wrote it
};

/// Evaluates one particle with ||E'|| = s and p' = p (p' always passed, yield stress and the
/// yielded flag asked for).
inline RheologyPoint evaluate_one(const RheologyModel& model, Real s, Real p) {
  RheologyPoint out;
  RheologyBlock b;
  b.count = 1;
  b.strain_rate_norm = &s;
  b.effective_pressure = &p;
  b.viscosity = &out.viscosity;
  b.yield_stress = &out.yield_stress;
  b.yielded = &out.yielded;
  model.evaluate(b);
  return out;
}

/// The shear stress 2 eta ||E'|| of simple shear (tau_xy = eta du/dy, ||E'|| = |du/dy| / 2).
inline Real shear_stress(const RheologyModel& model, Real s, Real p) {
  return 2.0 * evaluate_one(model, s, p).viscosity * s;
}

/// |a - b| / |b|.
inline double relative_error(long double a, long double b) {
  return static_cast<double>(std::fabs(a - b) / std::fabs(b));
}

/// s = 10^k for k = lo..hi, `per_decade` points per decade (the last is 10^hi).
inline std::vector<Real> decades(int lo, int hi, int per_decade = 1) {
  std::vector<Real> out;
  for (int k = lo * per_decade; k <= hi * per_decade; ++k)
    out.push_back(std::pow(10.0, static_cast<Real>(k) / per_decade));
  return out;
}

}  // namespace wcmps::testing
