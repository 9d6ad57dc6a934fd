#pragma once
// Effective-pressure models (Sec. 3.2.1): the normal stress p' that sets the yield stress of the
// granular phase. Called once per step for the whole particle set (the model loops over blocks).
#include "wcmps/models/field_use.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/models/model_setup.hpp"

#include <span>

namespace wcmps {

template <int D>
class EffectivePressureModel {
 public:
  virtual ~EffectivePressureModel();
  /// The fields the model reads besides the core ones (e.g. "volume_fraction"); it writes
  /// "effective_pressure" (the core hands it that field as `out`).
  virtual FieldUse fields() const { return {}; }
  /// Once the particles exist: take the handles of the declared fields.
  virtual void setup(ModelSetup<D>& setup) { (void)setup; }
  /// Writes p'_i for every granular particle i into out (out has one entry per particle; other
  /// entries are left as they are). Gather-only; noexcept.
  virtual void evaluate(const StepContext<D>& ctx, std::span<Real> out) const noexcept = 0;
};

extern template class EffectivePressureModel<2>;
extern template class EffectivePressureModel<3>;

}  // namespace wcmps
