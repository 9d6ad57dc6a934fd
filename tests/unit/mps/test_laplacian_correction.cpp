// The corrected viscous Laplacian (mps::laplacian_correction, ViscousInput::pair_factor;
// docs/validation.md section 8): operator II (Eq. SS2) with each pair weighed by
// e_ij . (A_i + A_j) e_ij / 2 against the closed form div(eta grad u) = eta tr(H) (per component) of
// a quadratic velocity field u = (x^T H x / 2 + g . x) (1, 0), on a lattice whose rows slide past
// each other (a sheared flow's lattice), where the paper's weighting is not exact; A = I on the
// perfect lattice; the free-surface fall-back; a 3-D sheared lattice; the implicit operator's matrix
// is the same operator, and symmetric.
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "support/mps_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/stepping/implicit_viscosity.hpp"
#include "wcmps/stepping/viscous_term.hpp"

using namespace wcmps;
using namespace wcmps::mps;

namespace {

constexpr Real l0 = 0.1;
constexpr int half = 10;  // (2 half + 1)^D points

// Row k (along the last axis) shifted along x by k * offset * l0.
template <int D>
std::vector<Vec<D>> sheared_lattice(Real offset) {
  std::vector<Vec<D>> x;
  const int n = 2 * half + 1;
  int total = 1;
  for (int a = 0; a < D; ++a) total *= n;
  for (int k = 0; k < total; ++k) {
    Vec<D> p;
    int rest = k;
    for (int a = 0; a < D; ++a) {
      p[a] = Real(rest % n - half) * l0;
      rest /= n;
    }
    p[0] += p[D - 1] * offset;
    x.push_back(p);
  }
  return x;
}

template <int D>
Real quadratic(const Vec<D>& x) {  // x^T H x / 2 + g . x with H = [[0.4, 0.3, ..], [0.3, 2, ..], ..]
  Mat<D> h = Mat<D>::Identity() * 0.7;
  h(0, 0) = 0.4;
  h(D - 1, D - 1) = 2.0;
  h(0, 1) = h(1, 0) = 0.3;
  Vec<D> g = Vec<D>::Constant(0.5);
  return 0.5 * x.dot(h * x) + g.dot(x);
}
template <int D>
Real trace_h() {
  return 0.4 + 2.0 + 0.7 * (D - 2);
}

// Operator II at every particle for u = (quadratic, 0, ...) and eta = 1.5, with or without the
// correction; the relative error against 1.5 tr(H) over the particles whose neighbourhood is complete.
template <int D>
struct Errors {
  Real paper = 0, corrected = 0;
  std::vector<Mat<D>> a;
};
template <int D>
Errors<D> errors(Real offset, Real re_over_l0) {
  const auto x = sheared_lattice<D>(offset);
  const Kernel kernel{KernelType::koshizuka, re_over_l0 * l0};
  const LatticeConstants lc = lattice_constants<D>(kernel, l0);
  const auto grid = test::grid_around<D>(x, kernel.re);
  std::vector<Vec<D>> u(x.size(), Vec<D>::Zero());
  for (std::size_t k = 0; k < x.size(); ++k) u[k][0] = quadratic<D>(x[k]);
  const std::vector<Real> eta(x.size(), 1.5);
  const std::vector<std::uint8_t> no_walls(x.size(), 0);
  Errors<D> e;
  e.a.resize(x.size());
  laplacian_correction<D>(grid, x, kernel, lc.n0, lc.lambda, e.a);
  std::vector<Vec<D>> out(x.size());
  std::vector<Mat<D>> stress;
  const Real exact = 1.5 * trace_h<D>();
  for (const bool corrected : {false, true}) {
    ViscousInput<D> in{grid, x, u, eta, no_walls, kernel, lc.n0, lc.lambda};
    if (corrected) in.laplacian_correction = e.a;
    viscous_term<D>(ViscousOperator::harmonic_mean, in, out, stress);
    Real worst = 0;
    int checked = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      // 2 r_e from the edges in the lattice's own (unsheared) coordinates: the neighbours' own
      // neighbourhoods are complete too.
      const Real inside = half * l0 - 2 * kernel.re;
      bool inner = std::abs(x[k][0] - offset * x[k][D - 1]) <= inside;
      for (int a = 1; a < D; ++a) inner = inner && std::abs(x[k][a]) <= inside;
      if (!inner) continue;
      ++checked;
      worst = std::max(worst, std::abs(out[k][0] - exact) / exact);
      for (int a = 1; a < D; ++a) CHECK(std::abs(out[k][a]) < 1e-12);
    }
    CHECK(checked > 0);
    (corrected ? e.corrected : e.paper) = worst;
  }
  return e;
}

}  // namespace

TEST_CASE("corrected Laplacian: A = I on the perfect lattice, where the paper's weighting is already exact") {
  for (const Real re : {2.1, 3.1}) {
    const Errors<2> e = errors<2>(0.0, re);
    MESSAGE("r_e ", re, " l0: paper ", e.paper, ", corrected ", e.corrected);
    CHECK(e.paper < 1e-10);
    CHECK(e.corrected < 1e-10);
    const std::size_t centre = e.a.size() / 2;
    CHECK((e.a[centre] - Mat<2>::Identity()).norm() < 1e-12);
  }
}

TEST_CASE("corrected Laplacian: exact on a lattice whose rows slide, where the paper's weighting is not") {
  Real mean_paper = 0;
  int samples = 0;
  for (const Real offset : {0.1, 0.25, 0.4, 0.5}) {
    const Errors<2> e = errors<2>(offset, 2.1);
    MESSAGE("offset ", offset, " l0: paper ", e.paper, ", corrected ", e.corrected);
    CHECK(e.corrected < 1e-10);
    mean_paper += e.paper;
    ++samples;
  }
  // The paper's weighting is off by a few per cent at these offsets (2.2 % at a quarter spacing).
  CHECK(mean_paper / samples > 0.005);
  const Errors<3> e3 = errors<3>(0.25, 2.1);
  MESSAGE("3-D, offset 0.25 l0: paper ", e3.paper, ", corrected ", e3.corrected);
  CHECK(e3.corrected < 1e-10);
  CHECK(e3.paper > 0.005);
}

TEST_CASE("corrected Laplacian: a free-surface particle (n_i < 0.9 n0) keeps A = I") {
  // The top row of the sheared lattice has half a neighbourhood.
  const auto x = sheared_lattice<2>(0.25);
  const Kernel kernel{KernelType::koshizuka, 2.1 * l0};
  const LatticeConstants lc = lattice_constants<2>(kernel, l0);
  const auto grid = test::grid_around<2>(x, kernel.re);
  std::vector<Mat<2>> a(x.size(), Mat<2>::Zero());
  laplacian_correction<2>(grid, x, kernel, lc.n0, lc.lambda, a);
  int top = 0, inner_not_identity = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    if (x[k][1] > (half - 0.5) * l0) {
      ++top;
      CHECK(a[k] == Mat<2>::Identity());
    } else if (std::abs(x[k][0] - x[k][1] * 0.25) < 2 * l0 && std::abs(x[k][1]) < 2 * l0 &&
               (a[k] - Mat<2>::Identity()).norm() > 1e-3) {
      ++inner_not_identity;
    }
  }
  CHECK(top == 2 * half + 1);
  CHECK(inner_not_identity > 0);  // and inside, the correction is at work
}

TEST_CASE("corrected Laplacian: the implicit matrix is the explicit operator, symmetric and diagonally dominant") {
  const auto x = sheared_lattice<2>(0.3);
  const Kernel kernel{KernelType::koshizuka, 2.1 * l0};
  const LatticeConstants lc = lattice_constants<2>(kernel, l0);
  const auto grid = test::grid_around<2>(x, kernel.re);
  std::vector<Mat<2>> a(x.size());
  laplacian_correction<2>(grid, x, kernel, lc.n0, lc.lambda, a);
  std::vector<Vec<2>> u(x.size());
  std::vector<Real> eta(x.size()), rho(x.size(), 2.0);
  for (std::size_t k = 0; k < x.size(); ++k) {
    u[k] = Vec<2>(quadratic<2>(x[k]), std::sin(7 * x[k][0]));
    eta[k] = 0.5 + x[k][1] * x[k][1];  // a varying viscosity
  }
  const std::vector<std::uint8_t> no_walls(x.size(), 0);
  ViscousInput<2> in{grid, x, u, eta, no_walls, kernel, lc.n0, lc.lambda};
  in.laplacian_correction = a;
  std::vector<Vec<2>> explicit_term(x.size());
  std::vector<Mat<2>> stress;
  viscous_term<2>(ViscousOperator::harmonic_mean, in, explicit_term, stress);
  const Real dt = 1e-3;
  ImplicitViscousOperator<2> op;
  op.assemble(in, rho, dt);
  REQUIRE(op.rows() == x.size());
  std::vector<Vec<2>> compact(x.size()), product(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) compact[static_cast<std::size_t>(op.row_of(k))] = u[k];
  op.multiply(compact, product);
  Real worst = 0, scale = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    // A u = rho u / dt - (explicit viscous term)
    const Vec<2> expected = rho[k] / dt * u[k] - explicit_term[k];
    worst = std::max(worst, (product[static_cast<std::size_t>(op.row_of(k))] - expected).norm());
    scale = std::max(scale, explicit_term[k].norm());
  }
  CHECK(worst <= 1e-9 * scale);
  const auto m = op.matrix();
  CHECK((Eigen::SparseMatrix<Real>(m - Eigen::SparseMatrix<Real>(m.transpose()))).norm() == 0.0);
  for (std::size_t r = 0; r < op.rows(); ++r) {
    Real off = 0;
    for (std::size_t c = 0; c < op.rows(); ++c)
      if (c != r) off += std::abs(op.entry(r, c));
    CHECK(op.entry(r, r) >= off);
  }
}

TEST_CASE("corrected Laplacian: the paper's weighting reads u = y^2 1.3 % low on average over the rows' offsets") {
  // The figures docs/validation.md section 8 and the scene key quote: at r_e = 2.1 l0 (Koshizuka),
  // operator II at the centre of a lattice whose row k is offset by k * offset * l0, for
  // u = (y^2, 0) and a uniform viscosity, against the exact 2 eta; 100 offsets in [0, 1).
  const Kernel kernel{KernelType::koshizuka, 2.1 * l0};
  const LatticeConstants lc = lattice_constants<2>(kernel, l0);
  Real mean_paper = 0, quarter = 0, half_offset = 0, worst_corrected = 0;
  const int offsets = 100;
  for (int k = 0; k < offsets; ++k) {
    const Real offset = Real(k) / offsets;
    const auto x = sheared_lattice<2>(offset);
    const auto grid = test::grid_around<2>(x, kernel.re);
    std::vector<Vec<2>> u(x.size(), Vec<2>::Zero());
    for (std::size_t p = 0; p < x.size(); ++p) u[p][0] = x[p][1] * x[p][1];
    const std::vector<Real> eta(x.size(), 1.0);
    const std::vector<std::uint8_t> no_walls(x.size(), 0);
    std::vector<Mat<2>> a(x.size()), stress;
    laplacian_correction<2>(grid, x, kernel, lc.n0, lc.lambda, a);
    std::vector<Vec<2>> out(x.size());
    const std::size_t centre = x.size() / 2;  // the particle at the origin
    REQUIRE(x[centre].norm() < 1e-12);
    ViscousInput<2> in{grid, x, u, eta, no_walls, kernel, lc.n0, lc.lambda};
    viscous_term<2>(ViscousOperator::harmonic_mean, in, out, stress);
    const Real paper = out[centre][0] / 2.0;
    in.laplacian_correction = a;
    viscous_term<2>(ViscousOperator::harmonic_mean, in, out, stress);
    worst_corrected = std::max(worst_corrected, std::abs(out[centre][0] / 2.0 - 1));
    mean_paper += paper / offsets;
    if (k == 25) quarter = paper;
    if (k == 50) half_offset = paper;
  }
  MESSAGE("paper / exact: mean " << mean_paper << ", offset 0.25 l0 " << quarter << ", 0.5 l0 " << half_offset
                                 << "; corrected: largest error " << worst_corrected);
  CHECK(mean_paper == doctest::Approx(0.987).epsilon(0.002));
  CHECK(quarter == doctest::Approx(0.978).epsilon(0.002));
  CHECK(half_offset == doctest::Approx(1.007).epsilon(0.002));
  CHECK(worst_corrected < 1e-10);
}
