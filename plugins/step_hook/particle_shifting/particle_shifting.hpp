#pragma once
// Particle shifting, a WC-MPS particle regularisation (not in the method paper; a step hook a
// scene turns on; docs/validation.md, "Beyond the paper's parameters"). After the particles move,
// each phase particle is shifted down the gradient of the particle concentration (Lind, Xu, Stansby
// & Rogers, J. Comput. Phys. 231, 2012; in MPS form as Jandaghian & Shakibaeinia's enhanced WC-MPS
// uses it), so that the distribution stays regular where the pressure alone does not keep it so
// (a clamped EOS leaves expansion unresisted):
//   grad C_i = D/n0 sum_{j != i} (r_j - r_i) / r_ij^2 W_ij       (ghosts included: a wall is full)
//   dr_i = -A dl |u_i| dt grad C_i                                  (Skillen et al., CMAME 2013:
//                                                                    the shift scales with the step)
// or, with speed: shear, |u_i| replaced by dl |E_i|, the speed of the neighbours relative to i (the
// same in a frame moving with the flow; a uniformly translating lattice is not shifted).
// limited to |dr_i| <= max_shift dl. Free surface (Lind et al.): where n_i < surface_fraction n0
// the component along the surface normal is removed, so that a surface particle moves only along
// the surface instead of out of the bulk (grad C points into it). The normal is taken from the
// kernel-weighted first moment of the neighbours, m_i = sum_j (r_j - r_i) W_ij (it points into the
// bulk), which weights the neighbours otherwise than grad C does: along a flat surface a particle
// out of place still moves back along it. The velocity is carried to the new position to first order,
//   u_i += G_i dr_i,  G_i = D/n0 sum_j W_ij / r_ij^2 (u_j - u_i) (x) (r_j - r_i)      (velocity_gradient: paper)
//   or G_i = (sum_j W_ij / r_ij^2 (u_j - u_i) (x) (r_j - r_i)) C_i^-1                (velocity_gradient: corrected)
// with the moment matrix C_i of the corrected strain rate (mps/operators.hpp), exact for a linear
// velocity field on a sliding lattice, where the paper's normalisation reads off and a shift then
// carries part of one layer's velocity into the next (docs/validation.md section 8, "The inclined
// mu(I) flow"); a free-surface particle or a near-singular C_i keeps the paper's. One neighbour walk.
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/operators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>

namespace wcmps::hooks {

struct ShiftingInput {
  Real coefficient = 2;         // A
  Real max_shift = 0.1;         // the largest |dr| in spacings
  Real surface_fraction = 0.9;  // n_i below this share of n0: a free-surface particle
  bool correct_velocity = true;
  bool corrected_gradient = false;  // velocity_gradient: corrected
  bool shear_speed = false;         // speed: shear (dl ||grad u + grad u^T|| / 2 in place of |u|)
};

/// The shift dr_i and the velocity change du_i of every phase particle (zero elsewhere), from the
/// positions and velocities before any shift (gather-only). Returns the largest |dr_i| / dl.
template <int D>
Real particle_shift(const mps::CellGrid<D>& grid, std::span<const Vec<D>> x, std::span<const Vec<D>> u,
                    std::span<const Real> n, std::span<const std::uint8_t> is_phase, const mps::Kernel& kernel, Real n0,
                    Real dl, Real dt, const ShiftingInput& s, std::span<Vec<D>> dr, std::span<Vec<D>> du) {
  const auto count = static_cast<Index>(x.size());
  Real largest = 0;
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (Index i = 0; i < count; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    dr[ui] = Vec<D>::Zero();
    du[ui] = Vec<D>::Zero();
    if (!is_phase[ui]) continue;
    Vec<D> grad_c = Vec<D>::Zero(), moment = Vec<D>::Zero();
    Mat<D> gradient = Mat<D>::Zero(), second = Mat<D>::Zero();  // sum W/r^2 u_ij (x) r_ij, sum W/r^2 r_ij (x) r_ij
    Real weights = 0;  // sum W at the positions now, for corrected_gradient's completeness test
    grid.for_each_neighbour(x, i, kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (!(r > 0)) return;
      const Real w = kernel(r);
      grad_c += (w / (r * r)) * d;  // (r_j - r_i) / r_ij^2 W_ij
      moment += w * d;              // (r_j - r_i) W_ij
      if (s.correct_velocity || s.shear_speed) {
        gradient.noalias() += (w / (r * r)) * (u[static_cast<std::size_t>(j)] - u[ui]) * d.transpose();
        if (s.corrected_gradient) {
          second.noalias() += (w / (r * r)) * d * d.transpose();
          weights += w;
        }
      }
    });
    grad_c *= Real(D) / n0;
    // dr_i = -A dl speed dt grad C_i, the speed |u_i| (Skillen et al.), or the shear's, dl |E_i| with the paper's
    // E_i = D/(2 n0) (G + G^T), the speed at which the neighbours move relative to i (Galilean invariant).
    const Real speed =
        s.shear_speed ? dl * (Real(D) / (2 * n0) * (gradient + gradient.transpose())).norm() : u[ui].norm();
    Vec<D> shift = (-s.coefficient * dl * speed * dt) * grad_c;
    if (n[ui] < s.surface_fraction * n0) {
      const Real m2 = moment.squaredNorm();
      if (m2 > 0) shift -= (shift.dot(moment) / m2) * moment;  // only along the surface
    }
    const Real length = shift.norm();
    if (length > s.max_shift * dl) shift *= s.max_shift * dl / length;
    dr[ui] = shift;
    largest = std::max(largest, std::min(length, s.max_shift * dl) / dl);
    if (!s.correct_velocity || shift.isZero(0)) continue;
    // u_i += G_i dr_i: the corrected gradient where the neighbourhood is complete, else the paper's
    du[ui] = s.corrected_gradient ? Vec<D>(mps::corrected_gradient<D>(gradient, second, weights, n0) * shift)
                                  : Vec<D>((Real(D) / n0) * (gradient * shift));
  }
  return largest;
}

}  // namespace wcmps::hooks
