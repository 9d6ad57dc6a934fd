#pragma once
// Implicit (backward Euler) viscous predictor with the harmonic-mean operator II (Eq. SS2):
// for every phase particle i and each velocity component,
//   rho_i u_i / dt - sum_j c_ij (u_j - u_i) = rho_i b_i / dt,
//   c_ij = 4 D / (lambda n0) * eta_i eta_j / (eta_i + eta_j) * W_ij   (symmetric in i, j),
// where b_i = u_i^n + dt / rho_i (other forces) and wall (ghost) velocities enter the right-hand
// side (scaled where a wall law scales them, viscous_term.hpp WallCouplingScale). The matrix is
// symmetric positive definite; it is assembled once per solve in CSR form and solved by
// conjugate gradients from the guess, preconditioned by its diagonal (Jacobi) or by symmetric
// Gauss-Seidel within fixed blocks of rows (implicit_block_sgs.cpp). All reductions and the
// preconditioner's blocks are fixed row ranges taken in a fixed order, so results do not depend
// on the thread count.
#include "wcmps/stepping/viscous_term.hpp"

#include <Eigen/Sparse>

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace wcmps {

struct ImplicitSolverSettings {
  Real relative_tolerance = 1e-8;  // ||r_a|| <= tol ||rhs|| for every component a (rhs: all components)
  Index max_iterations = 500;
  ImplicitPreconditioner preconditioner = ImplicitPreconditioner::jacobi;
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
  /// The fixed blocks of rows of the reductions and of the block preconditioner. 1024 rows, not
  /// 4096: D1's 4717 rows make five blocks that two threads share 3 : 2, not 4096 : 621
  /// (docs/benchmarks.md, "The implicit solve's warm start").
  static constexpr std::size_t row_block = 1024;
  /// The rows [lo, hi) of block `block`.
  std::pair<std::size_t, std::size_t> rows_of_block(Index block) const {
    const std::size_t lo = static_cast<std::size_t>(block) * row_block;
    return {lo, std::min(diagonal_.size(), lo + row_block)};
  }
  /// Block `block`'s rows of the guess x = u and of rhs = rho b / dt + wall terms; returns their ||rhs||^2.
  Vec<D> load_block(Index block, std::span<const Vec<D>> b, std::span<const Vec<D>> u);
  /// Block `block`'s rows of x back into particle indexing.
  void store_block(Index block, std::span<Vec<D>> u) const;
  /// The report from the last squared residual, the target and ||rhs||^2.
  static ImplicitSolveReport report_of(Index iterations, const Vec<D>& residual2, const Vec<D>& target2,
                                       Real reference2);
  /// The sum of the per-block partial sums, in block order.
  static Vec<D> total(const std::vector<Vec<D>>& partial) {
    Vec<D> sum = Vec<D>::Zero();
    for (const auto& v : partial) sum += v;
    return sum;
  }
  ImplicitSolveReport solve_jacobi(std::span<const Vec<D>> b, std::span<Vec<D>> u, const ImplicitSolverSettings& s);
  ImplicitSolveReport solve_block_sgs(std::span<const Vec<D>> b, std::span<Vec<D>> u, const ImplicitSolverSettings& s);
  /// Row k of A x (k a compact row).
  Vec<D> product_row(std::span<const Vec<D>> x, std::size_t k) const {
    return diagonal_[k] * x[k] + coupling_sum(x, row_start_[k], row_start_[k + 1]);
  }
  /// sum over the entries [begin, end) of value_e x_{col_e}, in two interleaved partial sums: one
  /// running sum would make every addition wait for the last (the products are latency-bound).
  Vec<D> coupling_sum(std::span<const Vec<D>> x, Index begin, Index end) const {
    Vec<D> even = Vec<D>::Zero(), odd = Vec<D>::Zero();
    auto e = static_cast<std::size_t>(begin);
    const auto last = static_cast<std::size_t>(end);
    for (; e + 1 < last; e += 2) {
      even += value_[e] * x[static_cast<std::size_t>(col_[e])];
      odd += value_[e + 1] * x[static_cast<std::size_t>(col_[e + 1])];
    }
    if (e < last) even += value_[e] * x[static_cast<std::size_t>(col_[e])];
    return even + odd;
  }

  std::vector<Index> particle_of_row_;  // compact row -> particle index
  std::vector<Index> row_of_particle_;  // particle index -> compact row (-1: wall)
  // CSR; each row's entries in three runs: inside its block below the diagonal (by ascending
  // column), inside its block above it (descending), to other blocks (walk order).
  std::vector<Index> row_start_;
  std::vector<Index> upper_begin_;      // the row's first coupling inside its block above the diagonal
  std::vector<Index> outer_begin_;      // the row's first coupling to a row of another block
  std::vector<std::int32_t> col_;       // 4 bytes: the product reads a third less matrix (rows < 2^31, checked)
  std::vector<Real> value_;             // off-diagonal entries: -c_ij
  std::vector<Real> diagonal_;          // rho_i/dt + sum_j c_ij (walls included)
  std::vector<Real> inverse_diagonal_;  // 1 / diagonal_ (the Gauss-Seidel sweeps multiply)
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
  std::vector<Vec<D>> x_, rhs_, r_, z_, p_, q_, t_;
  std::vector<Vec<D>> partial_a_, partial_b_, partial_c_;
};

extern template class ImplicitViscousOperator<2>;
extern template class ImplicitViscousOperator<3>;

}  // namespace wcmps
