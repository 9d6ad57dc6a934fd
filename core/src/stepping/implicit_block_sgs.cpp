// Conjugate gradients for the implicit viscous system (Eq. SS2) preconditioned by symmetric
// Gauss-Seidel within fixed blocks of rows, applied by Eisenstat's trick (docs/benchmarks.md,
// "Block Gauss-Seidel by Eisenstat's trick").
//
// Split A = D + L + U + R: D the diagonal, L and U = L^T the couplings inside a row's block below
// and above the diagonal, R the couplings between blocks. The preconditioner is
// M = (D + L) D^-1 (D + U), symmetric positive definite. CG on A with M is CG on
// A^ = (D + L)^-1 A (D + U)^-1 with the preconditioner D^-1 (z^ = D r^), and with t = (D + U)^-1 p^,
//   A^ p^ = t + (D + L)^-1 (p^ - D t + R t)                       (Eisenstat 1981)
// because A t = (D + L) t + (D + U) t - D t + R t. So an iteration costs one backward sweep over U,
// one pass over R and one forward sweep over L: every entry read once, as in one product A p,
// and it needs no product with A of its own. x stays in the original variables: x += alpha t.
// Every sweep stays inside its block, so blocks run in parallel, each in one thread, and the
// result does not depend on the thread count.
#include "wcmps/stepping/implicit_viscosity.hpp"

#include <cmath>

namespace wcmps {

template <int D>
ImplicitSolveReport ImplicitViscousOperator<D>::solve_block_sgs(std::span<const Vec<D>> b, std::span<Vec<D>> u,
                                                                const ImplicitSolverSettings& s) {
  // The stopping test is the Jacobi solver's: ||r_a|| <= tol ||rhs|| on the true residual
  // r = rhs - A x of every component a. CG keeps r^ = (D + L)^-1 r instead, so the loop stops on the
  // estimate ||r_a||^2 ~ (r^_a . D r^_a) ratio_a, the ratio taken where both are known (at the start,
  // and at each check); then one product checks the true residual, and the loop goes on with the
  // ratio measured there until the check passes. The partial sums follow solve_jacobi's rule: a
  // slot read after a barrier is written again only after the next barrier.
  const std::size_t n = diagonal_.size();
  const std::size_t blocks = (n + row_block - 1) / row_block;
  for (auto* v : {&x_, &rhs_, &r_, &z_, &p_, &q_, &t_}) v->resize(n);
  for (auto* v : {&partial_a_, &partial_b_, &partial_c_}) v->resize(blocks);
  auto all_below = [](const Vec<D>& value, const Vec<D>& bound) { return (value.array() <= bound.array()).all(); };
  Index iterations_done = 0;
  Vec<D> res2 = Vec<D>::Zero(), target2 = Vec<D>::Zero();
  Real reference2 = 1e-300;
  const auto block_count = static_cast<Index>(blocks);
#pragma omp parallel if (n >= serial_rows)
  {
    // The right-hand side and the guess, with ||rhs||^2.
#pragma omp for schedule(static)
    for (Index bl = 0; bl < block_count; ++bl) partial_a_[static_cast<std::size_t>(bl)] = load_block(bl, b, u);
    const Real ref2 = std::max(total(partial_a_).sum(), Real(1e-300));
    const Vec<D> tgt2 = Vec<D>::Constant(s.relative_tolerance * s.relative_tolerance * ref2);
    // r = rhs - A x and ||r||^2; then r^ = (D + L)^-1 r in place (row k reads r^ of the rows
    // before it in its block), z^ = D r^, p^ = z^, r^ . z^.
#pragma omp for schedule(static)
    for (Index bl = 0; bl < block_count; ++bl) {
      const auto [lo, hi] = rows_of_block(bl);
      Vec<D> rr = Vec<D>::Zero(), rz = Vec<D>::Zero();
      for (std::size_t k = lo; k < hi; ++k) {
        r_[k] = rhs_[k] - product_row(x_, k);
        rr += r_[k].cwiseAbs2();
      }
      for (std::size_t k = lo; k < hi; ++k)  // forwards: row k reads r^ of the rows before it
        r_[k] = (r_[k] - coupling_sum(r_, row_start_[k], upper_begin_[k])) * inverse_diagonal_[k];
      for (std::size_t k = lo; k < hi; ++k) {
        z_[k] = diagonal_[k] * r_[k];
        p_[k] = z_[k];
        rz += r_[k].cwiseProduct(z_[k]);
      }
      partial_b_[static_cast<std::size_t>(bl)] = rr;
      partial_c_[static_cast<std::size_t>(bl)] = rz;
    }
    Vec<D> r2 = total(partial_b_), rz = total(partial_c_);
    Vec<D> ratio;
    for (int a = 0; a < D; ++a) ratio[a] = rz[a] > 0 ? r2[a] / rz[a] : 0;
    Vec<D> estimate2 = r2, beta = Vec<D>::Zero();
    Index iterations = 0, checked = 0;
    for (;;) {
      while (!all_below(estimate2, tgt2) && iterations < s.max_iterations) {
        // p^ = z^ + beta p^ (from the second iteration on), then t = (D + U)^-1 p^ backwards.
#pragma omp for schedule(static)
        for (Index bl = 0; bl < block_count; ++bl) {
          const auto [lo, hi] = rows_of_block(bl);
          if (iterations > 0)
            for (std::size_t k = lo; k < hi; ++k) p_[k] = z_[k] + beta.cwiseProduct(p_[k]);
          for (std::size_t k = hi; k-- > lo;)  // backwards: row k reads t of the rows after it
            t_[k] = (p_[k] - coupling_sum(t_, upper_begin_[k], outer_begin_[k])) * inverse_diagonal_[k];
        }
        // q^ = t + (D + L)^-1 (p^ - D t + R t) forwards (R t reads t of other blocks: after the
        // barrier above), and p^ . q^. q_ holds (D + L)^-1 (...) until the block is swept.
#pragma omp for schedule(static)
        for (Index bl = 0; bl < block_count; ++bl) {
          const auto [lo, hi] = rows_of_block(bl);
          Vec<D> pq = Vec<D>::Zero();
          for (std::size_t k = lo; k < hi; ++k) {  // forwards
            const Vec<D> v = p_[k] - diagonal_[k] * t_[k] + coupling_sum(t_, outer_begin_[k], row_start_[k + 1]);
            q_[k] = (v - coupling_sum(q_, row_start_[k], upper_begin_[k])) * inverse_diagonal_[k];
          }
          for (std::size_t k = lo; k < hi; ++k) {
            q_[k] += t_[k];
            pq += p_[k].cwiseProduct(q_[k]);
          }
          partial_a_[static_cast<std::size_t>(bl)] = pq;
        }
        const Vec<D> pq = total(partial_a_);
        Vec<D> alpha;
        for (int a = 0; a < D; ++a) alpha[a] = pq[a] > 0 ? rz[a] / pq[a] : 0;  // a converged component stops moving
          // x += alpha t (x^ += alpha p^ in the original variables), r^ -= alpha q^, z^ = D r^, r^ . z^.
#pragma omp for schedule(static)
        for (Index bl = 0; bl < block_count; ++bl) {
          const auto [lo, hi] = rows_of_block(bl);
          Vec<D> rz_new = Vec<D>::Zero();
          for (std::size_t k = lo; k < hi; ++k) {
            x_[k] += alpha.cwiseProduct(t_[k]);
            r_[k] -= alpha.cwiseProduct(q_[k]);
            z_[k] = diagonal_[k] * r_[k];
            rz_new += r_[k].cwiseProduct(z_[k]);
          }
          partial_c_[static_cast<std::size_t>(bl)] = rz_new;
        }
        const Vec<D> rz_new = total(partial_c_);
        for (int a = 0; a < D; ++a) beta[a] = rz[a] > 0 ? rz_new[a] / rz[a] : 0;
        rz = rz_new;
        estimate2 = rz.cwiseProduct(ratio);
        ++iterations;
      }
      if (iterations == checked) break;  // r2 is the true residual of this x already
        // The check: ||rhs - A x||^2 (into partial_a_, last read after the barrier above).
#pragma omp for schedule(static)
      for (Index bl = 0; bl < block_count; ++bl) {
        const auto [lo, hi] = rows_of_block(bl);
        Vec<D> rr = Vec<D>::Zero();
        for (std::size_t k = lo; k < hi; ++k) rr += (rhs_[k] - product_row(x_, k)).cwiseAbs2();
        partial_a_[static_cast<std::size_t>(bl)] = rr;
      }
      r2 = total(partial_a_);
      checked = iterations;
      if (all_below(r2, tgt2) || iterations >= s.max_iterations) break;
      for (int a = 0; a < D; ++a)
        if (rz[a] > 0) ratio[a] = r2[a] / rz[a];
      estimate2 = r2;
    }
#pragma omp single
    {
      iterations_done = iterations;
      res2 = r2;
      target2 = tgt2;
      reference2 = ref2;
    }
    // The solution back into particle indexing.
#pragma omp for schedule(static)
    for (Index bl = 0; bl < block_count; ++bl) store_block(bl, u);
  }
  return report_of(iterations_done, res2, target2, reference2);
}

template ImplicitSolveReport ImplicitViscousOperator<2>::solve_block_sgs(std::span<const Vec<2>>, std::span<Vec<2>>,
                                                                         const ImplicitSolverSettings&);
template ImplicitSolveReport ImplicitViscousOperator<3>::solve_block_sgs(std::span<const Vec<3>>, std::span<Vec<3>>,
                                                                         const ImplicitSolverSettings&);

}  // namespace wcmps
