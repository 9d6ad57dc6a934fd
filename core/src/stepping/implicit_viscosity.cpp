// Implicit viscous predictor: CSR assembly of Eq. (SS2) and Jacobi-preconditioned CG
// (see implicit_viscosity.hpp; the block Gauss-Seidel CG is in implicit_block_sgs.cpp).
#include "wcmps/stepping/implicit_viscosity.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace wcmps {

template <int D>
void ImplicitViscousOperator<D>::assemble(const ViscousInput<D>& in, std::span<const Real> rho, Real dt) {
  const std::size_t n = in.position.size();
  row_of_particle_.assign(n, -1);
  particle_of_row_.clear();
  for (std::size_t i = 0; i < n; ++i)
    if (!in.is_wall[i]) {
      row_of_particle_[i] = static_cast<Index>(particle_of_row_.size());
      particle_of_row_.push_back(static_cast<Index>(i));
    }
  const std::size_t rows = particle_of_row_.size();
  if (rows > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::length_error("implicit viscosity: more than 2^31 - 1 phase particles in one system");
  const Real k = 4.0 * D / (in.lambda * in.n0);
  // One walk per row. Each thread takes a contiguous range of rows and keeps their off-diagonal
  // entries in its own buffer, in walk order; after the prefix sum of the row lengths the buffers
  // are copied into place: the entries and their order of a counting walk and a filling walk, from
  // one. A wall j takes eta_j = eta_i, as in the explicit operator.
  row_start_.assign(rows + 1, 0);
  diagonal_.assign(rows, 0);
  inverse_diagonal_.assign(rows, 0);
  upper_begin_.assign(rows, 0);
  outer_begin_.assign(rows, 0);
  wall_term_.assign(rows, Vec<D>::Zero());
  scale_.assign(rows, 0);
  const int team = rows >= serial_rows ? omp_get_max_threads() : 1;
  if (thread_entries_.size() < static_cast<std::size_t>(team)) thread_entries_.resize(static_cast<std::size_t>(team));
  std::size_t parts = 1;
#pragma omp parallel num_threads(team)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single nowait
    parts = nt;
    // The thread's buffer is moved out and back: its vector objects lie side by side in
    // thread_entries_, and a push_back on them would write one cache line from every thread.
    std::vector<Entry> entries = std::move(thread_entries_[t]);
    entries.clear();
    for (std::size_t ur = rows * t / nt; ur < rows * (t + 1) / nt; ++ur) {
      const auto i = static_cast<std::size_t>(particle_of_row_[ur]);
      const Real eta_i = in.viscosity[i];
      const std::size_t first = entries.size();
      Real diag = rho[i] / dt;
      Vec<D> wall = Vec<D>::Zero();
      ScaledCoupling<D> scaled;
      in.grid.for_each_neighbour(in.position, static_cast<Index>(i), in.kernel.re,
                                 [&](Index j, const Vec<D>& d, Real dist) {
                                   const auto uj = static_cast<std::size_t>(j);
                                   const bool wall_j = in.is_wall[uj];
                                   const Real w = in.kernel(dist) * in.pair_factor(i, uj, d, dist);
                                   const Real c = k * pair_viscosity(eta_i, wall_j ? eta_i : in.viscosity[uj]) * w;
                                   if (wall_j && in.wall_scale && in.wall_scale->applies(i, uj)) {
                                     scaled.coupling += c;
                                     scaled.flux += c * in.velocity[uj];
                                     return;
                                   }
                                   diag += c;
                                   if (wall_j)
                                     wall += c * in.velocity[uj];
                                   else
                                     entries.push_back({static_cast<std::int32_t>(row_of_particle_[uj]), -c});
                                 });
      if (scaled.coupling > 0) {  // a wall law's scaled couplings: s_i c_ig
        const Real s_i = in.wall_scale->scale[i];
        diag += s_i * scaled.coupling;
        wall += s_i * scaled.flux;
      }
      row_start_[ur + 1] = static_cast<Index>(entries.size() - first);
      diagonal_[ur] = diag;
      inverse_diagonal_[ur] = 1 / diag;
      wall_term_[ur] = wall;
      scale_[ur] = rho[i] / dt;
    }
    thread_entries_[t] = std::move(entries);
  }
  for (std::size_t r = 0; r < rows; ++r) row_start_[r + 1] += row_start_[r];
  col_.resize(static_cast<std::size_t>(row_start_[rows]));
  value_.resize(col_.size());
  const auto part_count = static_cast<Index>(parts);
  // Into place, each row in three runs: the couplings inside the row's block below the
  // diagonal, those above it, those to other blocks. The Gauss-Seidel sweeps of
  // implicit_block_sgs.cpp read the first two runs, its coupling between blocks the third.
#pragma omp parallel for schedule(static) num_threads(team)
  for (Index t = 0; t < part_count; ++t) {
    const auto ut = static_cast<std::size_t>(t);
    const std::vector<Entry>& entries = thread_entries_[ut];
    std::size_t from = 0;
    for (std::size_t r = rows * ut / parts; r < rows * (ut + 1) / parts; ++r) {
      const auto block = rows_of_block(static_cast<Index>(r / row_block));
      const std::size_t lo = block.first, hi = block.second;  // named: clang 14 lambdas cannot capture bindings
      const std::size_t count = static_cast<std::size_t>(row_start_[r + 1] - row_start_[r]);
      auto pos = static_cast<std::size_t>(row_start_[r]);
      // Copies the row's entries that are in the run, in walk order or, for the sweeps, ordered
      // so that the row the sweep solved last comes last: a row's sum then waits for the last
      // solved value only at its end (the sweeps are chains of dependent rows).
      auto place = [&](auto&& in_run, auto&& before) {
        const std::size_t begin = pos;
        for (std::size_t e = from; e < from + count; ++e)
          if (in_run(static_cast<std::size_t>(entries[e].col))) {
            std::size_t at = pos++;
            for (; at > begin && before(entries[e].col, col_[at - 1]); --at) {
              col_[at] = col_[at - 1];
              value_[at] = value_[at - 1];
            }
            col_[at] = entries[e].col;
            value_[at] = entries[e].value;
          }
      };
      place([&](std::size_t c) { return c >= lo && c < r; }, std::less<>{});
      upper_begin_[r] = static_cast<Index>(pos);
      place([&](std::size_t c) { return c > r && c < hi; }, std::greater<>{});
      outer_begin_[r] = static_cast<Index>(pos);
      place([&](std::size_t c) { return c < lo || c >= hi; }, [](auto, auto) { return false; });
      from += count;
    }
  }
}

template <int D>
void ImplicitViscousOperator<D>::multiply(std::span<const Vec<D>> x, std::span<Vec<D>> y) const {
  const auto rows = static_cast<Index>(diagonal_.size());
#pragma omp parallel for schedule(static) if (rows >= static_cast <Index>(serial_rows))
  for (Index r = 0; r < rows; ++r) y[static_cast<std::size_t>(r)] = product_row(x, static_cast<std::size_t>(r));
}

template <int D>
Real ImplicitViscousOperator<D>::entry(std::size_t row, std::size_t col) const {
  if (row == col) return diagonal_[row];
  for (auto k = row_start_[row]; k < row_start_[row + 1]; ++k)
    if (static_cast<std::size_t>(col_[static_cast<std::size_t>(k)]) == col) return value_[static_cast<std::size_t>(k)];
  return 0;
}

template <int D>
Eigen::SparseMatrix<Real> ImplicitViscousOperator<D>::matrix() const {
  std::vector<Eigen::Triplet<Real>> t;
  t.reserve(col_.size() + diagonal_.size());
  for (std::size_t r = 0; r < diagonal_.size(); ++r) {
    t.emplace_back(static_cast<int>(r), static_cast<int>(r), diagonal_[r]);
    for (auto k = row_start_[r]; k < row_start_[r + 1]; ++k)
      t.emplace_back(static_cast<int>(r), static_cast<int>(col_[static_cast<std::size_t>(k)]),
                     value_[static_cast<std::size_t>(k)]);
  }
  Eigen::SparseMatrix<Real> a(static_cast<Eigen::Index>(diagonal_.size()), static_cast<Eigen::Index>(diagonal_.size()));
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

template <int D>
Eigen::VectorXd ImplicitViscousOperator<D>::right_hand_side(std::span<const Vec<D>> b, int axis) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(diagonal_.size()));
  for (std::size_t k = 0; k < diagonal_.size(); ++k)
    out[static_cast<Eigen::Index>(k)] =
        scale_[k] * b[static_cast<std::size_t>(particle_of_row_[k])][axis] + wall_term_[k][axis];
  return out;
}

template <int D>
Vec<D> ImplicitViscousOperator<D>::load_block(Index block, std::span<const Vec<D>> b, std::span<const Vec<D>> u) {
  const auto [lo, hi] = rows_of_block(block);
  Vec<D> rr = Vec<D>::Zero();
  for (std::size_t k = lo; k < hi; ++k) {
    const auto i = static_cast<std::size_t>(particle_of_row_[k]);
    x_[k] = u[i];
    rhs_[k] = scale_[k] * b[i] + wall_term_[k];
    rr += rhs_[k].cwiseAbs2();
  }
  return rr;
}

template <int D>
void ImplicitViscousOperator<D>::store_block(Index block, std::span<Vec<D>> u) const {
  const auto [lo, hi] = rows_of_block(block);
  for (std::size_t k = lo; k < hi; ++k) u[static_cast<std::size_t>(particle_of_row_[k])] = x_[k];
}

template <int D>
ImplicitSolveReport ImplicitViscousOperator<D>::report_of(Index iterations, const Vec<D>& residual2,
                                                          const Vec<D>& target2, Real reference2) {
  ImplicitSolveReport report;
  report.iterations = iterations;
  report.converged = (residual2.array() <= target2.array()).all();
  for (int a = 0; a < D; ++a)
    report.relative_residual = std::max(report.relative_residual, std::sqrt(residual2[a] / reference2));
  return report;
}

template <int D>
ImplicitSolveReport ImplicitViscousOperator<D>::solve(std::span<const Vec<D>> b, std::span<Vec<D>> u,
                                                      const ImplicitSolverSettings& s) {
  return s.preconditioner == ImplicitPreconditioner::block_sgs ? solve_block_sgs(b, u, s) : solve_jacobi(b, u, s);
}

template <int D>
ImplicitSolveReport ImplicitViscousOperator<D>::solve_jacobi(std::span<const Vec<D>> b, std::span<Vec<D>> u,
                                                             const ImplicitSolverSettings& s) {
  // Jacobi-preconditioned CG per component, in one parallel region: every vector pass works on
  // fixed blocks of rows, each block's partial sums go to its own slot, and every thread then
  // adds the slots in block order itself. So the sums (and the results) do not depend on the
  // thread count, and an iteration costs three barriers (A p with p.q; x, r, z with r.z and r.r;
  // p), not one per vector operation: on a loaded machine every barrier waits for the slowest,
  // perhaps descheduled, thread. Small systems run on one thread (no barrier at all).
  const std::size_t n = diagonal_.size();
  const std::size_t blocks = (n + row_block - 1) / row_block;
  for (auto* v : {&x_, &rhs_, &r_, &z_, &p_, &q_}) v->resize(n);
  for (auto* v : {&partial_a_, &partial_b_, &partial_c_}) v->resize(blocks);
  auto rows_of = [this](Index block) { return rows_of_block(block); };
  Index iterations_done = 0;
  Vec<D> res2 = Vec<D>::Zero(), target2 = Vec<D>::Zero();
  Real reference2 = 1e-300;
  const auto block_count = static_cast<Index>(blocks);
#pragma omp parallel if (n >= serial_rows)
  {
    // The right-hand side, the guess and r = rhs - A x, with ||rhs||^2.
#pragma omp for schedule(static)
    for (Index bl = 0; bl < block_count; ++bl) partial_a_[static_cast<std::size_t>(bl)] = load_block(bl, b, u);
    // Relative to the whole right-hand side: a component that is zero (flow along one axis) is
    // converged once its residual is small against the others, not against zero. Every thread
    // computes the same scalars from the same slots in the same order. A slot read after a
    // barrier is written again only after the next one: here partial_a_ is next written by A p,
    // after the barrier of the loop below.
    const Real ref2 = std::max(total(partial_a_).sum(), Real(1e-300));
    const Vec<D> tgt2 = Vec<D>::Constant(s.relative_tolerance * s.relative_tolerance * ref2);
#pragma omp for schedule(static)
    for (Index bl = 0; bl < block_count; ++bl) {
      const auto [lo, hi] = rows_of(bl);
      Vec<D> rr = Vec<D>::Zero(), rz = Vec<D>::Zero();
      for (std::size_t k = lo; k < hi; ++k) {
        r_[k] = rhs_[k] - product_row(x_, k);
        z_[k] = r_[k] / diagonal_[k];
        p_[k] = z_[k];
        rr += r_[k].cwiseAbs2();
        rz += r_[k].cwiseProduct(z_[k]);
      }
      partial_b_[static_cast<std::size_t>(bl)] = rr;
      partial_c_[static_cast<std::size_t>(bl)] = rz;
    }
    Vec<D> r2 = total(partial_b_), rz = total(partial_c_);
    Index iterations = 0;
    while (!(r2.array() <= tgt2.array()).all() && iterations < s.max_iterations) {
      // q = A p and p.q.
#pragma omp for schedule(static)
      for (Index bl = 0; bl < block_count; ++bl) {
        const auto [lo, hi] = rows_of(bl);
        Vec<D> pq = Vec<D>::Zero();
        for (std::size_t k = lo; k < hi; ++k) {
          q_[k] = product_row(p_, k);
          pq += p_[k].cwiseProduct(q_[k]);
        }
        partial_a_[static_cast<std::size_t>(bl)] = pq;
      }
      const Vec<D> pq = total(partial_a_);
      Vec<D> alpha;
      for (int a = 0; a < D; ++a)
        alpha[a] = pq[a] > 0 ? rz[a] / pq[a] : 0;  // a converged component stops moving
                                                   // x, r, z, with r.z and r.r.
#pragma omp for schedule(static)
      for (Index bl = 0; bl < block_count; ++bl) {
        const auto [lo, hi] = rows_of(bl);
        Vec<D> rr = Vec<D>::Zero(), rz_new = Vec<D>::Zero();
        for (std::size_t k = lo; k < hi; ++k) {
          x_[k] += alpha.cwiseProduct(p_[k]);
          r_[k] -= alpha.cwiseProduct(q_[k]);
          z_[k] = r_[k] / diagonal_[k];
          rz_new += r_[k].cwiseProduct(z_[k]);
          rr += r_[k].cwiseAbs2();
        }
        partial_b_[static_cast<std::size_t>(bl)] = rr;
        partial_c_[static_cast<std::size_t>(bl)] = rz_new;
      }
      const Vec<D> rz_new = total(partial_c_);
      Vec<D> beta;
      for (int a = 0; a < D; ++a) beta[a] = rz[a] > 0 ? rz_new[a] / rz[a] : 0;
      rz = rz_new;
      r2 = total(partial_b_);
#pragma omp for schedule(static)
      for (Index bl = 0; bl < block_count; ++bl) {
        const auto [lo, hi] = rows_of(bl);
        for (std::size_t k = lo; k < hi; ++k) p_[k] = z_[k] + beta.cwiseProduct(p_[k]);
      }
      ++iterations;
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

template class ImplicitViscousOperator<2>;
template class ImplicitViscousOperator<3>;

}  // namespace wcmps
