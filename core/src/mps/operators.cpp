// The MPS operators. Every one is a gather loop over the target particles i (in the grid's sorted
// order, for locality) whose body sums over the neighbours j of i and writes only out[i].
#include "wcmps/mps/operators.hpp"

#include "operator_checks.hpp"
#include "wcmps/mps/neighbour_walk.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace wcmps::mps {

namespace {

/// A value of the field type T set to zero (T = Real or an Eigen vector).
template <class T>
T zero() noexcept {
  if constexpr (std::is_arithmetic_v<T>) {
    return T(0);
  } else {
    return T::Zero();
  }
}

/// sum_{j!=i} f_j W_ij and sum_{j!=i} W_ij for every active i, handed to finish(i, sum_fw, sum_w).
template <int D, class T, class Finish>
void sum_weighted(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel, std::span<const T> f,
                  ActiveMask active, const Finish& finish) noexcept {
  for_each_target(grid, active, [&](std::size_t i) {
    T sum_fw = zero<T>();
    Real sum_w = 0;
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>&, Real r) {
      const Real w = kernel(r);
      sum_fw += f[static_cast<std::size_t>(j)] * w;
      sum_w += w;
    });
    finish(i, sum_fw, sum_w);
  });
}

/// (2D/(lambda n0)) sum_{j!=i} (f_j - f_i) W_ij.
template <int D, class T>
void laplacian_impl(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel, Real n0, Real lambda,
                    std::span<const T> f, std::span<T> out, ActiveMask active) {
  const Index n = check_common("laplacian", grid, x, kernel, active);
  check_positive("laplacian", "n0", n0);
  check_positive("laplacian", "lambda", lambda);
  check_size("laplacian", "the field", f.size(), n);
  check_size("laplacian", "the output", out.size(), n);
  const Real factor = 2 * D / (lambda * n0);
  for_each_target(grid, active, [&](std::size_t i) {
    const T fi = f[i];
    T sum = zero<T>();
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>&, Real r) {
      sum += (f[static_cast<std::size_t>(j)] - fi) * kernel(r);
    });
    out[i] = factor * sum;
  });
}

template <int D, class T>
void weighted_average_impl(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel, Real n0,
                           std::span<const T> f, std::span<T> out, ActiveMask active) {
  const Index n = check_common("weighted_average", grid, x, kernel, active);
  check_positive("weighted_average", "n0", n0);
  check_size("weighted_average", "the field", f.size(), n);
  check_size("weighted_average", "the output", out.size(), n);
  const Real inv_n0 = 1 / n0;
  sum_weighted(grid, x, kernel, f, active, [&](std::size_t i, const T& sum_fw, Real) { out[i] = inv_n0 * sum_fw; });
}

template <int D, class T>
void smoothed_impl(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel, std::span<const T> f,
                   std::span<T> out, ActiveMask active) {
  const Index n = check_common("smoothed", grid, x, kernel, active);
  check_size("smoothed", "the field", f.size(), n);
  check_size("smoothed", "the output", out.size(), n);
  sum_weighted(grid, x, kernel, f, active, [&](std::size_t i, const T& sum_fw, Real sum_w) {
    out[i] = (sum_w > 0) ? T(sum_fw / sum_w) : zero<T>();
  });
}

}  // namespace

template <int D>
void number_density(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldOut<Real> n,
                    ActiveMask active) {
  const Index count = check_common("number_density", grid, x, kernel, active);
  check_size("number_density", "the output", n.size(), count);
  // Eq. (n): number density <n>_i = sum_{j!=i} W(r_ij, r_e)
  for_each_target(grid, active, [&](std::size_t i) {
    Real sum = 0;
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re,
                            [&](Index, const Vec<D>&, Real r) { sum += kernel(r); });
    n[i] = sum;
  });
}

template <int D>
void weighted_average(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> f,
                      FieldOut<Real> out, ActiveMask active) {
  // Eq. (weighted average): <f>_i = (1/n0) sum_{j!=i} f_j W(r_ij, r_e)
  weighted_average_impl<D, Real>(grid, x, kernel, n0, f, out, active);
}

template <int D>
void weighted_average(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> f,
                      FieldOut<Vec<D>> out, ActiveMask active) {
  // Eq. (weighted average), per component: <F>_i = (1/n0) sum_{j!=i} F_j W(r_ij, r_e)
  weighted_average_impl<D, Vec<D>>(grid, x, kernel, n0, f, out, active);
}

template <int D>
void gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> f,
              FieldOut<Vec<D>> out, ActiveMask active) {
  const Index n = check_common("gradient", grid, x, kernel, active);
  check_positive("gradient", "n0", n0);
  check_size("gradient", "the field", f.size(), n);
  check_size("gradient", "the output", out.size(), n);
  const Real factor = Real(D) / n0;
  // Eq. (gradient, erratum 1): <grad f>_i = (D/n0) sum_{j!=i} (f_j - f_i)/r_ij e_ij W(r_ij, r_e)
  for_each_target(grid, active, [&](std::size_t i) {
    const Real fi = f[i];
    Vec<D> sum = Vec<D>::Zero();
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (r == 0) return;  // coincident: no direction
      sum += ((f[static_cast<std::size_t>(j)] - fi) * kernel(r) / (r * r)) * d;
    });
    out[i] = factor * sum;
  });
}

template <int D>
void pressure_gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Real> p,
                       FieldIn<Real> rho, FieldOut<Vec<D>> out, ActiveMask active) {
  const Index n = check_common("pressure_gradient", grid, x, kernel, active);
  check_positive("pressure_gradient", "n0", n0);
  check_size("pressure_gradient", "the pressure", p.size(), n);
  check_size("pressure_gradient", "the density", rho.size(), n);
  check_size("pressure_gradient", "the output", out.size(), n);
  // Eq. (p_grad, erratum 3): <grad p>_i / rho_i = D/(rho_i n0) sum_{j!=i} (p_j - p_hat_i)/r_ij e_ij
  // W, p_hat_i = min(p_i, min_{j: r_ij < r_e} p_j)
  for_each_target(grid, active, [&](std::size_t i) {
    // One cell walk keeps the neighbours; p_hat and the sum then run over that buffer with the
    // arithmetic a second walk would do: the same bits, one walk.
    auto& near = thread_neighbour_buffer<D>();
    gather_neighbours(grid, x, i, kernel.re, near);
    const Real p_hat = minimum_pressure(p, i, std::span<const Neighbour<D>>(near));
    Vec<D> sum = Vec<D>::Zero();
    for (const Neighbour<D>& nb : near)
      if (nb.r != 0) sum += pressure_gradient_pair(p[static_cast<std::size_t>(nb.j)], p_hat, nb, kernel(nb.r));
    out[i] = (Real(D) / (rho[i] * n0)) * sum;
  });
}

template <int D>
void corrected_pressure_gradient(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0,
                                 FieldIn<Real> p, FieldIn<Real> rho, FieldOut<Vec<D>> out, ActiveMask active) {
  const Index n = check_common("corrected_pressure_gradient", grid, x, kernel, active);
  check_positive("corrected_pressure_gradient", "n0", n0);
  check_size("corrected_pressure_gradient", "the pressure", p.size(), n);
  check_size("corrected_pressure_gradient", "the density", rho.size(), n);
  check_size("corrected_pressure_gradient", "the output", out.size(), n);
  // docs/validation.md section 8: <grad p>_i / rho_i = C_i^-1 sum W/r^2 (p_j - p_i) r_ij / rho_i,
  // else Eq. (p_grad, erratum 3): sum W/r^2 (p_j - p_hat_i) r_ij = sum + (p_i - p_hat_i) sum W/r^2 r_ij
  for_each_target(grid, active, [&](std::size_t i) {
    const Real pi = p[i];
    Real p_hat = pi;
    Vec<D> sum = Vec<D>::Zero();     // sum W/r^2 (p_j - p_i) r_ij
    Vec<D> offset = Vec<D>::Zero();  // sum W/r^2 r_ij
    Mat<D> moment = Mat<D>::Zero();  // C_i = sum W/r^2 r_ij (x) r_ij
    Real number_density = 0;         // n_i = sum W
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      const Real pj = p[static_cast<std::size_t>(j)];
      if (pj < p_hat) p_hat = pj;
      if (r == 0) return;  // coincident: no direction
      const Real wij = kernel(r);
      const Real w = wij / (r * r);
      sum += (w * (pj - pi)) * d;
      offset += w * d;
      moment.noalias() += w * d * d.transpose();
      number_density += wij;
    });
    if (moment_correctable<D>(moment, number_density, n0))
      out[i] = moment.inverse() * sum / rho[i];
    else
      out[i] = (Real(D) / (rho[i] * n0)) * (sum + (pi - p_hat) * offset);
  });
}

template <int D>
void divergence(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> f,
                FieldOut<Real> out, ActiveMask active) {
  const Index n = check_common("divergence", grid, x, kernel, active);
  check_positive("divergence", "n0", n0);
  check_size("divergence", "the field", f.size(), n);
  check_size("divergence", "the output", out.size(), n);
  const Real factor = Real(D) / n0;
  // Eq. (divergence): <div F>_i = (D/n0) sum_{j!=i} (F_j - F_i)/r_ij . e_ij W(r_ij, r_e)
  for_each_target(grid, active, [&](std::size_t i) {
    const Vec<D> fi = f[i];
    Real sum = 0;
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (r == 0) return;  // coincident: no direction
      sum += (f[static_cast<std::size_t>(j)] - fi).dot(d) * kernel(r) / (r * r);
    });
    out[i] = factor * sum;
  });
}

template <int D>
void laplacian(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda, FieldIn<Real> f,
               FieldOut<Real> out, ActiveMask active) {
  // Eq. (Laplacian): <lap f>_i = (2D/(lambda n0)) sum_{j!=i} (f_j - f_i) W(r_ij, r_e)
  laplacian_impl<D, Real>(grid, x, kernel, n0, lambda, f, out, active);
}

template <int D>
void laplacian(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda,
               FieldIn<Vec<D>> f, FieldOut<Vec<D>> out, ActiveMask active) {
  // Eq. (Laplacian): <lap F>_i = (2D/(lambda n0)) sum_{j!=i} (F_j - F_i) W(r_ij, r_e)
  laplacian_impl<D, Vec<D>>(grid, x, kernel, n0, lambda, f, out, active);
}

template <int D>
void strain_rate(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> u,
                 FieldOut<Mat<D>> out, ActiveMask active) {
  const Index n = check_common("strain_rate", grid, x, kernel, active);
  check_positive("strain_rate", "n0", n0);
  check_size("strain_rate", "the velocity", u.size(), n);
  check_size("strain_rate", "the output", out.size(), n);
  const Real factor = Real(D) / (2 * n0);
  // Eq. (srt, erratum 6): E_i = D/(2 n0) sum_{j!=i} W_ij/r_ij^2 (u_ij (x) r_ij + r_ij (x) u_ij)
  for_each_target(grid, active, [&](std::size_t i) {
    const Vec<D> ui = u[i];
    Mat<D> sum = Mat<D>::Zero();  // sum W/r^2 u_ij (x) r_ij; E is its symmetric part
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (r == 0) return;  // coincident: no direction
      const Vec<D> uij = u[static_cast<std::size_t>(j)] - ui;
      sum.noalias() += (kernel(r) / (r * r)) * uij * d.transpose();
    });
    out[i] = factor * (sum + sum.transpose());
  });
}

template <int D>
void corrected_strain_rate(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, FieldIn<Vec<D>> u,
                           FieldOut<Mat<D>> out, ActiveMask active) {
  const Index n = check_common("corrected_strain_rate", grid, x, kernel, active);
  check_positive("corrected_strain_rate", "n0", n0);
  check_size("corrected_strain_rate", "the velocity", u.size(), n);
  check_size("corrected_strain_rate", "the output", out.size(), n);
  // docs/validation.md section 8: G_i = (sum W/r^2 u_ij (x) r_ij) C_i^-1, E_i = (G_i + G_i^T) / 2
  for_each_target(grid, active, [&](std::size_t i) {
    const Vec<D> ui = u[i];
    Mat<D> sum = Mat<D>::Zero();     // sum W/r^2 u_ij (x) r_ij
    Mat<D> moment = Mat<D>::Zero();  // C_i = sum W/r^2 r_ij (x) r_ij
    Real number_density = 0;         // n_i = sum W
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>& d, Real r) {
      if (r == 0) return;  // coincident: no direction
      const Real wij = kernel(r);
      const Real w = wij / (r * r);
      sum.noalias() += w * (u[static_cast<std::size_t>(j)] - ui) * d.transpose();
      moment.noalias() += w * d * d.transpose();
      number_density += wij;
    });
    const Mat<D> gradient = corrected_gradient<D>(sum, moment, number_density, n0);
    out[i] = Real(0.5) * (gradient + gradient.transpose());
  });
}

template <int D>
void laplacian_correction(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0, Real lambda,
                          FieldOut<Mat<D>> out, ActiveMask active) {
  const Index n = check_common("laplacian_correction", grid, x, kernel, active);
  check_positive("laplacian_correction", "n0", n0);
  check_positive("laplacian_correction", "lambda", lambda);
  check_size("laplacian_correction", "the output", out.size(), n);
  // The D (D + 1) / 2 independent components of a symmetric A, (a, b) with a <= b.
  constexpr int P = D * (D + 1) / 2;
  std::array<std::array<int, 2>, P> pairs{};
  for (int a = 0, k = 0; a < D; ++a)
    for (int b = a; b < D; ++b) pairs[static_cast<std::size_t>(k++)] = {a, b};
  const Real target = lambda * n0 / D;
  // docs/validation.md section 8: sum_j W r^2 (e . A e) e (x) e = (lambda n0 / D) I for A_i
  for_each_target(grid, active, [&](std::size_t i) {
    Eigen::Matrix<Real, P, P> q = Eigen::Matrix<Real, P, P>::Zero();
    Real number_density = 0;
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index, const Vec<D>& d, Real r) {
      if (r == 0) return;  // coincident: no direction
      const Real w = kernel(r);
      number_density += w;
      const Vec<D> e = d / r;
      // Row (a, b): the moment e_a e_b; column (c, d): A_cd's factor e_c e_d (twice off the diagonal).
      Eigen::Matrix<Real, P, 1> m;
      for (int k = 0; k < P; ++k)
        m[k] = e[pairs[static_cast<std::size_t>(k)][0]] * e[pairs[static_cast<std::size_t>(k)][1]];
      Eigen::Matrix<Real, P, 1> c = m;
      for (int k = 0; k < P; ++k)
        if (pairs[static_cast<std::size_t>(k)][0] != pairs[static_cast<std::size_t>(k)][1]) c[k] *= 2;
      q.noalias() += (w * r * r) * m * c.transpose();
    });
    Mat<D> a = Mat<D>::Identity();
    if (number_density >= laplacian_correction_min_density * n0) {
      Eigen::Matrix<Real, P, 1> rhs = Eigen::Matrix<Real, P, 1>::Zero();
      for (int k = 0; k < P; ++k)
        if (pairs[static_cast<std::size_t>(k)][0] == pairs[static_cast<std::size_t>(k)][1]) rhs[k] = target;
      const auto lu = q.fullPivLu();
      if (lu.isInvertible()) {
        const Eigen::Matrix<Real, P, 1> v = lu.solve(rhs);
        Mat<D> candidate;
        for (int k = 0; k < P; ++k) {
          const auto [ra, rb] = pairs[static_cast<std::size_t>(k)];
          candidate(ra, rb) = candidate(rb, ra) = v[k];
        }
        const Eigen::SelfAdjointEigenSolver<Mat<D>> eig(candidate, Eigen::EigenvaluesOnly);
        if (eig.eigenvalues().allFinite() && eig.eigenvalues().minCoeff() >= laplacian_correction_min_eigenvalue &&
            eig.eigenvalues().maxCoeff() <= laplacian_correction_max_eigenvalue)
          a = candidate;
      }
    }
    out[i] = a;
  });
}

template <int D>
Real strain_rate_norm(const Mat<D>& e) noexcept {
  // Erratum 6: ||E'|| = sqrt(0.5 E':E'), E' = E - tr(E)/D I
  const Mat<D> dev = e - (e.trace() / Real(D)) * Mat<D>::Identity();
  return std::sqrt(Real(0.5) * dev.squaredNorm());
}

template <int D>
void strain_rate_norm(FieldIn<Mat<D>> e, FieldOut<Real> out, ActiveMask active) {
  const auto n = static_cast<Index>(e.size());
  check_size("strain_rate_norm", "the output", out.size(), n);
  if (!active.empty()) check_size("strain_rate_norm", "the active mask", active.size(), n);
  const bool all = active.empty();
  // Erratum 6: ||E'_i|| = sqrt(0.5 E'_i:E'_i) per particle
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    if (all || active[i] != 0) out[i] = strain_rate_norm<D>(e[i]);
  }
}

template <int D>
void volume_fraction(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, Real n0,
                     std::span<const std::uint8_t> granular, std::span<const std::uint8_t> wall, FieldOut<Real> out,
                     ActiveMask active) {
  const Index count = check_common("volume_fraction", grid, x, kernel, active);
  check_positive("volume_fraction", "n0", n0);
  check_size("volume_fraction", "the granular flags", granular.size(), count);
  check_size("volume_fraction", "the wall flags", wall.size(), count);
  check_size("volume_fraction", "the output", out.size(), count);
  // Eq. (vf): phi_p,i = (n_i / n0) sum_{j granular} W_ij / sum_{j not wall} W_ij, in [0, 1]
  for_each_target(grid, active, [&](std::size_t i) {
    Real n = 0, w_granular = 0, w_material = 0;
    grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>&, Real r) {
      const Real w = kernel(r);
      const auto uj = static_cast<std::size_t>(j);
      n += w;
      if (wall[uj]) return;
      w_material += w;
      if (granular[uj]) w_granular += w;
    });
    const Real ratio = w_material > 0 ? w_granular / w_material : (granular[i] ? 1.0 : 0.0);
    out[i] = std::clamp(n / n0 * ratio, Real(0), Real(1));
  });
}

template <int D>
void smoothed(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldIn<Real> f, FieldOut<Real> out,
              ActiveMask active) {
  // Erratum 4: <f>_i = sum_{j!=i} f_j W_ij / sum_{j!=i} W_ij (0 without neighbours)
  smoothed_impl<D, Real>(grid, x, kernel, f, out, active);
}

template <int D>
void smoothed(const CellGrid<D>& grid, FieldIn<Vec<D>> x, const Kernel& kernel, FieldIn<Vec<D>> f, FieldOut<Vec<D>> out,
              ActiveMask active) {
  // Erratum 4, per component: <F>_i = sum_{j!=i} F_j W_ij / sum_{j!=i} W_ij (0 without neighbours)
  smoothed_impl<D, Vec<D>>(grid, x, kernel, f, out, active);
}

WCMPS_MPS_OPERATORS_INSTANTIATE(template, 2)
WCMPS_MPS_OPERATORS_INSTANTIATE(template, 3)

}  // namespace wcmps::mps
