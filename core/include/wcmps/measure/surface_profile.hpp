#pragma once
// The free-surface profile h(x) of a granular body (issue "Granular collapse"): in columns one
// particle spacing wide along the flow axis, the top of the highest particle of the body (its
// centre plus half a spacing) above the bed. In 3-D the columns span the cross-flow axis.
#include "wcmps/particles/particle_set.hpp"

#include <span>
#include <vector>

namespace wcmps {

struct SurfacePoint {
  Real x = 0;  // column centre, measured from the origin along the flow axis [m]
  Real h = 0;  // surface height above the base [m]
};

/// h(x) of the particles `members` (indices into particles): columns [origin + k dl, origin + (k+1) dl),
/// h = max(height) + dl/2 - base, heights along the last axis; only columns that hold a particle.
template <int D>
std::vector<SurfacePoint> surface_profile(const ParticleSet<D>& particles, std::span<const std::size_t> members,
                                          int axis, Real origin, Real base, Real spacing);

/// The area under the profile, sum h dl (2-D: the body's area in the plane) [m^2].
Real profile_area(const std::vector<SurfacePoint>& profile, Real spacing) noexcept;

extern template std::vector<SurfacePoint> surface_profile<2>(const ParticleSet<2>&, std::span<const std::size_t>, int,
                                                             Real, Real, Real);
extern template std::vector<SurfacePoint> surface_profile<3>(const ParticleSet<3>&, std::span<const std::size_t>, int,
                                                             Real, Real, Real);

}  // namespace wcmps
