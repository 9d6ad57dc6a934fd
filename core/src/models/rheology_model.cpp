// What every rheology model shares (see rheology_model.hpp): the destructor that anchors the
// interface in the core, and the default viscosity bound (none known).
#include "wcmps/models/rheology_model.hpp"

#include <limits>

namespace wcmps {

RheologyModel::~RheologyModel() = default;

Real RheologyModel::viscosity_bound() const noexcept { return std::numeric_limits<Real>::infinity(); }

}  // namespace wcmps
