#pragma once
// The velocity profile of a phase across a channel: the velocity along one axis averaged over the
// particles in bins across another (one particle spacing wide by default), with the fraction of
// yielded particles per bin, and its error against an analytic profile (Poiseuille validation).
#include "wcmps/measure/herschel_bulkley_poiseuille.hpp"
#include "wcmps/particles/particle_set.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace wcmps {

struct ProfileBin {
  Real position = 0;          // bin centre along the across axis [m]
  Real velocity = 0;          // mean velocity along the flow axis [m/s]; 0 for an empty bin
  Real yielded_fraction = 0;  // share of the bin's particles with ||tau|| > tau_y (0 when not computed)
  std::size_t count = 0;      // particles in the bin
};

struct ProfileSpec {
  int phase = 0;
  int along = 0;       // the flow axis
  int across = 1;      // the axis of the bins
  Real lower = 0;      // first bin edge [m]
  Real bin_width = 0;  // [m]
  std::size_t bins = 0;
};

/// Bins the phase's particles (walls excluded). yielded: the per-particle flag field, or null.
template <int D>
std::vector<ProfileBin> velocity_profile(const ParticleSet<D>& particles, const ProfileSpec& spec,
                                         const std::vector<std::uint8_t>* yielded);

/// Error of a measured profile against an analytic one.
struct ProfileError {
  Real rmse = 0;                             // RMS over the non-empty bins of (u - u_exact) / u0
  Real reference_velocity = 0;               // u0: the analytic plug (centre-line) velocity
  std::size_t bins = 0;                      // non-empty bins compared
  Real plug_half_width = 0;                  // kinematic: half the width of the unsheared bins (see below)
  std::optional<Real> unyielded_half_width;  // half the width of the bins with yielded_fraction < 1/2
};

/// A bin is unsheared where its shear rate |du/dy| (central difference of the bin means) is below
/// this fraction of the profile's largest: the plug of the kinematic measure. For the Bingham
/// solution the shear rate grows as f_p (|y| - y0) / eta_0 beyond the yield line, so the measure
/// places the yield line within plug_shear_fraction (h - y0) of y0.
inline constexpr Real plug_shear_fraction = 0.01;

/// Compares with the Bingham solution; the unyielded width only when yielded fractions were measured.
ProfileError profile_error(const std::vector<ProfileBin>& profile, const HerschelBulkleyPoiseuille& exact,
                           Real bin_width, bool have_yielded);

extern template std::vector<ProfileBin> velocity_profile<2>(const ParticleSet<2>&, const ProfileSpec&,
                                                            const std::vector<std::uint8_t>*);
extern template std::vector<ProfileBin> velocity_profile<3>(const ParticleSet<3>&, const ProfileSpec&,
                                                            const std::vector<std::uint8_t>*);

}  // namespace wcmps
