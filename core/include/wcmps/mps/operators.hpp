#pragma once
// The MPS operators of the paper's Sec. 3.1-3.2 (with the errata of docs/paper_notes.md): number
// density, weighted average, gradient, pressure gradient, divergence, Laplacian, strain rate and
// the normalised smoothing.
//
// Common contract of every operator below:
// - grid was last built with exactly these positions x (grid.num_particles() == x.size());
//   its cell size must be >= kernel.re;
// - every input field has one entry per particle; the output span is sized by the caller to one
//   entry per particle;
// - active: empty means every particle; otherwise one flag per particle, and only the particles
//   with a non-zero flag are computed: the other entries of the output are left untouched. The
//   mask restricts the targets i only; every particle in the grid (ghost walls included) is a
//   neighbour j;
// - the sums run over the neighbours j != i with r_ij < r_e (CellGrid::for_each_neighbour), in
//   the grid's fixed order: the results are bitwise identical for any number of threads (each
//   OpenMP iteration over i writes only the outputs of i: gather, no scatter, no atomics);
// - sizes, the kernel, the radius and n0 / lambda are validated before the parallel loop; a
//   violation throws std::invalid_argument and nothing is written. Field values are not checked
//   (NaN propagates to the solver's guards);
// - directional sums (gradient, pressure gradient, divergence, strain rate) skip coincident pairs
//   (r_ij = 0: no direction e_ij); the other sums count them with W(0).
// Positions and the fields of vectors / tensors are passed as spans; the D of the call is taken
// from the grid (the span parameters do not take part in template argument deduction, so a
// std::vector converts).
#include <Eigen/LU>

#include <cstdint>
#include <span>
#include <type_traits>

#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/neighbour_walk.hpp"

namespace wcmps::mps {

/// A read-only per-particle field (non-deduced: converts from std::vector and friends).
template <class T>
using FieldIn = std::type_identity_t<std::span<const T>>;
/// A per-particle output field sized by the caller.
template <class T>
using FieldOut = std::type_identity_t<std::span<T>>;
/// The active-particle mask: empty = all particles.
using ActiveMask = std::span<const std::uint8_t>;

/// Eq. (n): number density <n>_i = sum_{j!=i} W(r_ij, r_e).
template <int D>
void number_density(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldOut<Real> n,
                    ActiveMask active = {});

/// Eq. (weighted average): <f>_i = (1/n0) sum_{j!=i} f_j W(r_ij, r_e) (paper's normalisation by
/// n0, so <1>_i = n_i / n0; see smoothed() for the normalisation by the kernel sum).
template <int D>
void weighted_average(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> f,
                      FieldOut<Real> out, ActiveMask active = {});
/// The same, component-wise, for a vector field.
template <int D>
void weighted_average(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> f,
                      FieldOut<Vec<D>> out, ActiveMask active = {});

/// Eq. (gradient, erratum 1): <grad f>_i = (D/n0) sum_{j!=i} (f_j - f_i)/r_ij e_ij W(r_ij, r_e),
/// e_ij = r_ij_vector / r_ij, r_ij_vector = r_j - r_i.
template <int D>
void gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> f,
              FieldOut<Vec<D>> out, ActiveMask active = {});

/// p_hat_i of Eq. (p_grad, erratum 3): min(p_i, min_j p_j) over i's neighbours.
template <int D>
Real minimum_pressure(std::span<const Real> p, std::size_t i, std::span<const Neighbour<D>> near) noexcept {
  Real p_hat = p[i];
  for (const Neighbour<D>& nb : near) {
    const Real pj = p[static_cast<std::size_t>(nb.j)];
    if (pj < p_hat) p_hat = pj;
  }
  return p_hat;
}

/// One pair's term of Eq. (p_grad): (p_j - p_hat_i) W_ij / r_ij^2 r_ij_vector, for r_ij > 0 (the
/// caller skips coincident pairs), with w = W(r_ij).
template <int D>
Vec<D> pressure_gradient_pair(Real p_j, Real p_hat, const Neighbour<D>& nb, Real w) noexcept {
  return ((p_j - p_hat) * w / (nb.r * nb.r)) * nb.d;
}

/// Eq. (p_grad, erratum 3): <grad p>_i / rho_i =
///   D/(rho_i n0) sum_{j!=i} (p_j - p_hat_i)/r_ij e_ij W(r_ij, r_e),
/// p_hat_i = min(p_i, min_{j: r_ij < r_e} p_j), one value per particle.
/// The output is the pressure gradient DIVIDED BY rho_i (an acceleration, as the paper's equation
/// writes it): the momentum equation adds -out[i]. rho must be > 0 (not checked).
/// Subtracting p_hat_i instead of p_i makes every pair term repulsive (p_j - p_hat_i >= 0); on a
/// complete symmetric neighbourhood the p_hat_i part sums to zero (sum e_ij W / r_ij = 0).
template <int D>
void pressure_gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> p,
                       FieldIn<Real> rho, FieldOut<Vec<D>> out, ActiveMask active = {});

/// The corrected pressure gradient (docs/validation.md section 8, "The pressure gradient on a sheared
/// lattice"; the gradient correction of Khayyer & Gotoh 2011): <grad p>_i / rho_i =
/// C_i^-1 sum_{j!=i} W_ij / r_ij^2 (p_j - p_i) r_ij / rho_i, with the moment matrix C_i of the
/// corrected strain rate: exact for a linear pressure field on any complete neighbourhood, where
/// Eq. (p_grad)'s p_hat form gives a sheared lattice a force along the rows that changes sign with
/// their offset. Where C_i may not replace n0 / D I (moment_correctable: a free surface, too few
/// directions), it is Eq. (p_grad). Not repulsive: without particle shifting a lattice under it
/// may clump (docs/validation.md). Output and sign as pressure_gradient's.
template <int D>
void corrected_pressure_gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0,
                                 FieldIn<Real> p, FieldIn<Real> rho, FieldOut<Vec<D>> out, ActiveMask active = {});

/// Eq. (divergence): <div F>_i = (D/n0) sum_{j!=i} (F_j - F_i)/r_ij . e_ij W(r_ij, r_e).
template <int D>
void divergence(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> f,
                FieldOut<Real> out, ActiveMask active = {});

/// Eq. (Laplacian): <lap f>_i = (2D/(lambda n0)) sum_{j!=i} (f_j - f_i) W(r_ij, r_e), scalar f.
template <int D>
void laplacian(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda, FieldIn<Real> f,
               FieldOut<Real> out, ActiveMask active = {});
/// Eq. (Laplacian): the vector Laplacian <lap F>_i = (2D/(lambda n0)) sum (F_j - F_i) W.
template <int D>
void laplacian(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda,
               FieldIn<Vec<D>> f, FieldOut<Vec<D>> out, ActiveMask active = {});

/// Eq. (srt, erratum 6): E_i = D/(2 n0) sum_{j!=i} W_ij / r_ij^2 (u_ij (x) r_ij + r_ij (x) u_ij),
/// u_ij = u_j - u_i, r_ij = r_j - r_i (for D = 2 the paper's matrix). Exactly symmetric.
template <int D>
void strain_rate(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> u,
                 FieldOut<Mat<D>> out, ActiveMask active = {});

/// The corrected strain rate: E_i = (G_i + G_i^T) / 2 with the velocity gradient
/// G_i = (sum W_ij / r_ij^2 u_ij (x) r_ij) C_i^-1, C_i = sum W_ij / r_ij^2 r_ij (x) r_ij, the
/// particle's own moment matrix in place of Eq. (srt)'s n0 / D I: exact for any linear velocity
/// field on any complete neighbourhood (a sheared or disordered lattice). Where the neighbourhood
/// is not complete, n_i < corrected_strain_rate_min_density n0 (a free-surface particle, which the
/// viscous operators' harmonic mean couples to the next row through its own, smaller, viscosity:
/// with the one-sided gradient there, a mu(I) layer's top row slides off it), or where
/// det(C_i D / n0) < corrected_strain_rate_min_det (fewer than D independent directions among the
/// neighbours), it is Eq. (srt).
inline constexpr Real corrected_strain_rate_min_density = 0.9;
inline constexpr Real corrected_strain_rate_min_det = 0.05;
/// Whether particle i's moment matrix C_i may replace n0 / D I (the limits above): its neighbourhood
/// is complete (n_i >= corrected_strain_rate_min_density n0) and spans D directions.
template <int D>
inline bool moment_correctable(const Mat<D>& moment, Real number_density, Real n0) noexcept {
  return number_density >= corrected_strain_rate_min_density * n0 &&
         ((Real(D) / n0) * moment).determinant() >= corrected_strain_rate_min_det;
}
/// The velocity gradient of the corrected strain rate from its neighbour sums at particle i:
/// sum = sum W_ij / r_ij^2 u_ij (x) r_ij, moment = C_i, number_density = n_i. sum C_i^-1 where the
/// neighbourhood is complete (the limits above), else Eq. (srt)'s (D / n0) sum. Shared with the
/// particle_shifting hook, which carries the velocity with it.
template <int D>
inline Mat<D> corrected_gradient(const Mat<D>& sum, const Mat<D>& moment, Real number_density, Real n0) noexcept {
  if (moment_correctable<D>(moment, number_density, n0)) return sum * moment.inverse();
  return (Real(D) / n0) * sum;  // a free surface, too few directions: Eq. (srt)
}
template <int D>
void corrected_strain_rate(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> u,
                           FieldOut<Mat<D>> out, ActiveMask active = {});

/// The corrected Laplacian's tensor A_i (docs/validation.md section 8, "The viscous Laplacian on a
/// sheared lattice"): Eq. (Laplacian) weighs a pair by W_ij and normalises by lambda n0, the second
/// moment of the perfect lattice; weighing it by W_ij (e_ij . A_i e_ij) instead, e_ij = r_ij / r_ij,
/// with A_i solving sum_j W_ij r_ij^2 (e_ij . A_i e_ij) e_ij (x) e_ij = (lambda n0 / D) I, makes it
/// exact for any quadratic field on any centrally symmetric neighbourhood (a sheared lattice reads
/// 1.3 % low on average with A = I). A_i = I on the perfect lattice, and where the neighbourhood is
/// incomplete (n_i < laplacian_correction_min_density n0: a free surface) or where A_i's eigenvalues
/// leave [laplacian_correction_min_eigenvalue, laplacian_correction_max_eigenvalue]: every pair keeps
/// a positive weight (the implicit matrix stays an M-matrix) and no pair more than 1.5 times its
/// paper weight (the explicit viscous time-step limit, Eq. CFL, stays within its margin).
inline constexpr Real laplacian_correction_min_density = 0.9;
inline constexpr Real laplacian_correction_min_eigenvalue = 0.5;
inline constexpr Real laplacian_correction_max_eigenvalue = 1.5;
template <int D>
void laplacian_correction(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda,
                          FieldOut<Mat<D>> out, ActiveMask active = {});

/// Erratum 6: ||E'|| = sqrt(0.5 E':E') with the deviator E' = E - tr(E)/D I.
/// (Simple shear u = (gdot y, 0): ||E'|| = |gdot|/2.)
template <int D>
Real strain_rate_norm(const Mat<D>& e) noexcept;
/// ||E'_i|| for every (active) particle; out sized like e. Throws on a size mismatch.
template <int D>
void strain_rate_norm(FieldIn<Mat<D>> e, FieldOut<Real> out, ActiveMask active = {});

/// Erratum 4: the normalised smoothing <f>_i = sum_{j!=i} f_j W_ij / sum_{j!=i} W_ij,
/// normalised by the kernel sum (not by n0), so a constant field is reproduced exactly even where
/// the neighbourhood is incomplete (free surface) and p' does not scale with the neighbour count.
/// 0 where particle i has no neighbour (sum W = 0).
template <int D>
void smoothed(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldIn<Real> f, FieldOut<Real> out,
              ActiveMask active = {});
/// The same, component-wise, for a vector field.
template <int D>
void smoothed(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldIn<Vec<D>> f, FieldOut<Vec<D>> out,
              ActiveMask active = {});

/// Eq. (vf): the particle volume fraction phi_p,i = (n_i / n0) sum_{j in granular} W_ij /
/// sum_{j not wall} W_ij, clamped to [0, 1]. Ghost walls count in n_i (they complete the
/// neighbourhood) but not in the phase ratio (a wall is neither grains nor fluid). granular and
/// wall hold one flag per particle. A particle without non-wall neighbours takes its own phase
/// in the ratio (1 if granular, else 0).
template <int D>
void volume_fraction(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0,
                     std::span<const std::uint8_t> granular, std::span<const std::uint8_t> wall, FieldOut<Real> out,
                     ActiveMask active = {});

#define WCMPS_MPS_OPERATORS_INSTANTIATE(PREFIX, D)                                                                     \
  PREFIX void number_density<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, FieldOut<Real>, ActiveMask);       \
  PREFIX void weighted_average<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Real>,             \
                                  FieldOut<Real>, ActiveMask);                                                         \
  PREFIX void weighted_average<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Vec<D>>,           \
                                  FieldOut<Vec<D>>, ActiveMask);                                                       \
  PREFIX void gradient<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Real>, FieldOut<Vec<D>>,   \
                          ActiveMask);                                                                                 \
  PREFIX void pressure_gradient<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Real>,            \
                                   FieldIn<Real>, FieldOut<Vec<D>>, ActiveMask);                                       \
  PREFIX void corrected_pressure_gradient<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Real>,  \
                                             FieldIn<Real>, FieldOut<Vec<D>>, ActiveMask);                             \
  PREFIX void divergence<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Vec<D>>, FieldOut<Real>, \
                            ActiveMask);                                                                               \
  PREFIX void laplacian<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, Real, FieldIn<Real>,              \
                           FieldOut<Real>, ActiveMask);                                                                \
  PREFIX void laplacian<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, Real, FieldIn<Vec<D>>,            \
                           FieldOut<Vec<D>>, ActiveMask);                                                              \
  PREFIX void strain_rate<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Vec<D>>,                \
                             FieldOut<Mat<D>>, ActiveMask);                                                            \
  PREFIX void corrected_strain_rate<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, FieldIn<Vec<D>>,      \
                                       FieldOut<Mat<D>>, ActiveMask);                                                  \
  PREFIX void laplacian_correction<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real, Real,                  \
                                      FieldOut<Mat<D>>, ActiveMask);                                                   \
  PREFIX Real strain_rate_norm<D>(const Mat<D>&) noexcept;                                                             \
  PREFIX void strain_rate_norm<D>(FieldIn<Mat<D>>, FieldOut<Real>, ActiveMask);                                        \
  PREFIX void smoothed<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, FieldIn<Real>, FieldOut<Real>,           \
                          ActiveMask);                                                                                 \
  PREFIX void smoothed<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, FieldIn<Vec<D>>, FieldOut<Vec<D>>,       \
                          ActiveMask);                                                                                 \
  PREFIX void volume_fraction<D>(const CellGrid<D>&, FieldIn<Vec<D>>, const Kernel&, Real,                             \
                                 std::span<const std::uint8_t>, std::span<const std::uint8_t>, FieldOut<Real>,         \
                                 ActiveMask);

WCMPS_MPS_OPERATORS_INSTANTIATE(extern template, 2)
WCMPS_MPS_OPERATORS_INSTANTIATE(extern template, 3)

}  // namespace wcmps::mps
