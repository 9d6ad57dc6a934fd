// The three viscous operators of Sec. 3.3.2 (viscous_term) on a perfect square lattice, uniform
// or piecewise-constant viscosity, no walls.
//
// Why the lattice results are exact (see also tests/unit/mps/test_operators.cpp): on a complete
// square neighbourhood the odd kernel moments vanish, sum_j W e (x) e = (n0/D) I, and
// sum_j W r^2 = lambda n0 with n0, lambda the lattice sums themselves. Hence
// - linear u = b + A x: lap u = (2D/(lambda n0)) A sum W r = 0 (operators I and II), and the
//   MPS velocity gradient is exactly A, so operator III's stress 2 eta sym(A) is uniform and its
//   divergence is zero;
// - u = (y^2, 0) (true div tau = eta lap u = (2 eta, 0); div u = 0): u_j - u_i = 2 y_i dy + dy^2,
//   so (I, II) lap u = (2D/(lambda n0)) sum W dy^2 = (2D/(lambda n0)) lambda n0 / D = 2: exact;
//   (III) the stress is tau_xy = eta (D/n0) sum W (2 y_i dy + dy^2) dy / r^2 = 2 eta y_i (the
//   dy^3 moment vanishes) and tau_xx = tau_yy = 0, exactly, at every particle whose own
//   neighbourhood is complete; its divergence (D/n0) sum (tau_j - tau_i) r / r^2 W is then
//   exactly (2 eta, 0), but only where every neighbour's stress is exact: at depth >= 2 r_e
//   from the lattice edge. The double approximation reaches twice as far as the single one:
//   between r_e and 2 r_e deep, operator III is wrong (measured below), I and II are exact.
// Round-off: coordinates are multiples of 0.01 centred on 0 (|y| <= 0.15), y_j^2 - y_i^2 loses
// about (y/dl)^2 ~ 200 ulps relative to the result, the sums have ~30 terms: the relative error
// stays below 1e-11; we assert 1e-10 (1e-9 for operator III, which sums twice).
#include <doctest/doctest.h>

#include <cmath>
#include <vector>

#include "support/mps_test_support.hpp"
#include "support/physics_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/stepping/viscous_term.hpp"

using namespace wcmps;
using namespace wcmps::mps;
using wcmps::physics_test::rel;

namespace {

constexpr Real dl = 0.01;
constexpr int N = 31;  // 31 x 31 lattice: r_e = 3.1 dl, so the 2 r_e-deep core (depth >= 6 steps) is 19 x 19

struct Lattice {
  std::vector<Vec<2>> x;
  std::vector<int> depth;  // lattice steps to the nearest edge
  Kernel kernel{KernelType::spiky, 3.1 * dl};
  LatticeConstants lc{};
  CellGrid<2> grid;
  std::vector<std::uint8_t> no_walls;
  Lattice()
      : x(test::make_lattice<2>({N, N}, dl, Vec<2>(-0.5 * (N - 1) * dl, -0.5 * (N - 1) * dl))),
        grid(test::grid_around<2>(x, 3.1 * dl)) {
    lc = lattice_constants<2>(kernel, dl);
    no_walls.assign(x.size(), 0);
    for (int k = 0; k < N * N; ++k) {
      const int i = k % N, j = k / N;
      depth.push_back(std::min({i, j, N - 1 - i, N - 1 - j}));
    }
  }
  std::vector<Vec<2>> apply(ViscousOperator op, const std::vector<Vec<2>>& u, const std::vector<Real>& eta) const {
    std::vector<Vec<2>> out(x.size(), Vec<2>::Constant(std::nan("")));
    std::vector<Mat<2>> stress(x.size());
    ViscousInput<2> in{grid, x, u, eta, no_walls, kernel, lc.n0, lc.lambda};
    viscous_term<2>(op, in, out, stress);
    return out;
  }
};

// Depth (in lattice steps) from which a particle's neighbourhood is complete: r_e = 3.1 dl.
constexpr int complete = 3;        // neighbours lie within |offset| <= 3 steps (3 dl < r_e = 3.1 dl < 4 dl)
constexpr int complete_twice = 6;  // and their neighbours within 6 steps

const ViscousOperator all_ops[] = {ViscousOperator::target_viscosity, ViscousOperator::harmonic_mean,
                                   ViscousOperator::stress_divergence};
const char* name(ViscousOperator op) {
  return op == ViscousOperator::target_viscosity ? "I" : op == ViscousOperator::harmonic_mean ? "II" : "III";
}

}  // namespace

TEST_CASE("physics: viscous operators I - II - III vanish for a linear velocity field") {
  const Lattice L;
  const Real eta = 0.7;
  const std::vector<Real> visc(L.x.size(), eta);
  Mat<2> A;
  A << 0.3, -1.2, 0.8, 0.5;  // shear, rotation and a non-zero divergence
  const Vec<2> b(0.25, -0.4);
  std::vector<Vec<2>> u;
  for (const auto& p : L.x) u.push_back(b + A * p);
  // Scale of one pair term: eta |A| dl * (2D/(lambda n0)) ~ eta |A| / dl; zero to 1e-10 of it.
  const Real scale = eta * A.cwiseAbs().maxCoeff() / dl;
  for (ViscousOperator op : all_ops) {
    const auto out = L.apply(op, u, visc);
    const int need = op == ViscousOperator::stress_divergence ? complete_twice : complete;
    Real worst = 0;
    int count = 0;
    for (std::size_t i = 0; i < L.x.size(); ++i) {
      if (L.depth[i] < need) continue;
      worst = std::max(worst, out[i].cwiseAbs().maxCoeff());
      ++count;
    }
    CAPTURE(name(op));
    CHECK(count > 0);
    CHECK(worst < 1e-10 * scale);
  }
}

TEST_CASE("physics: viscous operators give 2 eta for u = y^2 - III only at depth 2 r_e") {
  const Lattice L;
  const Real eta = 0.35;
  const std::vector<Real> visc(L.x.size(), eta);
  std::vector<Vec<2>> u;
  for (const auto& p : L.x) u.emplace_back(p[1] * p[1], 0.0);
  for (ViscousOperator op : all_ops) {
    const auto out = L.apply(op, u, visc);
    const bool iii = op == ViscousOperator::stress_divergence;
    const int need = iii ? complete_twice : complete;
    const Real tol = iii ? 1e-9 : 1e-10;
    Real worst = 0, worst_y = 0, near_edge_worst = 0;
    for (std::size_t i = 0; i < L.x.size(); ++i) {
      if (L.depth[i] >= need) {
        worst = std::max(worst, std::abs(out[i][0] - 2 * eta));
        worst_y = std::max(worst_y, std::abs(out[i][1]));
      } else if (iii && L.depth[i] >= complete) {
        near_edge_worst = std::max(near_edge_worst, std::abs(out[i][0] - 2 * eta) / (2 * eta));
      }
    }
    CAPTURE(name(op));
    CHECK(worst < tol * 2 * eta);
    CHECK(worst_y < tol * 2 * eta);
    if (iii) {
      // Between r_e and 2 r_e deep the neighbours' stresses are truncated, so III is not exact
      // there although each particle's own neighbourhood is complete: the double approximation.
      // Measured: 3.9e-2 (at depth 3, next to particles that miss a whole column of
      // neighbours). The band [2e-2, 6e-2] pins this property of the spiky kernel's truncated
      // moments: exactness there (0) or a gross error (a missing factor) would both fail it.
      MESSAGE("operator III, u = (y^2, 0), particles r_e to 2 r_e deep: max relative error " << near_edge_worst);
      CHECK(near_edge_worst > 2e-2);
      CHECK(near_edge_worst < 6e-2);
    }
  }
}

TEST_CASE("physics: operator II uses the harmonic mean across a viscosity jump") {
  const Lattice L;
  const Real eta_a = 0.1, eta_b = 10.0;  // a jump of 100 between the halves x < 0 and x >= 0
  std::vector<Real> visc;
  for (const auto& p : L.x) visc.push_back(p[0] < -1e-12 ? eta_a : eta_b);
  // One pair term by hand: u = 0 except at particle j, so out_i = c eta_i eta_j/(eta_i + eta_j) W_ij
  // (u_j - u_i), c = 4D/(lambda n0), i.e. (2D/(lambda n0)) times the harmonic mean 2 eta_i eta_j/(eta_i + eta_j).
  const std::size_t j = test::lattice_index<2>({N, N}, {15, 15});  // x = 0: eta_b
  const std::size_t i = test::lattice_index<2>({N, N}, {13, 16});  // x = -2 dl, y = dl: eta_a
  REQUIRE(visc[j] == eta_b);
  REQUIRE(visc[i] == eta_a);
  std::vector<Vec<2>> u(L.x.size(), Vec<2>::Zero());
  u[j] = Vec<2>(1.5, -0.5);
  const Real r = (L.x[j] - L.x[i]).norm();
  REQUIRE(r < L.kernel.re);
  const Real W = L.kernel(r);
  const Real c = 2.0 * 2 / (L.lc.lambda * L.lc.n0);
  const Real harmonic_mean = 2 * eta_a * eta_b / (eta_a + eta_b);  // 0.198, close to the smaller
  const Vec<2> expected = c * harmonic_mean * W * u[j];

  const auto out2 = L.apply(ViscousOperator::harmonic_mean, u, visc);
  CHECK(out2[i][0] == rel(expected[0], 1e-13));
  CHECK(out2[i][1] == rel(expected[1], 1e-13));
  // j itself: the sum over its neighbours (both halves) of c eta_ij (0 - u_j) W.
  {
    Real sum = 0;
    for (std::size_t k = 0; k < L.x.size(); ++k) {
      const Real rk = (L.x[k] - L.x[j]).norm();
      if (k == j || !(rk < L.kernel.re)) continue;
      sum += (2 * visc[j] * visc[k] / (visc[j] + visc[k])) * L.kernel(rk);
    }
    CHECK(out2[j][0] == rel(-c * sum * u[j][0], 1e-12));
  }
  // The two wrong pair viscosities one could code instead: the arithmetic mean (5.05, 25x the
  // harmonic mean here) and the target particle's own eta_i (0.1, half of it). II must differ
  // from both by far more than round-off.
  const Vec<2> arithmetic = c / 2 * ((eta_a + eta_b) / 2) * W * u[j];
  const Vec<2> target_only = c / 2 * eta_a * W * u[j];
  CHECK(std::abs(out2[i][0] - arithmetic[0]) > 0.5 * std::abs(expected[0]));
  CHECK(std::abs(out2[i][0] - target_only[0]) > 0.4 * std::abs(expected[0]));  // they differ by 49 %
  // Symmetry of the pair viscosity: swapping the halves gives the same pair term.
  std::vector<Real> swapped;
  for (Real v : visc) swapped.push_back(v == eta_a ? eta_b : eta_a);
  const auto out2s = L.apply(ViscousOperator::harmonic_mean, u, swapped);
  CHECK(out2s[i][0] == rel(expected[0], 1e-13));
}
