#pragma once
// The divergence of the shear stress, (div tau)_i, by the paper's three operators (Sec. 3.3.2):
//   I   target_viscosity  (Eq. SS1): eta_i lap u + (grad u + grad u^T) grad eta - (div u) grad eta
//   II  harmonic_mean     (Eq. SS2): 4D/(lambda n0) sum eta_i eta_j/(eta_i+eta_j) (u_j - u_i) W_ij
//   III stress_divergence (Eq. SS3): tau_i = D/n0 sum eta_ij W/r^2 (u_ij x r_ij + r_ij x u_ij),
//                                     then (D/n0) sum (tau_j - tau_i) r_ij / r^2 W_ij
// Wall (ghost) particles carry no viscosity of their own: a pair (i, ghost j) uses eta_j = eta_i.
// Operator II also takes Coulomb walls (wall_friction.hpp); the others reject them.
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/stepping/wall_friction.hpp"

#include <cstdint>
#include <span>
#include <string>

namespace wcmps {

/// Half the harmonic-mean interaction viscosity of Eq. (SS2): eta_i eta_j / (eta_i + eta_j)
/// (0 when both are 0). The pair viscosity of the paper is twice this.
inline Real pair_viscosity(Real eta_i, Real eta_j) noexcept {
  return eta_i + eta_j > 0 ? eta_i * eta_j / (eta_i + eta_j) : Real(0);
}

enum class ViscousOperator { target_viscosity, harmonic_mean, stress_divergence };
/// From the scene's name; throws std::invalid_argument for an unknown one.
ViscousOperator viscous_operator_from_name(const std::string& name);

template <int D>
struct ViscousInput {
  const mps::CellGrid<D>& grid;
  std::span<const Vec<D>> position;
  std::span<const Vec<D>> velocity;
  std::span<const Real> viscosity;     // eta_i (phase particles; ignored for walls)
  std::span<const std::uint8_t> is_wall;
  const mps::Kernel& kernel;
  Real n0 = 0;
  Real lambda = 0;
  const WallFriction<D>* wall_friction = nullptr;  // Coulomb walls (operator II only); null: none
};

/// (div tau)_i for every phase particle i (walls: zero). `stress` is scratch space of size N
/// used by operator III only.
template <int D>
void viscous_term(ViscousOperator op, const ViscousInput<D>& in, std::span<Vec<D>> out, std::span<Mat<D>> stress);

extern template void viscous_term<2>(ViscousOperator, const ViscousInput<2>&, std::span<Vec<2>>, std::span<Mat<2>>);
extern template void viscous_term<3>(ViscousOperator, const ViscousInput<3>&, std::span<Vec<3>>, std::span<Mat<3>>);

}  // namespace wcmps
