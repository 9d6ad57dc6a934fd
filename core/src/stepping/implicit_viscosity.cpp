// Implicit viscous predictor: CSR assembly of Eq. (SS2) and Jacobi-preconditioned CG
// (see implicit_viscosity.hpp).
#include "wcmps/stepping/implicit_viscosity.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps {

namespace {

constexpr std::size_t reduction_block = 4096;  // fixed blocks: thread-count independent sums

// Sum over i of f(i) per component, in a fixed order of fixed blocks.
template <int D, class F>
Vec<D> deterministic_sum(std::size_t n, F&& f) {
  const std::size_t blocks = (n + reduction_block - 1) / reduction_block;
  std::vector<Vec<D>> partial(blocks, Vec<D>::Zero());
#pragma omp parallel for schedule(static)
  for (Index b = 0; b < static_cast<Index>(blocks); ++b) {
    const std::size_t lo = static_cast<std::size_t>(b) * reduction_block, hi = std::min(n, lo + reduction_block);
    Vec<D> s = Vec<D>::Zero();
    for (std::size_t i = lo; i < hi; ++i) s += f(i);
    partial[static_cast<std::size_t>(b)] = s;
  }
  Vec<D> total = Vec<D>::Zero();
  for (const auto& s : partial) total += s;
  return total;
}

}  // namespace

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
  const Real k = 4.0 * D / (in.lambda * in.n0);
  // Pass 1: row lengths (phase neighbours only).
  row_start_.assign(rows + 1, 0);
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < static_cast<Index>(rows); ++r) {
    Index count = 0;
    in.grid.for_each_neighbour(in.position, particle_of_row_[static_cast<std::size_t>(r)], in.kernel.re,
                               [&](Index j, const Vec<D>&, Real) {
                                 if (!in.is_wall[static_cast<std::size_t>(j)]) ++count;
                               });
    row_start_[static_cast<std::size_t>(r) + 1] = count;
  }
  for (std::size_t r = 0; r < rows; ++r) row_start_[r + 1] += row_start_[r];
  col_.resize(static_cast<std::size_t>(row_start_[rows]));
  value_.resize(col_.size());
  diagonal_.assign(rows, 0);
  wall_term_.assign(rows, Vec<D>::Zero());
  scale_.assign(rows, 0);
  // Pass 2: entries. A wall j takes eta_j = eta_i, as in the explicit operator.
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < static_cast<Index>(rows); ++r) {
    const auto ur = static_cast<std::size_t>(r);
    const auto i = static_cast<std::size_t>(particle_of_row_[ur]);
    const Real eta_i = in.viscosity[i];
    auto pos = static_cast<std::size_t>(row_start_[ur]);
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
                                 if (wall_j) {
                                   wall += c * in.velocity[uj];
                                 } else {
                                   col_[pos] = row_of_particle_[uj];
                                   value_[pos] = -c;
                                   ++pos;
                                 }
                               });
    if (scaled.coupling > 0) {  // a wall law's scaled couplings: s_i c_ig
      const Real s = in.wall_scale->scale[i];
      diag += s * scaled.coupling;
      wall += s * scaled.flux;
    }
    diagonal_[ur] = diag;
    wall_term_[ur] = wall;
    scale_[ur] = rho[i] / dt;
  }
}

template <int D>
void ImplicitViscousOperator<D>::multiply(std::span<const Vec<D>> x, std::span<Vec<D>> y) const {
  const auto rows = static_cast<Index>(diagonal_.size());
#pragma omp parallel for schedule(static)
  for (Index r = 0; r < rows; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    Vec<D> s = diagonal_[ur] * x[ur];
    for (auto k = row_start_[ur]; k < row_start_[ur + 1]; ++k)
      s += value_[static_cast<std::size_t>(k)] * x[static_cast<std::size_t>(col_[static_cast<std::size_t>(k)])];
    y[ur] = s;
  }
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
ImplicitSolveReport ImplicitViscousOperator<D>::solve(std::span<const Vec<D>> b, std::span<Vec<D>> u,
                                                      const ImplicitSolverSettings& s) {
  const std::size_t n = diagonal_.size();
  std::vector<Vec<D>> x(n), rhs(n), r(n), z(n), p(n), q(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(particle_of_row_[k]);
    x[k] = u[i];
    rhs[k] = scale_[k] * b[i] + wall_term_[k];
  }
  multiply(x, q);
  for (std::size_t k = 0; k < n; ++k) r[k] = rhs[k] - q[k];
  const Vec<D> rhs_norm2 = deterministic_sum<D>(n, [&](std::size_t k) -> Vec<D> { return rhs[k].cwiseAbs2(); });
  // Relative to the whole right-hand side: a component that is zero (flow along one axis) is
  // converged once its residual is small against the others, not against zero.
  const Real reference2 = std::max(rhs_norm2.sum(), Real(1e-300));
  const Vec<D> target2 = Vec<D>::Constant(s.relative_tolerance * s.relative_tolerance * reference2);
  auto residual2 = [&]() { return deterministic_sum<D>(n, [&](std::size_t k) -> Vec<D> { return r[k].cwiseAbs2(); }); };
  auto done = [&](const Vec<D>& res2) { return (res2.array() <= target2.array()).all(); };
  ImplicitSolveReport report;
  Vec<D> res2 = residual2();
  for (std::size_t k = 0; k < n; ++k) z[k] = r[k] / diagonal_[k];
  p = z;
  Vec<D> rz = deterministic_sum<D>(n, [&](std::size_t k) -> Vec<D> { return r[k].cwiseProduct(z[k]); });
  while (!done(res2) && report.iterations < s.max_iterations) {
    multiply(p, q);
    const Vec<D> pq = deterministic_sum<D>(n, [&](std::size_t k) -> Vec<D> { return p[k].cwiseProduct(q[k]); });
    Vec<D> alpha;
    for (int a = 0; a < D; ++a) alpha[a] = pq[a] > 0 ? rz[a] / pq[a] : 0;  // a converged component stops moving
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < static_cast<Index>(n); ++k) {
      const auto uk = static_cast<std::size_t>(k);
      x[uk] += alpha.cwiseProduct(p[uk]);
      r[uk] -= alpha.cwiseProduct(q[uk]);
      z[uk] = r[uk] / diagonal_[uk];
    }
    const Vec<D> rz_new = deterministic_sum<D>(n, [&](std::size_t k) -> Vec<D> { return r[k].cwiseProduct(z[k]); });
    Vec<D> beta;
    for (int a = 0; a < D; ++a) beta[a] = rz[a] > 0 ? rz_new[a] / rz[a] : 0;
    rz = rz_new;
#pragma omp parallel for schedule(static)
    for (Index k = 0; k < static_cast<Index>(n); ++k) {
      const auto uk = static_cast<std::size_t>(k);
      p[uk] = z[uk] + beta.cwiseProduct(p[uk]);
    }
    res2 = residual2();
    ++report.iterations;
  }
  report.converged = done(res2);
  Real worst = 0;
  for (int a = 0; a < D; ++a) worst = std::max(worst, std::sqrt(res2[a] / reference2));
  report.relative_residual = worst;
  for (std::size_t k = 0; k < n; ++k) u[static_cast<std::size_t>(particle_of_row_[k])] = x[k];
  return report;
}

template class ImplicitViscousOperator<2>;
template class ImplicitViscousOperator<3>;

}  // namespace wcmps
