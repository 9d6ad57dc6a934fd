// The MPS gradient near a free surface: a lattice cut by the plane y = 0 (z = 0 in 3-D). Only
// particles at least r_e from the lateral edges are measured, so that only the cut matters.
//
// Why MPS loses exactness there: the gradient of f = a + g.x is (D/n0) M_i g with the second
// moment M_i = sum_j W_ij e_ij (x) e_ij over the neighbours that are present. A complete
// neighbourhood has M_i = (n0/D) I (exact gradient); in the first layer the half-space above is
// empty, M_i is no longer isotropic and no longer n0/D. By the reflection symmetry of the lattice
// the neighbours below carry exactly half of the full normal moment and the in-plane row (dy = 0)
// carries no normal moment, so in the first layer
//   normal:     grad_n / g_n = 1/2                                (exactly),
//   tangential: grad_t / g_t = (1 + D S_row / n0) / 2,  S_row = sum_{dy=0} W e_t^2,
// and M_i stays diagonal (no cross-talk between the components). The second layer misses only
// the neighbours 2 l0 and more above it, a smaller error. The test checks these closed forms,
// then asserts the measured relative errors |grad - g| / |g| (g = (0.7, -1.3[, 0.4])) of each
// layer with a 1% margin.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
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

struct LayerErrors {
  Real normal_ratio[3];      // grad_n / g_n in layers 1, 2, 3
  Real tangential_ratio[3];  // grad_t / g_t
  Real relative_error[3];    // |grad - g| / |g| for a generic g
};

/// Half-space lattice: n_side points per lateral axis, `rows` layers below the surface (the last
/// axis is the normal; layer 1 at coordinate 0, layer k at -(k-1) l0).
template <int D>
LayerErrors measure(KernelType type, Real ratio) {
  const Real l0 = 0.1;
  const Kernel w{type, ratio * l0};
  const LatticeConstants c = lattice_constants<D>(w, l0);
  const int n_side = 14;
  const int m = static_cast<int>(std::ceil(ratio));  // lateral margin: complete in-plane rows
  const int rows = 10;
  std::array<int, D> count;
  count.fill(n_side);
  count[D - 1] = rows;
  Vec<D> origin = Vec<D>::Constant(0.5 * l0);
  origin[D - 1] = -(rows - 1) * l0;
  const auto x = wcmps::mps::test::make_lattice<D>(count, l0, origin);

  const auto grid = wcmps::mps::test::grid_around(x, w.re);

  Vec<D> g;
  g[0] = 0.7;
  g[D - 1] = -1.3;
  if constexpr (D == 3) g[1] = 0.4;
  std::vector<Real> f(x.size()), fn(x.size()), ft(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    f[k] = 2.0 + g.dot(x[k]);
    fn[k] = x[k][D - 1];  // normal: unit gradient along the normal
    ft[k] = x[k][0];      // tangential: unit gradient along axis 0
  }
  std::vector<Vec<D>> grad(x.size()), gn(x.size()), gt(x.size());
  gradient<D>(grid, x, w, c.n0, f, grad);
  gradient<D>(grid, x, w, c.n0, fn, gn);
  gradient<D>(grid, x, w, c.n0, ft, gt);

  LayerErrors e{};
  for (int layer = 0; layer < 3; ++layer) {
    // Every measured particle of a layer has the same neighbourhood: take the worst.
    std::array<int, D> coords{};
    Real worst = 0, nr = 0, tr = 0;
    for (std::size_t k = 0; k < x.size(); ++k) {
      std::size_t rest = k;
      for (int a = 0; a < D; ++a) {
        coords[a] = static_cast<int>(rest % static_cast<std::size_t>(count[a]));
        rest /= static_cast<std::size_t>(count[a]);
      }
      if (coords[D - 1] != rows - 1 - layer) continue;
      bool lateral_inside = true;
      for (int a = 0; a < D - 1; ++a) {
        lateral_inside = lateral_inside && coords[a] >= m && coords[a] <= n_side - 1 - m;
      }
      if (!lateral_inside) continue;
      worst = std::max(worst, (grad[k] - g).norm() / g.norm());
      nr = gn[k][D - 1];
      tr = gt[k][0];
      // No cross-talk: the moment matrix stays diagonal.
      CHECK(std::abs(gn[k][0]) <= 1e-12);
      CHECK(std::abs(gt[k][D - 1]) <= 1e-12);
    }
    e.normal_ratio[layer] = nr;
    e.tangential_ratio[layer] = tr;
    e.relative_error[layer] = worst;
  }

  // Closed form of the first layer (see the top of the file).
  Real s_row = 0;  // sum over the in-plane neighbours of W e_t^2
  {
    for (int a = -m; a <= m; ++a) {
      for (int b = (D == 3 ? -m : 0); b <= (D == 3 ? m : 0); ++b) {
        const Real r = l0 * std::sqrt(Real(a * a + b * b));
        if (r == 0) continue;
        s_row += w(r) * (a * l0 / r) * (a * l0 / r);
      }
    }
  }
  CHECK(e.normal_ratio[0] == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(e.tangential_ratio[0] == doctest::Approx((1 + D * s_row / c.n0) / 2).epsilon(1e-12));
  return e;
}

}  // namespace

TEST_CASE("mps free surface: gradient error of a linear field in the first layers") {
  struct Expect {
    int dim;
    KernelType type;
    Real ratio;
    Real err[3];  // measured |grad - g| / |g| in layers 1, 2, 3 (0: exact to round-off)
  };
  // Measured with this test (g++ 12, x86-64). Layer 3 is complete for r_e = 2.1 l0; for
  // r_e = 3.1 l0 it misses only the neighbours 3 l0 above, where W is tiny.
  const Expect table[] = {
      {2, KernelType::spiky, 2.1, {4.427e-01, 2.661e-04, 0.0}},
      {2, KernelType::spiky, 3.1, {4.487e-01, 6.299e-02, 2.637e-05}},
      {2, KernelType::koshizuka, 2.1, {4.458e-01, 1.346e-02, 0.0}},
      {3, KernelType::spiky, 2.1, {4.279e-01, 2.079e-04, 0.0}},
      {3, KernelType::spiky, 3.1, {4.371e-01, 6.508e-02, 1.556e-05}},
  };
  for (const Expect& ex : table) {
    CAPTURE(ex.dim);
    CAPTURE(kernel_name(ex.type));
    CAPTURE(ex.ratio);
    const LayerErrors e = ex.dim == 2 ? measure<2>(ex.type, ex.ratio) : measure<3>(ex.type, ex.ratio);
    for (int layer = 0; layer < 3; ++layer) {
      CAPTURE(layer);
      // Bounded by the measured value with a 1% margin, and not better than it by more than 1%
      // (the error is real, not round-off), with an absolute floor of 1e-12 for round-off.
      CHECK(e.relative_error[layer] <= 1.01 * ex.err[layer] + 1e-12);
      CHECK(e.relative_error[layer] >= 0.99 * ex.err[layer] - 1e-12);
    }
    // The error decays with the depth: the deeper layers miss fewer neighbours.
    CHECK(e.relative_error[1] < e.relative_error[0]);
    CHECK(e.relative_error[2] <= e.relative_error[1]);
  }
}

TEST_CASE("mps free surface: pressure gradient with p_hat below a free surface") {
  // Hydrostatic p = rho g (0 - y) on the half-space lattice (p = 0 on the surface layer).
  // Closed form: out_i = (1/rho) [G_i + (p_i - p_hat_i) (D/n0) s_i], G_i the plain MPS gradient
  // of p, s_i = sum_j e_ij W_ij / r_ij. In the first layer p_hat_i = p_i (every neighbour is level
  // or deeper), so out_i = G_i / rho: half the hydrostatic gradient along the normal (see the
  // gradient test above). In the second layer p_hat_i = p_i - rho g l0 (the surface layer) and
  // s_i points into the bulk (its upper neighbours 2 l0 and more above are missing): the p_hat
  // term adds to the normal gradient. In the bulk s_i = 0 and out_i = -g e_y exactly.
  const Real l0 = 0.1;
  const Kernel w{KernelType::spiky, 3.1 * l0};
  const LatticeConstants c = lattice_constants<2>(w, l0);
  const int nx = 14, rows = 10;
  const auto x = wcmps::mps::test::make_lattice<2>({nx, rows}, l0, Vec<2>(0, -(rows - 1) * l0));
  const auto grid = wcmps::mps::test::grid_around(x, w.re);
  const Real rho0 = 1500, grav = 9.81;
  std::vector<Real> p(x.size()), rho(x.size(), rho0);
  for (std::size_t k = 0; k < x.size(); ++k) p[k] = rho0 * grav * (0 - x[k][1]);
  std::vector<Vec<2>> out(x.size()), plain(x.size());
  pressure_gradient<2>(grid, x, w, c.n0, p, rho, out);
  gradient<2>(grid, x, w, c.n0, p, plain);

  Real normal_ratio[4] = {0, 0, 0, 0};  // out_y / (-g) at the middle particle of layers 1..4
  for (std::size_t k = 0; k < x.size(); ++k) {
    // Brute force p_hat_i and s_i.
    Real p_hat = p[k];
    Vec<2> s = Vec<2>::Zero();
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (j == k) continue;
      const Vec<2> d = x[j] - x[k];
      const Real r = d.norm();
      if (!(r < w.re)) continue;
      p_hat = std::min(p_hat, p[j]);
      s += (w(r) / (r * r)) * d;
    }
    const Vec<2> expected = (plain[k] + (p[k] - p_hat) * (2 / c.n0) * s) / rho0;
    CHECK((out[k] - expected).norm() <= 1e-12 * (rho0 * grav / rho0));
    const int col = static_cast<int>(k % nx);
    const int layer = rows - 1 - static_cast<int>(k / nx);
    if (col == nx / 2 && layer < 4) normal_ratio[layer] = out[k][1] / (-grav);
    if (col == nx / 2 && layer == 0) CHECK(p_hat == p[k]);
  }
  // Measured out_y / (-g) in layers 1-4 (spiky, r_e = 3.1 l0): 0.5, 0.964296, 0.99999, 1.
  CHECK(normal_ratio[0] == doctest::Approx(0.5).epsilon(1e-12));
  CHECK(normal_ratio[1] == doctest::Approx(0.964296).epsilon(1e-5));
  CHECK(normal_ratio[2] == doctest::Approx(0.99999).epsilon(1e-5));
  CHECK(normal_ratio[3] == doctest::Approx(1.0).epsilon(1e-12));
}
