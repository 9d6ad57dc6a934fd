#pragma once
// Implicit (backward Euler) viscous predictor with the harmonic-mean operator II (Eq. SS2):
// for every phase particle i and each velocity component,
//   rho_i u_i / dt - sum_j c_ij (u_j - u_i) = rho_i b_i / dt,
//   c_ij = 4 D / (lambda n0) * eta_i eta_j / (eta_i + eta_j) * W_ij   (symmetric in i, j),
// where b_i = u_i^n + dt / rho_i (other forces) and wall (ghost) velocities enter the right-hand
// side (scaled where a wall law scales them, viscous_term.hpp WallCouplingScale). The matrix is
// symmetric positive definite; it is assembled once per solve in CSR form
// and solved by conjugate gradients with a Jacobi preconditioner, warm-started from the guess.
// All reductions run over fixed blocks in a fixed order, so results do not depend on threads.
#include "wcmps/stepping/viscous_term.hpp"

#include <Eigen/Sparse>

#include <cstdint>
#include <span>
#include <vector>

namespace wcmps {

struct ImplicitSolverSettings {
  Real relative_tolerance = 1e-8;  // ||r_a|| <= tol ||rhs|| for every component a (rhs: all components)
  Index max_iterations = 500;
};

struct ImplicitSolveReport {
  Index iterations = 0;
  Real relative_residual = 0;  // the largest over the components
  bool converged = false;
};

/// The assembled operator of Eq. (SS2) over the phase particles (CSR, compact indices).
template <int D>
class ImplicitViscousOperator {
 public:
  /// Assembles c_ij for the phase particles of `in` (walls go to the right-hand side).
  void assemble(const ViscousInput<D>& in, std::span<const Real> rho, Real dt);
  /// y = A x over the compact phase indices.
  void multiply(std::span<const Vec<D>> x, std::span<Vec<D>> y) const;
  /// Solves A u = rhs for u (guess in, solution out; full particle indexing, walls untouched).
  ImplicitSolveReport solve(std::span<const Vec<D>> b, std::span<Vec<D>> u, const ImplicitSolverSettings& s);

  std::size_t rows() const { return particle_of_row_.size(); }
  /// The assembled matrix as an Eigen sparse matrix (for comparing solvers and preconditioners).
  Eigen::SparseMatrix<Real> matrix() const;
  /// The right-hand side of component `axis` in compact rows: rho_i b_i / dt + wall terms.
  Eigen::VectorXd right_hand_side(std::span<const Vec<D>> b, int axis) const;
  /// Entry (row, col) of A in compact indices (0 if absent), for tests.
  Real entry(std::size_t row, std::size_t col) const;
  /// Compact row of particle i, or -1 for a wall particle.
  Index row_of(std::size_t particle) const { return row_of_particle_[particle]; }

 private:
  /// Below this many rows the solve and the product run on one thread: the work of a pass is then
  /// shorter than the barriers it would pay.
  static constexpr std::size_t serial_rows = 1024;
  /// Row k of A x (k a compact row).
  Vec<D> product_row(std::span<const Vec<D>> x, std::size_t k) const {
    Vec<D> s = diagonal_[k] * x[k];
    for (auto e = row_start_[k]; e < row_start_[k + 1]; ++e)
      s += value_[static_cast<std::size_t>(e)] * x[static_cast<std::size_t>(col_[static_cast<std::size_t>(e)])];
    return s;
  }

  std::vector<Index> particle_of_row_;  // compact row -> particle index
  std::vector<Index> row_of_particle_;  // particle index -> compact row (-1: wall)
  std::vector<Index> row_start_;        // CSR
  std::vector<std::int32_t> col_;       // 4 bytes: the product reads a third less matrix (rows < 2^31, checked)
  std::vector<Real> value_;             // off-diagonal entries: -c_ij
  std::vector<Real> diagonal_;          // rho_i/dt + sum_j c_ij (walls included)
  std::vector<Vec<D>> wall_term_;       // sum over ghost j of c_ij u_j (right-hand side)
  std::vector<Real> scale_;             // rho_i / dt
  // The assembly's per-thread entries (one walk per row, then copied into the CSR arrays).
  struct Entry {
    std::int32_t col;
    Real value;
  };
  std::vector<std::vector<Entry>> thread_entries_;
  // The solver's workspace, kept between solves (no allocation in the step once sized): the
  // compact vectors of CG and the per-block partial sums.
  std::vector<Vec<D>> x_, rhs_, r_, z_, p_, q_;
  std::vector<Vec<D>> partial_a_, partial_b_, partial_c_;
};

extern template class ImplicitViscousOperator<2>;
extern template class ImplicitViscousOperator<3>;

}  // namespace wcmps
