// Gather-only loops: the grid and every operator give bitwise-identical results on 1, 2 and 3
// threads.
#include <doctest/doctest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <vector>

#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"

using wcmps::Index;
using wcmps::Mat;
using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::mps;

namespace {

/// Restores the thread count on scope exit.
struct ThreadCountGuard {
  int saved = omp_get_max_threads();
  ~ThreadCountGuard() { omp_set_num_threads(saved); }
};

template <class T>
bool bitwise_equal(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

template <int D>
struct Outputs {
  std::vector<Index> sorted, start;
  std::vector<Real> n, avg, div, lap, sm, norm;
  std::vector<Vec<D>> grad, pgrad, lapv, smv;
  std::vector<Mat<D>> E;
};

template <int D>
Outputs<D> run_all(int threads, const std::vector<Vec<D>>& x, const std::vector<Real>& f, const std::vector<Vec<D>>& u,
                   const std::vector<std::uint8_t>& active) {
  omp_set_num_threads(threads);
  const Real h = 0.05;
  const Kernel w{KernelType::spiky, h};
  const LatticeConstants c = lattice_constants<D>(w, h / 3.1);
  typename CellGrid<D>::Periodicity periodic{};
  periodic[0] = true;
  CellGrid<D> grid(Vec<D>::Zero(), Vec<D>::Ones(), h, periodic);
  grid.build(x);
  Outputs<D> o;
  const std::size_t np = x.size();
  o.sorted.assign(grid.sorted_indices().begin(), grid.sorted_indices().end());
  o.start.assign(grid.cell_start().begin(), grid.cell_start().end());
  o.n.assign(np, 0);
  o.avg = o.div = o.lap = o.sm = o.norm = o.n;
  o.grad.assign(np, Vec<D>::Zero());
  o.pgrad = o.lapv = o.smv = o.grad;
  o.E.assign(np, Mat<D>::Zero());
  std::vector<Real> rho(np, 1000.0);
  number_density<D>(grid, x, w, o.n);
  weighted_average<D>(grid, x, w, c.n0, f, o.avg);
  gradient<D>(grid, x, w, c.n0, f, o.grad, active);
  pressure_gradient<D>(grid, x, w, c.n0, f, rho, o.pgrad);
  divergence<D>(grid, x, w, c.n0, u, o.div);
  laplacian<D>(grid, x, w, c.n0, c.lambda, f, o.lap);
  laplacian<D>(grid, x, w, c.n0, c.lambda, u, o.lapv);
  strain_rate<D>(grid, x, w, c.n0, u, o.E);
  strain_rate_norm<D>(o.E, o.norm);
  smoothed<D>(grid, x, w, f, o.sm);
  smoothed<D>(grid, x, w, u, o.smv);
  return o;
}

template <int D>
void check_determinism(int n) {
  std::mt19937_64 rng(2024 + D);
  std::uniform_real_distribution<Real> u01(0, 1);
  std::vector<Vec<D>> x(static_cast<std::size_t>(n)), u(x.size());
  std::vector<Real> f(x.size());
  std::vector<std::uint8_t> active(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    for (int a = 0; a < D; ++a) {
      x[k][a] = u01(rng);
      u[k][a] = u01(rng) - 0.5;
    }
    if (k % 5 == 0) x[k][D - 1] *= 0.3;  // denser near the bottom: uneven work per particle
    f[k] = 1e5 * u01(rng);
    active[k] = (k % 7 != 0) ? 1 : 0;
  }
  const ThreadCountGuard guard;
  const Outputs<D> one = run_all<D>(1, x, f, u, active);
  for (const int threads : {2, 3}) {
    CAPTURE(threads);
    const Outputs<D> many = run_all<D>(threads, x, f, u, active);
    CHECK(one.sorted == many.sorted);
    CHECK(one.start == many.start);
    CHECK(bitwise_equal(one.n, many.n));
    CHECK(bitwise_equal(one.avg, many.avg));
    CHECK(bitwise_equal(one.grad, many.grad));
    CHECK(bitwise_equal(one.pgrad, many.pgrad));
    CHECK(bitwise_equal(one.div, many.div));
    CHECK(bitwise_equal(one.lap, many.lap));
    CHECK(bitwise_equal(one.lapv, many.lapv));
    CHECK(bitwise_equal(one.E, many.E));
    CHECK(bitwise_equal(one.norm, many.norm));
    CHECK(bitwise_equal(one.sm, many.sm));
    CHECK(bitwise_equal(one.smv, many.smv));
  }
  // The results are not trivially zero.
  Real total = 0;
  for (const Real v : one.n) total += v;
  CHECK(total > 0);
}

}  // namespace

TEST_CASE("mps determinism: 2-D operators are bitwise identical on 1, 2 and 3 threads") {
  check_determinism<2>(12000);  // > 8192: the grid's parallel binning is exercised too
}

TEST_CASE("mps determinism: 3-D operators are bitwise identical on 1, 2 and 3 threads") { check_determinism<3>(10000); }
