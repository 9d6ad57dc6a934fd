// The free-surface profile of a granular body (surface_profile.hpp).
#include "wcmps/measure/surface_profile.hpp"

#include <algorithm>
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

std::vector<SurfacePoint> smoothed_surface(const std::vector<SurfacePoint>& profile, int half_window, Real spacing) {
  std::vector<SurfacePoint> out;
  out.reserve(profile.size());
  std::vector<Real> window;
  const Real reach = (half_window + 0.5) * spacing;  // columns are spacing apart: |x_k - x| <= half_window dl
  const std::size_t n = profile.size();
  for (std::size_t i = 0; i < n; ++i) {
    // The columns within reach on each side (the profile is in x order); the window is symmetric:
    // as many on each side as the shorter side has, so an end column is its own.
    std::size_t left = 0, right = 0;
    while (left < i && profile[i - left - 1].x >= profile[i].x - reach) ++left;
    while (i + right + 1 < n && profile[i + right + 1].x <= profile[i].x + reach) ++right;
    const std::size_t m = std::min(left, right);
    window.clear();
    for (std::size_t k = i - m; k <= i + m; ++k) window.push_back(profile[k].h);
    const auto middle = window.begin() + static_cast<std::ptrdiff_t>(m);
    std::nth_element(window.begin(), middle, window.end());
    out.push_back({profile[i].x, *middle});
  }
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

namespace {
// h(x) of a profile: linear between its points, its first height behind the first, 0 past the last.
Real height_at(const std::vector<SurfacePoint>& p, Real x) noexcept {
  if (x <= p.front().x) return p.front().h;
  if (x > p.back().x) return 0;
  std::size_t k = 1;
  while (k < p.size() && p[k].x < x) ++k;
  if (k == p.size()) return p.back().h;
  const SurfacePoint &a = p[k - 1], &b = p[k];
  return b.x > a.x ? a.h + (b.h - a.h) * (x - a.x) / (b.x - a.x) : b.h;
}
}  // namespace

Real profile_rmse(const std::vector<SurfacePoint>& profile, const std::vector<SurfacePoint>& reference) noexcept {
  if (profile.empty() || reference.empty()) return std::numeric_limits<Real>::quiet_NaN();
  Real sum = 0;
  for (const auto* points : {&reference, &profile})
    for (const SurfacePoint& point : *points) {
      const Real d = height_at(profile, point.x) - height_at(reference, point.x);
      sum += d * d;
    }
  return std::sqrt(sum / static_cast<Real>(reference.size() + profile.size()));
}

}  // namespace wcmps
