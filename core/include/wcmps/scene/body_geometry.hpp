#pragma once
// What the scene knows of a body's shape without the lattice (docs/geometry.md, "Bodies"): its
// bounding box (the body must lie in the domain) and its volume (the run's size is estimated from
// it before anything is generated).
#include "wcmps/scene/scene.hpp"

#include <vector>

namespace wcmps {

/// The body's bounding box in D dimensions: {lower corner, upper corner}.
struct BodyExtent {
  std::vector<Real> lower, upper;
};
BodyExtent body_extent(const BodySpec& body, int dimension);

/// The body's volume (its area in 2-D) [m^D] and its surface (its perimeter in 2-D) [m^(D-1)].
Real body_volume(const BodySpec& body, int dimension);
Real body_surface(const BodySpec& body, int dimension);

}  // namespace wcmps
