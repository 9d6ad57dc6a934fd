#pragma once
// The lattice points a body fills (docs/geometry.md, "Bodies"): a point x = (k + 1/2) dl belongs to
// the body when it lies inside the shape (a box and a cylinder half-open along their axis, as
// adjacent bodies do not overlap).
#include "wcmps/scene/scene.hpp"

#include <vector>

namespace wcmps {

template <int D>
std::vector<Vec<D>> body_lattice_points(const BodySpec& body, Real spacing);

extern template std::vector<Vec<2>> body_lattice_points<2>(const BodySpec&, Real);
extern template std::vector<Vec<3>> body_lattice_points<3>(const BodySpec&, Real);

}  // namespace wcmps
