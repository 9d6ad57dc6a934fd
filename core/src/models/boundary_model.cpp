// The boundary-model interface, instantiated in the core for both dimensions (see
// boundary_model.hpp): a plugin's model derives from this one copy.
#include "wcmps/models/boundary_model.hpp"

namespace wcmps {

template <int D>
BoundaryModel<D>::~BoundaryModel() = default;

template class BoundaryModel<2>;
template class BoundaryModel<3>;

}  // namespace wcmps
