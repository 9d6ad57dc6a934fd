// Velocity profile across a channel and its error against an analytic profile (velocity_profile.hpp).
#include "wcmps/measure/velocity_profile.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

template <int D>
std::vector<ProfileBin> velocity_profile(const ParticleSet<D>& particles, const ProfileSpec& spec,
                                         const std::vector<std::uint8_t>* yielded) {
  std::vector<ProfileBin> out(spec.bins);
  std::vector<Real> sum(spec.bins, 0), yielded_count(spec.bins, 0);
  const auto& x = particles.position();
  const auto& u = particles.velocity();
  for (std::size_t i = 0; i < particles.size(); ++i) {
    if (particles.is_wall(i) || particles.phase()[i] != spec.phase) continue;
    const Real k = std::floor((x[i][spec.across] - spec.lower) / spec.bin_width);
    if (!(k >= 0 && k < static_cast<Real>(spec.bins))) continue;
    const auto b = static_cast<std::size_t>(k);
    sum[b] += u[i][spec.along];
    if (yielded) yielded_count[b] += (*yielded)[i];
    ++out[b].count;
  }
  for (std::size_t b = 0; b < spec.bins; ++b) {
    out[b].position = spec.lower + (static_cast<Real>(b) + 0.5) * spec.bin_width;
    if (out[b].count == 0) continue;
    out[b].velocity = sum[b] / static_cast<Real>(out[b].count);
    out[b].yielded_fraction = yielded_count[b] / static_cast<Real>(out[b].count);
  }
  return out;
}

ProfileError profile_error(const std::vector<ProfileBin>& profile, const HerschelBulkleyPoiseuille& exact,
                           Real bin_width, bool have_yielded) {
  ProfileError e;
  e.reference_velocity = exact.plug_velocity();
  Real sq = 0;
  std::size_t unyielded_bins = 0;
  for (const ProfileBin& b : profile) {
    if (b.count == 0) continue;
    const Real d = (b.velocity - exact.velocity(b.position)) / e.reference_velocity;
    sq += d * d;
    ++e.bins;
    if (b.yielded_fraction < 0.5) ++unyielded_bins;
  }
  e.rmse = e.bins ? std::sqrt(sq / static_cast<Real>(e.bins)) : 0;
  if (have_yielded) e.unyielded_half_width = 0.5 * static_cast<Real>(unyielded_bins) * bin_width;
  // Kinematic plug: interior bins (both neighbours non-empty) sheared less than plug_shear_fraction
  // of the largest shear rate.
  std::vector<Real> shear(profile.size(), -1);
  Real max_shear = 0;
  for (std::size_t k = 1; k + 1 < profile.size(); ++k) {
    if (profile[k - 1].count == 0 || profile[k].count == 0 || profile[k + 1].count == 0) continue;
    shear[k] = std::abs(profile[k + 1].velocity - profile[k - 1].velocity) / (2 * bin_width);
    max_shear = std::max(max_shear, shear[k]);
  }
  std::size_t plug_bins = 0;
  for (Real g : shear)
    if (g >= 0 && g < plug_shear_fraction * max_shear) ++plug_bins;
  e.plug_half_width = 0.5 * static_cast<Real>(plug_bins) * bin_width;
  return e;
}

template std::vector<ProfileBin> velocity_profile<2>(const ParticleSet<2>&, const ProfileSpec&,
                                                     const std::vector<std::uint8_t>*);
template std::vector<ProfileBin> velocity_profile<3>(const ParticleSet<3>&, const ProfileSpec&,
                                                     const std::vector<std::uint8_t>*);

}  // namespace wcmps
