// The MPS operators on perfect lattices (interior particles: every neighbour present), their
// closed forms, the active mask and argument validation.
//
// Why the lattice results are exact: on a complete square (cubic) neighbourhood the kernel
// moments are
//   sum_j W_ij r_ij = 0                         (odd moments vanish by symmetry),
//   sum_j W_ij e_ij (x) e_ij = (n0 / D) I       (the 4-fold (cubic) symmetry makes the second
//                                               moment isotropic),
//   sum_j W_ij r_ij^2 = lambda n0               (the definition of lambda from the lattice).
// Hence for f = a + g.x the MPS gradient is (D/n0) sum W (g.r) r / r^2 = (D/n0)(n0/D) g = g, for
// F = b + A x the divergence is tr A and the strain rate (A + A^T)/2, and for f = |x|^2
// (f_j - f_i = 2 x_i.r_ij + r_ij^2) the Laplacian is (2D/(lambda n0)) lambda n0 = 2D. All hold to
// round-off, because n0 and lambda are the lattice sums themselves (with the continuous-integral
// lambda the Laplacian would be off by the ratio of the two lambdas; see below). Round-off: the
// lattice coordinates (multiples of 0.1) are not exact binary fractions and each neighbour sum
// has 30-250 terms; the measured relative errors are below 1e-13, we assert 1e-12.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <type_traits>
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

constexpr Real tol = 1e-12;  // relative, for the exact-to-round-off lattice results

template <int D>
struct LatticeCase {
  Kernel kernel;
  Real l0;
  std::array<int, D> count;
  std::vector<Vec<D>> x;
  std::vector<Index> interior;  // particles at >= ceil(re/l0) lattice steps from every edge
  LatticeConstants c;
};

template <int D>
LatticeCase<D> lattice_case(KernelType type, Real ratio, int n) {
  LatticeCase<D> lc;
  lc.l0 = 0.1;
  lc.kernel = Kernel{type, ratio * lc.l0};
  lc.count.fill(n);
  // Centred on the origin: keeps |x| ~ 1 and the round-off of |x|^2 small.
  const Vec<D> origin = Vec<D>::Constant(-0.5 * (n - 1) * lc.l0);
  lc.x = wcmps::mps::test::make_lattice<D>(lc.count, lc.l0, origin);
  const int m = static_cast<int>(std::ceil(ratio));
  for (std::size_t k = 0; k < lc.x.size(); ++k) {
    std::size_t rest = k;
    bool inside = true;
    for (int a = 0; a < D; ++a) {
      const auto c = static_cast<int>(rest % static_cast<std::size_t>(n));
      rest /= static_cast<std::size_t>(n);
      inside = inside && c >= m && c <= n - 1 - m;
    }
    if (inside) lc.interior.push_back(static_cast<Index>(k));
  }
  lc.c = lattice_constants<D>(lc.kernel, lc.l0);
  return lc;
}

template <int D>
Mat<D> some_matrix() {
  Mat<D> a;
  for (int r = 0; r < D; ++r) {
    for (int c = 0; c < D; ++c) a(r, c) = 0.3 * (r + 1) - 0.7 * c + 0.11 * r * c + (r == c ? 1.5 : 0);
  }
  return a;
}

template <int D>
void check_lattice_exactness(KernelType type, Real ratio, int n) {
  const auto lc = lattice_case<D>(type, ratio, n);
  CAPTURE(kernel_name(type));
  CAPTURE(ratio);
  CAPTURE(D);
  REQUIRE(lc.interior.size() >= 27);
  const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
  const std::size_t np = lc.x.size();
  const Real n0 = lc.c.n0;
  const Real lambda = lc.c.lambda;

  Vec<D> g;
  for (int a = 0; a < D; ++a) g[a] = 0.8 - 1.9 * a + 0.4 * a * a;
  const Mat<D> A = some_matrix<D>();
  Vec<D> b;
  for (int a = 0; a < D; ++a) b[a] = 2.0 + a;

  std::vector<Real> f(np), quad(np), xsq(np), ones(np, 1.0);
  std::vector<Vec<D>> F(np), Fq(np);
  for (std::size_t k = 0; k < np; ++k) {
    const Vec<D>& p = lc.x[k];
    f[k] = 3.0 + g.dot(p);
    quad[k] = p.squaredNorm();
    xsq[k] = p[0] * p[0];
    F[k] = b + A * p;
    Fq[k] = Vec<D>::Constant(p.squaredNorm());
    Fq[k][1] = 3 * p[0] * p[0] - p[1] * p[1];  // Laplacian 6 - 2 = 4
  }

  std::vector<Real> nd(np), avg(np), div(np), lap(np), lapx(np), sm(np), sm1(np);
  std::vector<Vec<D>> grad(np), lapv(np);
  std::vector<Mat<D>> E(np);
  number_density<D>(grid, lc.x, lc.kernel, nd);
  weighted_average<D>(grid, lc.x, lc.kernel, n0, f, avg);
  gradient<D>(grid, lc.x, lc.kernel, n0, f, grad);
  divergence<D>(grid, lc.x, lc.kernel, n0, F, div);
  laplacian<D>(grid, lc.x, lc.kernel, n0, lambda, quad, lap);
  laplacian<D>(grid, lc.x, lc.kernel, n0, lambda, xsq, lapx);
  laplacian<D>(grid, lc.x, lc.kernel, n0, lambda, Fq, lapv);
  strain_rate<D>(grid, lc.x, lc.kernel, n0, F, E);
  smoothed<D>(grid, lc.x, lc.kernel, f, sm);
  smoothed<D>(grid, lc.x, lc.kernel, ones, sm1);

  const Mat<D> E_exact = 0.5 * (A + A.transpose());
  for (const Index i : lc.interior) {
    const auto k = static_cast<std::size_t>(i);
    CAPTURE(i);
    CHECK(std::abs(nd[k] - n0) <= tol * n0);
    CHECK(std::abs(avg[k] - f[k]) <= tol * std::abs(f[k]));
    CHECK((grad[k] - g).norm() <= tol * g.norm());
    CHECK(std::abs(div[k] - A.trace()) <= tol * A.norm());
    CHECK(std::abs(lap[k] - 2 * D) <= tol * 2 * D);
    CHECK(std::abs(lapx[k] - 2) <= tol * 2);
    CHECK(std::abs(lapv[k][0] - 2 * D) <= tol * 2 * D);
    CHECK(std::abs(lapv[k][1] - 4) <= tol * 4);
    CHECK((E[k] - E_exact).norm() <= tol * E_exact.norm());
    CHECK(E[k] == E[k].transpose());  // symmetric by construction, bitwise
    CHECK(std::abs(sm[k] - f[k]) <= tol * std::abs(f[k]));
  }
  // The normalised smoothing reproduces a constant everywhere, edge particles included.
  for (std::size_t k = 0; k < np; ++k) CHECK(std::abs(sm1[k] - 1) <= 1e-15);
}

}  // namespace

TEST_CASE("mps operators: 2-D lattice, linear and quadratic fields are exact in the interior") {
  for (const Real ratio : {2.1, 3.1, 4.0}) check_lattice_exactness<2>(KernelType::spiky, ratio, 21);
  for (const Real ratio : {2.1, 3.1}) check_lattice_exactness<2>(KernelType::koshizuka, ratio, 21);
}

TEST_CASE("mps operators: 3-D lattice, linear and quadratic fields are exact in the interior") {
  check_lattice_exactness<3>(KernelType::spiky, 2.1, 11);
  check_lattice_exactness<3>(KernelType::spiky, 3.1, 13);
  check_lattice_exactness<3>(KernelType::koshizuka, 2.1, 11);
}

TEST_CASE("mps operators: the Laplacian is exact only with lambda from the lattice") {
  // With the continuous-integral lambda = int W r^2 / int W = re^2 / 7 (2-D spiky) the Laplacian
  // of |x|^2 comes out as 2D * lambda_lattice / lambda_integral instead of 2D: the lattice value
  // is what makes the operator consistent on the discrete lattice.
  const auto lc = lattice_case<2>(KernelType::spiky, 3.1, 21);
  const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
  const Real lambda_integral = lc.kernel.re * lc.kernel.re / 7;
  std::vector<Real> quad(lc.x.size()), lap(lc.x.size());
  for (std::size_t k = 0; k < lc.x.size(); ++k) quad[k] = lc.x[k].squaredNorm();
  laplacian<2>(grid, lc.x, lc.kernel, lc.c.n0, lambda_integral, quad, lap);
  const Real expected = 4 * lc.c.lambda / lambda_integral;  // 4 * 1.8441 / 1.3729 = 5.373
  for (const Index i : lc.interior) {
    CHECK(lap[static_cast<std::size_t>(i)] == doctest::Approx(expected).epsilon(1e-12));
  }
  CHECK(expected == doctest::Approx(5.373).epsilon(1e-3));
}

TEST_CASE("mps operators: strain-rate norm of simple shear is gdot / 2") {
  const Real gdot = 3.7;
  // Closed form: E = [[0, gdot/2], [gdot/2, 0]] -> ||E'|| = gdot/2.
  Mat<2> e2;
  e2 << 0, gdot / 2, gdot / 2, 0;
  CHECK(strain_rate_norm<2>(e2) == doctest::Approx(gdot / 2).epsilon(1e-15));
  // An isotropic E has no deviator.
  CHECK(strain_rate_norm<3>(Mat<3>(2.5 * Mat<3>::Identity())) == 0.0);
  // Uniaxial extension diag(a, -a): E' = E, E':E' = 2a^2, ||E'|| = a.
  Mat<2> ext;
  ext << 1.25, 0, 0, -1.25;
  CHECK(strain_rate_norm<2>(ext) == doctest::Approx(1.25).epsilon(1e-15));

  // Through the MPS operator on lattices: u = (gdot y, 0[, 0]).
  auto check = [gdot]<int D>(std::integral_constant<int, D>, int n) {
    const auto lc = lattice_case<D>(KernelType::spiky, 3.1, n);
    const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
    std::vector<Vec<D>> u(lc.x.size(), Vec<D>::Zero());
    for (std::size_t k = 0; k < lc.x.size(); ++k) u[k][0] = gdot * lc.x[k][1];
    std::vector<Mat<D>> E(lc.x.size());
    std::vector<Real> norm(lc.x.size());
    strain_rate<D>(grid, lc.x, lc.kernel, lc.c.n0, u, E);
    strain_rate_norm<D>(E, norm);
    for (const Index i : lc.interior) {
      const auto k = static_cast<std::size_t>(i);
      CHECK(norm[k] == doctest::Approx(gdot / 2).epsilon(1e-12));
      CHECK(E[k](0, 1) == doctest::Approx(gdot / 2).epsilon(1e-12));
      CHECK(std::abs(E[k](0, 0)) <= 1e-12 * gdot);
    }
  };
  check(std::integral_constant<int, 2>{}, 21);
  check(std::integral_constant<int, 3>{}, 13);
}

TEST_CASE("mps operators: pressure gradient with p_hat") {
  const Real rho0 = 1600;

  SUBCASE("linear p on the 2-D and 3-D lattice: exact g / rho in the interior") {
    // Closed form: p = p0 + g.x, p_hat_i = p_i - max_j g.r_ij (the lowest neighbour), so
    //   out_i = D/(rho_i n0) [sum (p_j - p_i) e W / r + (p_i - p_hat_i) sum e W / r]
    //         = g / rho_i + (p_i - p_hat_i) (D/(rho_i n0)) sum e_ij W_ij / r_ij = g / rho_i,
    // since sum e W / r = 0 on a complete symmetric neighbourhood: the p_hat shift does not bias
    // the interior gradient (it does near a free surface: test_free_surface.cpp).
    auto check = [rho0]<int D>(std::integral_constant<int, D>, int n) {
      const auto lc = lattice_case<D>(KernelType::spiky, 3.1, n);
      const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
      Vec<D> g = Vec<D>::Zero();
      g[D - 1] = -rho0 * 9.81;  // hydrostatic-like, plus a horizontal part
      g[0] = 350.0;
      std::vector<Real> p(lc.x.size()), rho(lc.x.size());
      for (std::size_t k = 0; k < lc.x.size(); ++k) {
        p[k] = 1e4 + g.dot(lc.x[k]);
        rho[k] = rho0 * (1 + 0.01 * static_cast<Real>(k % 3));  // per-particle rho_i
      }
      std::vector<Vec<D>> out(lc.x.size());
      pressure_gradient<D>(grid, lc.x, lc.kernel, lc.c.n0, p, rho, out);
      for (const Index i : lc.interior) {
        const auto k = static_cast<std::size_t>(i);
        // Round-off: the terms (p_j - p_hat_i) reach 2 |g| re and cancel to |g| n0/D.
        CHECK((out[k] - g / rho[k]).norm() <= 1e-11 * g.norm() / rho[k]);
      }
    };
    check(std::integral_constant<int, 2>{}, 21);
    check(std::integral_constant<int, 3>{}, 13);
  }

  SUBCASE("constant p gives exactly zero everywhere, edges included") {
    const auto lc = lattice_case<2>(KernelType::spiky, 3.1, 15);
    const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
    std::vector<Real> p(lc.x.size(), 12345.678), rho(lc.x.size(), rho0);
    std::vector<Vec<2>> out(lc.x.size());
    pressure_gradient<2>(grid, lc.x, lc.kernel, lc.c.n0, p, rho, out);
    for (const auto& v : out) CHECK(v == Vec<2>::Zero());
  }

  SUBCASE("two particles: the higher-pressure one pushes, the pair term is repulsive") {
    // p_1 = 5 > p_2 = 3, so p_hat = 3 for both. Particle 1: (p_2 - p_hat) = 0 -> out_1 = 0.
    // Particle 2: out_2 = D/(rho n0) (p_1 - p_hat) W(r) / r e_21, pointing at particle 1, so the
    // force -out_2 pushes particle 2 away.
    const Kernel w{KernelType::spiky, 0.31};
    const Real n0 = 2.2414;
    std::vector<Vec<2>> x = {Vec<2>(0.1, 0.2), Vec<2>(0.25, 0.28)};
    CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.31);
    grid.build(x);
    std::vector<Real> p = {5, 3}, rho = {2, 2};
    std::vector<Vec<2>> out(2);
    pressure_gradient<2>(grid, x, w, n0, p, rho, out);
    const Vec<2> r21 = x[0] - x[1];
    const Real r = r21.norm();
    const Vec<2> expected = (2.0 / (2.0 * n0)) * (5.0 - 3.0) * w(r) / r * (r21 / r);
    CHECK(out[0] == Vec<2>::Zero());
    CHECK((out[1] - expected).norm() <= 1e-14 * expected.norm());
    CHECK(out[1].dot(r21) > 0);
  }
}

TEST_CASE("mps operators: smoothed is 0 without neighbours and weighted_average uses n0") {
  const Kernel w{KernelType::spiky, 0.3};
  std::vector<Vec<2>> x = {Vec<2>(0.1, 0.1), Vec<2>(0.2, 0.1), Vec<2>(0.9, 0.9)};
  CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.3);
  grid.build(x);
  std::vector<Real> f = {1.0, 4.0, 7.0}, sm(3), avg(3);
  smoothed<2>(grid, x, w, f, sm);
  CHECK(sm[0] == 4.0);  // only neighbour: particle 1 (j != i)
  CHECK(sm[1] == 1.0);
  CHECK(sm[2] == 0.0);  // isolated
  const Real n0 = 2.0;
  weighted_average<2>(grid, x, w, n0, f, avg);
  CHECK(avg[0] == doctest::Approx(4.0 * w(0.1) / n0).epsilon(1e-15));
  CHECK(avg[2] == 0.0);
  std::vector<Vec<2>> fv = {Vec<2>(1, -1), Vec<2>(4, -4), Vec<2>(7, -7)}, smv(3);
  smoothed<2>(grid, x, w, fv, smv);
  CHECK(smv[0] == Vec<2>(4, -4));
  CHECK(smv[2] == Vec<2>::Zero());
}

TEST_CASE("mps operators: the active mask restricts the targets, not the neighbours") {
  const auto lc = lattice_case<2>(KernelType::spiky, 2.1, 9);
  const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
  const std::size_t np = lc.x.size();
  std::vector<std::uint8_t> active(np, 0);
  for (std::size_t k = 0; k < np; k += 3) active[k] = 1;
  std::vector<Real> all(np), some(np, -1.0);
  number_density<2>(grid, lc.x, lc.kernel, all);
  number_density<2>(grid, lc.x, lc.kernel, some, active);
  for (std::size_t k = 0; k < np; ++k) {
    if (active[k]) {
      CHECK(some[k] == all[k]);
    } else {
      CHECK(some[k] == -1.0);  // untouched
    }
  }
}

TEST_CASE("mps operators: bad arguments throw before anything is written") {
  const auto lc = lattice_case<2>(KernelType::spiky, 2.1, 7);
  const auto grid = wcmps::mps::test::grid_around(lc.x, lc.kernel.re);
  const std::size_t np = lc.x.size();
  std::vector<Real> f(np, 1.0), out(np, -1.0), shortv(np - 1);
  std::vector<Vec<2>> vout(np, Vec<2>::Constant(-1.0));
  std::vector<Vec<2>> fewer(lc.x.begin(), lc.x.end() - 1);
  const Real n0 = lc.c.n0;
  CHECK_THROWS_AS(number_density<2>(grid, fewer, lc.kernel, shortv), std::invalid_argument);
  CHECK_THROWS_AS(number_density<2>(grid, lc.x, lc.kernel, shortv), std::invalid_argument);
  CHECK_THROWS_AS(gradient<2>(grid, lc.x, lc.kernel, n0, shortv, vout), std::invalid_argument);
  CHECK_THROWS_AS(gradient<2>(grid, lc.x, lc.kernel, 0.0, f, vout), std::invalid_argument);
  CHECK_THROWS_AS(laplacian<2>(grid, lc.x, lc.kernel, n0, -1.0, f, out), std::invalid_argument);
  CHECK_THROWS_AS(laplacian<2>(grid, lc.x, lc.kernel, n0, std::numeric_limits<Real>::quiet_NaN(), f, out),
                  std::invalid_argument);
  std::vector<std::uint8_t> bad_mask(np + 1, 1);
  CHECK_THROWS_AS(number_density<2>(grid, lc.x, lc.kernel, out, bad_mask), std::invalid_argument);
  const Kernel too_wide{KernelType::spiky, 2 * lc.kernel.re};  // exceeds the cell size
  CHECK_THROWS_AS(number_density<2>(grid, lc.x, too_wide, out), std::invalid_argument);
  CHECK_THROWS_AS(number_density<2>(grid, lc.x, Kernel{KernelType::spiky, 0.0}, out), std::invalid_argument);
  std::vector<Real> rho_short(np - 1, 1.0);
  CHECK_THROWS_AS(pressure_gradient<2>(grid, lc.x, lc.kernel, n0, f, rho_short, vout), std::invalid_argument);
  std::vector<Mat<2>> E(np, Mat<2>::Zero());
  CHECK_THROWS_AS(strain_rate_norm<2>(E, shortv), std::invalid_argument);
  for (const Real v : out) CHECK(v == -1.0);
  for (const auto& v : vout) CHECK(v == Vec<2>::Constant(-1.0));
}
