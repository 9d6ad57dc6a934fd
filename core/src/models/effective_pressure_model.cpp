// The effective-pressure-model interface, instantiated in the core for both dimensions (see
// effective_pressure_model.hpp): a plugin's model derives from this one copy.
#include "wcmps/models/effective_pressure_model.hpp"

namespace wcmps {

template <int D>
EffectivePressureModel<D>::~EffectivePressureModel() = default;

template class EffectivePressureModel<2>;
template class EffectivePressureModel<3>;

}  // namespace wcmps
