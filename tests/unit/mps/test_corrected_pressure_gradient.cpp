// The corrected pressure gradient (mps/operators.hpp, docs/validation.md section 8, "The pressure
// gradient on a sheared lattice") against the closed form grad p = b of a linear pressure field
// p = p0 + b . x, divided by each particle's density: exact on a lattice whose rows slide past each
// other and on a disordered cloud, in 2-D and 3-D, where Eq. (p_grad)'s p_hat form pushes a row along
// itself; and its fall-back to Eq. (p_grad) on a free surface's top row.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "support/mps_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"

using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::mps;

namespace {

constexpr Real l0 = 0.1;

// A lattice of 21^D whose layer k (along the last axis) is shifted along x by k * offset * l0;
// jitter: uniform random displacement of each particle, in units of l0.
template <int D>
std::vector<Vec<D>> sheared_lattice(Real offset, Real jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> uni(-1, 1);
  std::vector<Vec<D>> x;
  const int m_other = D == 3 ? 10 : 0;
  for (int k = -10; k <= 10; ++k)
    for (int m = -10; m <= 10; ++m)
      for (int q = -m_other; q <= m_other; ++q) {
        Vec<D> p;
        p[0] = (m + k * offset + jitter * uni(rng)) * l0;
        if constexpr (D == 3) p[1] = (q + jitter * uni(rng)) * l0;
        p[D - 1] = (k + jitter * uni(rng)) * l0;
        x.push_back(p);
      }
  return x;
}

// A hydrostatic-like pressure rising against the last axis, with a slope along x as well.
template <int D>
Vec<D> pressure_slope() {
  Vec<D> b = Vec<D>::Zero();
  b[0] = 300.0;
  b[D - 1] = -12000.0;
  return b;
}

template <int D>
struct Gradients {
  std::vector<Vec<D>> paper, corrected;
  std::vector<Real> rho;
};

template <int D>
Gradients<D> both_operators(const std::vector<Vec<D>>& x, const Kernel& kernel, Real n0) {
  const Vec<D> b = pressure_slope<D>();
  std::vector<Real> p(x.size()), rho(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    p[k] = 5000.0 + b.dot(x[k]);
    rho[k] = 1000.0 + 10.0 * static_cast<Real>(k % 7);  // the output is divided by each particle's own
  }
  const auto grid = wcmps::mps::test::grid_around(x, kernel.re);
  Gradients<D> g{std::vector<Vec<D>>(x.size()), std::vector<Vec<D>>(x.size()), rho};
  pressure_gradient<D>(grid, x, kernel, n0, p, rho, g.paper);
  corrected_pressure_gradient<D>(grid, x, kernel, n0, p, rho, g.corrected);
  return g;
}

struct Result {
  Real paper_error = 0, corrected_error = 0;  // largest |rho grad - b| / |b| within 5 spacings of the centre
  Real paper_along_rows = 0;                  // largest |rho grad_x - b_x| / |b|: the push along the rows
};

template <int D>
Result compare(const std::vector<Vec<D>>& x, const Kernel& kernel, Real n0) {
  const Vec<D> b = pressure_slope<D>();
  const auto g = both_operators<D>(x, kernel, n0);
  Result r;
  int checked = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k].cwiseAbs().maxCoeff() > 5 * l0) continue;
    ++checked;
    r.paper_error = std::max(r.paper_error, (g.rho[k] * g.paper[k] - b).norm() / b.norm());
    r.corrected_error = std::max(r.corrected_error, (g.rho[k] * g.corrected[k] - b).norm() / b.norm());
    r.paper_along_rows = std::max(r.paper_along_rows, std::abs(g.rho[k] * g.paper[k][0] - b[0]) / b.norm());
  }
  CHECK(checked > 0);
  return r;
}

}  // namespace

TEST_CASE("corrected pressure gradient: exact on a lattice whose rows slide, where Eq. (p_grad) pushes them along") {
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  // Aligned rows: both exact (the p_hat part sums to zero on a complete symmetric neighbourhood).
  const Result aligned = compare<2>(sheared_lattice<2>(0.0, 0.0, 1), kernel, n0);
  CHECK(aligned.paper_error < 1e-12);
  CHECK(aligned.corrected_error < 1e-12);
  // Rows a quarter and a third of a spacing apart: the pairs with the row above and below no longer
  // cancel along x, and p_hat weighs them unequally.
  for (const Real offset : {0.25, 1.0 / 3.0}) {
    CAPTURE(offset);
    const Result r = compare<2>(sheared_lattice<2>(offset, 0.0, 1), kernel, n0);
    MESSAGE("rows offset by " << offset << " l0: Eq. (p_grad) off by " << r.paper_error << ", along the rows "
                              << r.paper_along_rows);
    CHECK(r.paper_along_rows > 0.01);
    CHECK(r.corrected_error < 1e-12);
  }
}

TEST_CASE("corrected pressure gradient: exact on a disordered cloud (2-D at r_e = 2.1 and 3.1 l0) and in 3-D") {
  for (const Real ratio : {2.1, 3.1}) {
    CAPTURE(ratio);
    const Kernel kernel{KernelType::spiky, ratio * l0};
    const Real n0 = lattice_constants<2>(kernel, l0).n0;
    const Result r = compare<2>(sheared_lattice<2>(0.3, 0.05, 7), kernel, n0);
    CHECK(r.paper_error > 0.005);
    CHECK(r.corrected_error < 1e-11);
  }
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<3>(kernel, l0).n0;
  const Result r = compare<3>(sheared_lattice<3>(0.25, 0.0, 3), kernel, n0);
  MESSAGE("3-D, layers offset by l0/4: Eq. (p_grad) off by " << r.paper_error);
  CHECK(r.paper_error > 0.01);
  CHECK(r.corrected_error < 1e-12);
}

TEST_CASE("corrected pressure gradient: Eq. (p_grad) on a free surface's top row, exact on the rows below") {
  // The top row of a lattice at r_e = 2.1 l0 has n_i = 0.70 n0 < 0.9 n0: it keeps Eq. (p_grad) (with
  // p_hat, repulsive, as the paper's surface needs); the row below is exact.
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  std::vector<Vec<2>> x;
  for (const Vec<2>& p : sheared_lattice<2>(0.25, 0.0, 1))
    if (p[1] <= 5 * l0 + 1e-12) x.push_back(p);  // the top row at y = 5 l0 is a free surface
  const Vec<2> b = pressure_slope<2>();
  const auto g = both_operators<2>(x, kernel, n0);
  int top = 0, below = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k][0]) > 5 * l0) continue;
    if (x[k][1] > 4.5 * l0) {
      ++top;
      CHECK((g.corrected[k] - g.paper[k]).norm() <= 1e-12 * g.paper[k].norm());
    } else if (x[k][1] > 3.5 * l0) {
      ++below;
      CHECK((g.rho[k] * g.corrected[k] - b).norm() <= 1e-12 * b.norm());
    }
  }
  CHECK(top > 0);
  CHECK(below > 0);
}

TEST_CASE("corrected pressure gradient: falls back to Eq. (p_grad) where the neighbours lie on one line") {
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  std::vector<Vec<2>> x;
  for (int m = -5; m <= 5; ++m) x.emplace_back(m * l0, 0.0);  // a single row: C is singular
  const auto g = both_operators<2>(x, kernel, n0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    CAPTURE(k);
    CHECK(g.corrected[k].allFinite());
    CHECK((g.corrected[k] - g.paper[k]).norm() <= 1e-12 * (1 + g.paper[k].norm()));
  }
}
