// The corrected strain-rate operator (mps/operators.hpp, docs/validation.md section 8) against the
// closed form E = (A + A^T) / 2 of a linear velocity field u = A x, where Eq. (srt) is not exact:
// a lattice whose rows slide past each other (a sheared flow's lattice), a disordered cloud; and its
// fall-back to Eq. (srt) on a free surface's top row and where the neighbours span fewer than D directions.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "support/mps_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"

using wcmps::Index;
using wcmps::Mat;
using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::mps;

namespace {

constexpr Real l0 = 0.1;

// A 2-D lattice of 21 x 21 whose row k is shifted along x by k * offset * l0 (rows sliding past each
// other as in simple shear); jitter: uniform random displacement of each particle, in units of l0.
std::vector<Vec<2>> sheared_lattice(Real offset, Real jitter, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<Real> uni(-1, 1);
  std::vector<Vec<2>> x;
  for (int k = -10; k <= 10; ++k)
    for (int m = -10; m <= 10; ++m)
      x.emplace_back((m + k * offset + jitter * uni(rng)) * l0, (k + jitter * uni(rng)) * l0);
  return x;
}

Mat<2> velocity_gradient() {
  Mat<2> a;
  a << 0.3, 2.5, -0.7, -0.1;  // shear, rotation and extension at once
  return a;
}

// E of Eq. (srt) and of the corrected operator for u = A x at every particle of x.
struct BothOperators {
  std::vector<Mat<2>> paper, corrected;
};
BothOperators both_operators(const std::vector<Vec<2>>& x, const Kernel& kernel, Real n0) {
  std::vector<Vec<2>> u(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) u[k] = velocity_gradient() * x[k];
  const auto grid = wcmps::mps::test::grid_around(x, kernel.re);
  BothOperators e{std::vector<Mat<2>>(x.size()), std::vector<Mat<2>>(x.size())};
  strain_rate<2>(grid, x, kernel, n0, u, e.paper);
  corrected_strain_rate<2>(grid, x, kernel, n0, u, e.corrected);
  return e;
}

// The errors of both at the particles within 5 spacings of the centre (complete neighbourhoods).
struct Result {
  Real paper_error = 0, corrected_error = 0;  // largest ||E - E_exact|| / ||E_exact||
};
Result compare(const std::vector<Vec<2>>& x, const Kernel& kernel, Real n0) {
  const Mat<2> a = velocity_gradient();
  const Mat<2> exact = 0.5 * (a + a.transpose());
  const auto [paper, corrected] = both_operators(x, kernel, n0);
  Result r;
  int checked = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k][0]) > 5 * l0 || std::abs(x[k][1]) > 5 * l0) continue;
    ++checked;
    r.paper_error = std::max(r.paper_error, (paper[k] - exact).norm() / exact.norm());
    r.corrected_error = std::max(r.corrected_error, (corrected[k] - exact).norm() / exact.norm());
  }
  CHECK(checked > 0);
  return r;
}

}  // namespace

TEST_CASE("corrected strain rate: exact on a lattice whose rows slide, where Eq. (srt) is not") {
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  // Aligned rows: both exact.
  const Result aligned = compare(sheared_lattice(0.0, 0.0, 1), kernel, n0);
  CHECK(aligned.paper_error < 1e-12);
  CHECK(aligned.corrected_error < 1e-12);
  // Rows half a spacing apart (a sheared flow passes through this every time its rows slide by
  // l0 / 2): the diagonal neighbours move in and out of the kernel and Eq. (srt) reads low.
  const Result half = compare(sheared_lattice(0.5, 0.0, 1), kernel, n0);
  MESSAGE("rows offset by l0/2: Eq. (srt) off by " << half.paper_error);
  CHECK(half.paper_error > 0.03);
  CHECK(half.corrected_error < 1e-12);
}

TEST_CASE("corrected strain rate: exact on a mildly disordered cloud for r_e = 2.1 and 3.1 l0") {
  // Displacements up to 0.05 l0 (the disorder a shifted flow keeps) leave n_i >= 0.9 n0; much
  // larger ones bring some interior particles below it, and those keep Eq. (srt).
  for (const Real ratio : {2.1, 3.1}) {
    CAPTURE(ratio);
    const Kernel kernel{KernelType::spiky, ratio * l0};
    const Real n0 = lattice_constants<2>(kernel, l0).n0;
    const Result r = compare(sheared_lattice(0.3, 0.05, 7), kernel, n0);
    CHECK(r.paper_error > 0.005);
    CHECK(r.corrected_error < 1e-11);
  }
}

TEST_CASE("corrected strain rate: Eq. (srt) on a free surface's top row, exact on the rows below") {
  // With r_e = 2.1 l0 the top row of a lattice has n_i = 0.70 n0 (< 0.9 n0: a surface particle,
  // which keeps Eq. (srt), docs/validation.md section 8); the row below misses only the neighbours
  // 2 l0 above, W = 1e-4, and is exact, where Eq. (srt) is not.
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  std::vector<Vec<2>> x;
  for (const Vec<2>& p : sheared_lattice(0.5, 0.0, 1))
    if (p[1] <= 5 * l0 + 1e-12) x.push_back(p);  // the top row at y = 5 l0 is a free surface
  const Mat<2> a = velocity_gradient();
  const Mat<2> exact = 0.5 * (a + a.transpose());
  const auto [paper, corrected] = both_operators(x, kernel, n0);
  int top = 0, below = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (std::abs(x[k][0]) > 5 * l0) continue;
    if (x[k][1] > 4.5 * l0) {
      ++top;
      CHECK((corrected[k] - paper[k]).norm() <= 1e-14 * paper[k].norm());
    } else if (x[k][1] > 3.5 * l0) {
      ++below;
      CHECK((corrected[k] - exact).norm() <= 1e-12 * exact.norm());
      CHECK((paper[k] - exact).norm() > 0.03 * exact.norm());
    }
  }
  CHECK(top > 0);
  CHECK(below > 0);
}

TEST_CASE("corrected strain rate: falls back to Eq. (srt) where the neighbours lie on one line") {
  const Kernel kernel{KernelType::spiky, 2.1 * l0};
  const Real n0 = lattice_constants<2>(kernel, l0).n0;
  std::vector<Vec<2>> x;
  for (int m = -5; m <= 5; ++m) x.emplace_back(m * l0, 0.0);  // a single row: C is singular
  const auto [paper, corrected] = both_operators(x, kernel, n0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    CAPTURE(k);
    CHECK(corrected[k].allFinite());
    CHECK((corrected[k] - paper[k]).norm() <= 1e-14 * (1 + paper[k].norm()));
  }
}
