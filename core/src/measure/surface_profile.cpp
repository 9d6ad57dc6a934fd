// The free-surface profile of a granular body (surface_profile.hpp).
#include "wcmps/measure/surface_profile.hpp"

#include <cmath>
#include <limits>
#include <map>

namespace wcmps {

template <int D>
std::vector<SurfacePoint> surface_profile(const ParticleSet<D>& particles, std::span<const std::size_t> members,
                                          int axis, Real origin, Real base, Real spacing) {
  std::map<long long, Real> top;  // column -> highest particle centre
  for (std::size_t i : members) {
    const Vec<D>& x = particles.position()[i];
    const auto column = static_cast<long long>(std::floor((x[axis] - origin) / spacing));
    auto [it, fresh] = top.emplace(column, x[D - 1]);
    if (!fresh) it->second = std::max(it->second, x[D - 1]);
  }
  std::vector<SurfacePoint> out;
  out.reserve(top.size());
  for (const auto& [column, y] : top)
    out.push_back({(static_cast<Real>(column) + 0.5) * spacing, y + 0.5 * spacing - base});
  return out;
}

Real profile_area(const std::vector<SurfacePoint>& profile, Real spacing) noexcept {
  Real a = 0;
  for (const SurfacePoint& p : profile) a += p.h * spacing;
  return a;
}

template std::vector<SurfacePoint> surface_profile<2>(const ParticleSet<2>&, std::span<const std::size_t>, int, Real,
                                                      Real, Real);
template std::vector<SurfacePoint> surface_profile<3>(const ParticleSet<3>&, std::span<const std::size_t>, int, Real,
                                                      Real, Real);

}  // namespace wcmps
