// The fused forces at r^t (stepping/fused_forces.hpp): one neighbour walk for operator II (Eq. SS2)
// and the pressure gradient (Eq. p_grad) gives, bit for bit, what viscous_term (harmonic_mean)
// and mps::pressure_gradient give separately, on 1 and 2 threads, in 2-D and 3-D, with walls,
// with a wall law's scaled couplings and with the corrected Laplacian's pair factors.
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/stepping/fused_forces.hpp"

#include <doctest/doctest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <vector>

using namespace wcmps;

namespace {

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <int D>
void check_fused(std::size_t n, bool scaled_walls, bool corrected) {
  std::mt19937 gen(17 + D);
  std::uniform_real_distribution<Real> pos(0.0, 1.0), vel(-1.0, 1.0), visc(0.01, 100.0), pres(-1e3, 1e4);
  std::vector<Vec<D>> x(n), u(n);
  std::vector<Real> eta(n), p(n), rho(n, 1000.0), scale(n);
  std::vector<std::uint8_t> wall(n), scaled(n);
  std::vector<Mat<D>> correction;
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) {
      x[i][a] = pos(gen);
      u[i][a] = vel(gen);
    }
    eta[i] = visc(gen);
    p[i] = pres(gen);
    wall[i] = x[i][D - 1] < 0.1 ? 1 : 0;
    scaled[i] = wall[i] && i % 2 == 0;
    scale[i] = i % 3 == 0 ? -1.0 : 0.5 * pos(gen);
  }
  if (corrected) {
    correction.resize(n);
    for (auto& m : correction) {
      m = Mat<D>::Identity();
      m(0, 0) += 0.3 * pos(gen);
    }
  }
  const Real spacing = D == 2 ? 0.012 : 0.05;
  const mps::Kernel kernel{mps::KernelType::spiky, 3.1 * spacing};
  const auto lc = mps::lattice_constants<D>(kernel, spacing);
  mps::CellGrid<D> grid(Vec<D>::Zero(), Vec<D>::Ones(), kernel.re);
  grid.build(x);
  const WallCouplingScale wall_scale{scale, scaled};
  const ViscousInput<D> in{grid,      x, u, eta, wall, kernel, lc.n0, lc.lambda, scaled_walls ? &wall_scale : nullptr,
                           correction};
  std::vector<std::uint8_t> phase(n);
  for (std::size_t i = 0; i < n; ++i) phase[i] = wall[i] ? 0 : 1;
  const int saved = omp_get_max_threads();
  for (const int threads : {1, 2}) {
    CAPTURE(threads);
    omp_set_num_threads(threads);
    std::vector<Vec<D>> viscous_apart(n, Vec<D>::Constant(7)), grad_apart(n, Vec<D>::Constant(7));
    std::vector<Vec<D>> viscous_fused = viscous_apart, grad_fused = grad_apart;
    std::vector<Mat<D>> stress;
    viscous_term<D>(ViscousOperator::harmonic_mean, in, viscous_apart, stress);
    mps::pressure_gradient<D>(grid, x, kernel, lc.n0, p, rho, grad_apart, phase);
    harmonic_mean_term_and_pressure_gradient<D>(in, p, rho, viscous_fused, grad_fused);
    CHECK(bitwise_equal(viscous_apart, viscous_fused));
    CHECK(bitwise_equal(grad_apart, grad_fused));  // walls untouched by both (still 7)
    Real magnitude = 0;
    for (std::size_t i = 0; i < n; ++i) magnitude += viscous_fused[i].norm() + (phase[i] ? grad_fused[i].norm() : 0);
    CHECK(magnitude > 0);  // not trivially zero
  }
  omp_set_num_threads(saved);
}

}  // namespace

TEST_CASE("fused forces: operator II and the pressure gradient from one walk equal the two apart, bit for bit") {
  SUBCASE("2-D") { check_fused<2>(6000, false, false); }
  SUBCASE("2-D, scaled wall couplings") { check_fused<2>(6000, true, false); }
  SUBCASE("2-D, corrected Laplacian") { check_fused<2>(6000, false, true); }
  SUBCASE("3-D") { check_fused<3>(4000, true, false); }
}
