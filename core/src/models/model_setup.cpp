// What a model gets at set-up (see model_setup.hpp), instantiated in the core for both dimensions.
#include "wcmps/models/model_setup.hpp"

namespace wcmps {

template class ModelSetup<2>;
template class ModelSetup<3>;

}  // namespace wcmps
