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

/// The profile without the one-column teeth of a disordered surface (a grain standing on the
/// others, a gap between two): each column's h is the median of the column tops within
/// half_window columns on either side (|x_k - x| <= half_window dl; only columns that hold a
/// particle), the window cut to the same number of columns on both sides, so that an end column
/// (the front's tip, the back wall) keeps its own height. A single column that stands out, up or
/// down, takes its neighbours' height whatever its size; a monotone stretch (a step, a slope) is
/// kept as it is. Its resolution along the flow is (2 half_window + 1) dl.
std::vector<SurfacePoint> smoothed_surface(const std::vector<SurfacePoint>& profile, int half_window, Real spacing);

/// The width of the collapse recorder's smoothed surface (profiles/, h_smooth): 2 columns either side.
inline constexpr int surface_smoothing_half_window = 2;

/// The area under the profile, sum h dl (2-D: the body's area in the plane) [m^2].
Real profile_area(const std::vector<SurfacePoint>& profile, Real spacing) noexcept;

/// The RMSE of h(x) of `profile` against `reference` over the points of both (docs/sweep.md,
/// surface_rmse_vs_finest): each profile (sorted by x from the back of the body) linear between its
/// points, its first height held behind its first point (columns of another spacing start elsewhere)
/// and 0 past its last (a longer or shorter deposit counts); NaN when either is empty.
Real profile_rmse(const std::vector<SurfacePoint>& profile, const std::vector<SurfacePoint>& reference) noexcept;

extern template std::vector<SurfacePoint> surface_profile<2>(const ParticleSet<2>&, std::span<const std::size_t>, int,
                                                             Real, Real, Real);
extern template std::vector<SurfacePoint> surface_profile<3>(const ParticleSet<3>&, std::span<const std::size_t>, int,
                                                             Real, Real, Real);

}  // namespace wcmps
