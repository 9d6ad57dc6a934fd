#pragma once
// The divergence of the shear stress, (div tau)_i, by the paper's three operators (Sec. 3.3.2):
//   I   target_viscosity  (Eq. SS1): eta_i lap u + (grad u + grad u^T) grad eta - (div u) grad eta
//   II  harmonic_mean     (Eq. SS2): 4D/(lambda n0) sum eta_i eta_j/(eta_i+eta_j) (u_j - u_i) W_ij
//   III stress_divergence (Eq. SS3): tau_i = D/n0 sum eta_ij W/r^2 (u_ij x r_ij + r_ij x u_ij),
//                                     then (D/n0) sum (tau_j - tau_i) r_ij / r^2 W_ij
// Wall (ghost) particles carry no viscosity of their own: a pair (i, ghost j) uses eta_j = eta_i.
// Operator II may weigh each pair by the corrected Laplacian's factor (ViscousInput::pair_factor).
// Operator II also takes a scaled wall coupling (WallCouplingScale): the hook of a wall law (the
// wall plugin's Coulomb friction) may scale particle i's couplings with some ghosts; the other
// operators refuse it.
#include "wcmps/base/options.hpp"
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace wcmps {

/// Half the harmonic-mean interaction viscosity of Eq. (SS2): eta_i eta_j / (eta_i + eta_j)
/// (0 when both are 0). The pair viscosity of the paper is twice this.
inline Real pair_viscosity(Real eta_i, Real eta_j) noexcept {
  return eta_i + eta_j > 0 ? eta_i * eta_j / (eta_i + eta_j) : Real(0);
}

/// A per-particle scale of the viscous coupling with some ghosts (operator II, explicit and
/// implicit): the coupling c_ig of particle i with a ghost g that has scaled[g] != 0 is multiplied
/// by scale[i] where scale[i] >= 0; where scale[i] < 0 it is left as it is. A wall law sets the
/// scale after the viscosity of the step is known (a step hook), so that, e.g., the wall's shear
/// stress on i stays below a limit. Both spans are indexed by particle.
struct WallCouplingScale {
  std::span<const Real> scale;
  std::span<const std::uint8_t> scaled;
  /// Whether the coupling of particle i with ghost g is scaled.
  bool applies(std::size_t i, std::size_t g) const noexcept { return scaled[g] && scale[i] >= 0; }
};

/// The sums over particle i's scaled ghost couplings.
template <int D>
struct ScaledCoupling {
  Real coupling = 0;             // sum c_ig
  Vec<D> flux = Vec<D>::Zero();  // sum c_ig u_g
};

template <int D>
struct ViscousInput {
  const mps::CellGrid<D>& grid;
  std::span<const Vec<D>> position;
  std::span<const Vec<D>> velocity;
  std::span<const Real> viscosity;  // eta_i (phase particles; ignored for walls)
  std::span<const std::uint8_t> is_wall;
  const mps::Kernel& kernel;
  Real n0 = 0;
  Real lambda = 0;
  const WallCouplingScale* wall_scale = nullptr;  // a wall law's scaled couplings (operator II only); null: none
  // numerics.viscous_laplacian: corrected: each particle's A_i (mps::laplacian_correction; operator II
  // only); empty: Eq. (SS2) as the paper has it.
  std::span<const Mat<D>> laplacian_correction{};

  /// The factor of pair (i, j) at offset d, distance r: 1 for Eq. (SS2); with the corrected Laplacian
  /// e . (A_i + A_j) e / 2, e = d / r (symmetric in i and j; a ghost j takes A_i, as it takes eta_i).
  Real pair_factor(std::size_t i, std::size_t j, const Vec<D>& d, Real r) const noexcept {
    if (laplacian_correction.empty()) return 1;
    const Vec<D> e = d / r;
    const Real fi = e.dot(laplacian_correction[i] * e);
    return is_wall[j] ? fi : Real(0.5) * (fi + e.dot(laplacian_correction[j] * e));
  }
};

/// One pair's term of Eq. (SS2) for phase particle i (viscosity eta_i) and neighbour j at offset d,
/// distance r, w = W(r_ij): eta_ij (u_j - u_i) w f_ij is added to `sum` (f_ij: the pair factor), or,
/// for a ghost whose coupling a wall law scales, c_ig = c eta_ij w f_ij and c_ig u_g to `scaled`.
template <int D>
void harmonic_mean_pair(const ViscousInput<D>& in, std::size_t i, Real eta_i, std::size_t j, const Vec<D>& d, Real r,
                        Real w, Real c, Vec<D>& sum, ScaledCoupling<D>& scaled) noexcept {
  const Real eta_j = in.is_wall[j] ? eta_i : in.viscosity[j];
  const Real wf = w * in.pair_factor(i, j, d, r);
  if (in.is_wall[j] && in.wall_scale && in.wall_scale->applies(i, j)) {
    const Real c_ig = c * pair_viscosity(eta_i, eta_j) * wf;
    scaled.coupling += c_ig;
    scaled.flux += c_ig * in.velocity[j];
    return;
  }
  sum += pair_viscosity(eta_i, eta_j) * (in.velocity[j] - in.velocity[i]) * wf;
}

/// Eq. (SS2) for particle i from its pair sums: c sum, plus s_i sum_g c_ig (u_g - u_i) for the scaled ghosts.
template <int D>
Vec<D> harmonic_mean_total(const ViscousInput<D>& in, std::size_t i, const Vec<D>& sum, const ScaledCoupling<D>& scaled,
                           Real c) noexcept {
  Vec<D> out = c * sum;
  if (scaled.coupling > 0) out += in.wall_scale->scale[i] * (scaled.flux - scaled.coupling * in.velocity[i]);
  return out;
}

/// (div tau)_i for every phase particle i (walls: zero). `stress` is scratch space of size N
/// used by operator III only.
template <int D>
void viscous_term(ViscousOperator op, const ViscousInput<D>& in, std::span<Vec<D>> out, std::span<Mat<D>> stress);

extern template void viscous_term<2>(ViscousOperator, const ViscousInput<2>&, std::span<Vec<2>>, std::span<Mat<2>>);
extern template void viscous_term<3>(ViscousOperator, const ViscousInput<3>&, std::span<Vec<3>>, std::span<Mat<3>>);

}  // namespace wcmps
