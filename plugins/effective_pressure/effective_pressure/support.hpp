#pragma once
// What the effective-pressure models of this plugin share (Sec. 3.2.1): which particles are
// granular, the candidates of the granular surface (phi_p > 0.5), the surface finder built from
// the scene, the checks of the submerged models, the smoothed pressure <p> (erratum 4), and the
// NaN written when an operator's precondition fails (so that the guards stop the run).
#include "granular_surface.hpp"

#include "wcmps/sdk.hpp"

#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace wcmps::effective_pressure {

/// The registration function of each model (one per file).
void register_static(Registry& registry);
void register_smoothed_dynamic(Registry& registry);
void register_submerged_static(Registry& registry);
void register_submerged_dynamic(Registry& registry);

/// A particle defines the granular surface where phi_p > 0.5 (Eq. h_i).
inline constexpr Real surface_volume_fraction = 0.5;

/// How <p>_i is normalised (erratum 4): by the kernel sum sum_{j!=i} W_ij (a constant pressure
/// is reproduced exactly, also where the neighbourhood is cut by a free surface) or by n0 (the
/// paper's MPS weighted average; smaller near a free surface).
enum class Normalisation { kernel_sum, n0 };

inline void add_normalisation_parameter(ParameterTable& t) {
  t.choice("normalisation", {"kernel_sum", "n0"}, "kernel_sum",
           "erratum 4: <p>_i = sum_j p_j W_ij / sum_j W_ij (kernel_sum) or / n0 (n0); j != i, ghosts included");
}
inline Normalisation read_normalisation(const ParameterValues& p) {
  return p.string("normalisation") == "n0" ? Normalisation::n0 : Normalisation::kernel_sum;
}

/// Per phase: 1 if the phase is granular.
inline std::vector<std::uint8_t> granular_phases(const std::vector<PhaseInfo>& phases) {
  std::vector<std::uint8_t> out;
  for (const PhaseInfo& ph : phases) out.push_back(ph.granular() ? 1 : 0);
  return out;
}

/// The phase index of particle i if it is a phase particle of a granular phase, else -1.
template <int D>
std::int32_t granular_phase_of(const ParticleSet<D>& ps, const std::vector<std::uint8_t>& granular,
                               std::size_t i) noexcept {
  if (ps.is_wall(i)) return -1;
  const std::int32_t k = ps.phase()[i];
  if (k < 0 || static_cast<std::size_t>(k) >= granular.size() || !granular[static_cast<std::size_t>(k)]) return -1;
  return k;
}

/// target[i] = 1 for the granular phase particles; candidate[i] = 1 for those with phi_p > 0.5
/// (candidate only when phi is given).
template <int D>
void granular_masks(const ParticleSet<D>& ps, const std::vector<std::uint8_t>& granular, std::span<const Real> phi,
                    std::vector<std::uint8_t>& target, std::vector<std::uint8_t>* candidate) {
  const std::size_t n = ps.size();
  target.assign(n, 0);
  if (candidate) candidate->assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (granular_phase_of(ps, granular, i) < 0) continue;
    target[i] = 1;
    if (candidate && phi[i] > surface_volume_fraction) (*candidate)[i] = 1;
  }
}

/// Writes NaN for every granular particle: an input was not as the contract promises (a size, the
/// grid); the NaN reaches the viscosity and the velocities, where the solver's guards report it.
template <int D>
void fail(const ParticleSet<D>& ps, const std::vector<std::uint8_t>& granular, std::span<Real> out) noexcept {
  const std::size_t n = std::min(out.size(), ps.size());
  for (std::size_t i = 0; i < n; ++i)
    if (granular_phase_of(ps, granular, i) >= 0) out[i] = std::numeric_limits<Real>::quiet_NaN();
}

/// The parameter of every model that measures a depth below the granular surface.
inline void add_depth_direction_parameter(ParameterTable& t) {
  t.optional_vector("depth_along", "-", -1, Range::any(),
                    "the direction, out of the material, along which depths below the granular surface are measured; "
                    "unset: up, -gravity (Sec. 3.2.1). For a layer parallel to an inclined bed give the bed's normal: "
                    "the depth is then the normal depth and g its component -g . n, so p' = rho_b g cos(theta) d_n, "
                    "the normal stress of a uniform layer on a slope (docs/validation.md, \"Beyond the paper's "
                    "parameters\")");
}

/// The unit direction "up" of the depths: depth_along normalised, or -gravity / |gravity| (zero
/// when gravity is zero; the finder refuses it). An InputError when depth_along is zero, not
/// finite, or not against gravity (-g . n <= 0: no weight along it).
template <int D>
Vec<D> depth_direction(const ParameterValues& p, const SceneContext<D>& scene, const std::string& model) {
  if (!p.has("depth_along") || p.json("depth_along").is_null()) {
    const Real g = scene.gravity.norm();
    return g > 0 ? Vec<D>(-scene.gravity / g) : Vec<D>::Zero();
  }
  const std::vector<Real> v = p.vector("depth_along");
  Vec<D> n;
  for (int k = 0; k < D; ++k) n[k] = v[static_cast<std::size_t>(k)];
  if (!std::isfinite(n.norm()) || !(n.norm() > 0))
    throw InputError(fmt::format("{}.depth_along: model \"{}\" expected a finite non-zero direction, found [{}]",
                                 p.path(), model, fmt::join(v, ", ")));
  n /= n.norm();
  if (!(-scene.gravity.dot(n) > 0))
    throw InputError(
        fmt::format("{}.depth_along: model \"{}\" expected a direction against gravity (-g . n > 0, "
                    "so that the material above weighs along it), found [{}] with gravity [{}]",
                    p.path(), model, fmt::join(v, ", "),
                    fmt::join(std::vector<Real>(scene.gravity.data(), scene.gravity.data() + D), ", ")));
  return n;
}

/// The surface finder for this scene, "up" along up; a direction it cannot use (zero gravity, or
/// too nearly along a short periodic axis) is an InputError naming it.
template <int D>
GranularSurface<D> make_surface_finder(const ParameterValues& p, const SceneContext<D>& scene, const std::string& model,
                                       const Vec<D>& up) {
  try {
    return GranularSurface<D>(-up, scene.spacing, scene.periodic, scene.domain_min, scene.domain_max);
  } catch (const std::invalid_argument& e) {
    throw InputError(
        fmt::format("{}: model \"{}\" needs the depth below the granular surface: {}", p.path(), model, e.what()));
  }
}

/// The submerged models need rho_g and phi0 of every granular phase and the pore fluid rho_f.
template <int D>
void require_submerged(const ParameterValues& p, const SceneContext<D>& scene, const std::string& model) {
  for (const PhaseInfo& ph : scene.phases) {
    if (!ph.granular()) continue;
    const auto missing = [&](const char* key, const char* what) {
      return InputError(
          fmt::format("{}: model \"{}\" needs {} of every granular phase; phase \"{}\" has no {} "
                      "(give grain_density and phi0 instead of the bulk density)",
                      p.path(), model, what, ph.name, key));
    };
    if (!(ph.grain_density > 0)) throw missing("grain_density", "the grain density rho_g");
    if (!(ph.phi0 > 0)) throw missing("phi0", "the initial grain volume fraction phi0");
    if (!(ph.pore_fluid_density > 0))
      throw InputError(
          fmt::format("{}: model \"{}\" is a submerged model and needs a pore fluid: phase \"{}\" has "
                      "no pore_fluid (name the fluid phase that fills its pores, or use a dry model: "
                      "static or smoothed_dynamic)",
                      p.path(), model, ph.name));
  }
}

/// out[i] = <p>_i for target[i] != 0 (erratum 4): sum over the neighbours j != i within r_e,
/// ghost walls included (their pressure is the extrapolated one). Returns false, writing nothing,
/// when a precondition of the operator fails (the core's grid or fields do not match).
template <int D>
bool smoothed_pressure(const StepContext<D>& ctx, std::span<const std::uint8_t> target, Normalisation norm,
                       std::span<Real> out) noexcept {
  try {
    const auto& ps = ctx.particles;
    if (norm == Normalisation::kernel_sum) {
      mps::smoothed<D>(ctx.grid, ps.position(), ctx.kernel, ps.pressure(), out, target);
    } else {
      mps::weighted_average<D>(ctx.grid, ps.position(), ctx.kernel, ctx.scene.n0, ps.pressure(), out, target);
    }
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

/// h_i (or h_i + top_offset) and the surface particle j of every granular particle (Eq. h_i), with the scratch of one
/// evaluation; the static and submerged models hold one each (mutable: evaluate is const). It
/// reads the volume fraction phi_p (Eq. vf), which the core computes for it.
template <int D>
class SurfaceDepth {
 public:
  /// top_offset: how far above the top candidate's centre the surface lies (0: Eq. h_i as written).
  SurfaceDepth(const ParameterValues& p, const SceneContext<D>& scene, const std::string& model, Real top_offset = 0)
      : up_(depth_direction<D>(p, scene, model)),
        finder_(make_surface_finder<D>(p, scene, model, up_)),
        top_offset_(top_offset) {}

  /// The fields it reads.
  static FieldUse fields() { return {{std::string(wcmps::fields::volume_fraction.name)}, {}}; }
  void setup(ModelSetup<D>& setup) { phi_field_ = setup.read(wcmps::fields::volume_fraction); }

  /// Finds h_i and j for the granular particles (target()); false, computing nothing, when an
  /// input does not match the particles.
  bool compute(const StepContext<D>& ctx, const std::vector<std::uint8_t>& granular) noexcept {
    const auto& ps = ctx.particles;
    phi_ = phi_field_.span();
    if (phi_.size() != ps.size()) return false;
    granular_masks(ps, granular, phi_, target_, &candidate_);
    depth_.resize(ps.size());
    surface_.resize(ps.size());
    try {
      finder_.find(ps.position(), target_, candidate_, depth_, surface_, top_offset_);
    } catch (const std::exception&) {
      return false;
    }
    return true;
  }

  /// Valid after compute() returned true: one entry per particle, set for the targets.
  std::span<const std::uint8_t> target() const noexcept { return target_; }
  std::span<const Real> phi() const noexcept { return phi_; }
  std::span<const Real> depth() const noexcept { return depth_; }
  std::span<const Index> surface() const noexcept { return surface_; }
  const GranularSurface<D>& finder() const noexcept { return finder_; }
  /// g along the depths: -gravity . up (|gravity| unless depth_along is given).
  Real g(const SceneContext<D>& scene) const noexcept { return -scene.gravity.dot(up_); }

 private:
  Vec<D> up_;
  GranularSurface<D> finder_;
  Real top_offset_ = 0;
  FieldHandle<const Real> phi_field_;
  std::span<const Real> phi_;
  std::vector<std::uint8_t> target_, candidate_;
  std::vector<Real> depth_;
  std::vector<Index> surface_;
};

}  // namespace wcmps::effective_pressure
