#pragma once
// Effective-pressure models (Sec. 3.3.1): the normal stress p' that sets the yield stress of the
// granular phase. Called once per step for the whole particle set (the model loops over blocks).
#include "wcmps/models/model_context.hpp"

#include <span>
#include <string>
#include <vector>

namespace wcmps {

template <int D>
class EffectivePressureModel {
 public:
  virtual ~EffectivePressureModel() = default;
  /// Writes p'_i for every granular particle i into out (out has one entry per particle; other
  /// entries are left as they are). Gather-only; noexcept.
  virtual void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept = 0;
  /// Particle fields the model needs the core to compute first ("volume_fraction", ...).
  virtual std::vector<std::string> required_fields() const { return {}; }
};

}  // namespace wcmps
