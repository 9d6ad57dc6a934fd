// The number density's pairs kept for the pressure gradient (mps/pair_list.hpp): the number
// density is mps::number_density's to the bit, the pressure gradient over the kept pairs is
// mps::pressure_gradient's to rounding, on a periodic grid with an active mask, in 2-D and 3-D, and
// both give the same bits on 1, 2 and 3 threads (also when the threads differ between the two).
#include <doctest/doctest.h>
#include <omp.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include "support/thread_count.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/mps/pair_list.hpp"

using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::mps;

namespace {

template <int D>
struct Cloud {
  std::vector<Vec<D>> x;
  std::vector<Real> p, rho;
  std::vector<std::uint8_t> active;
};

template <int D>
Cloud<D> cloud(std::size_t n, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<Real> unit(0, 1), pressure(-50, 2000), density(900, 1100);
  Cloud<D> c;
  for (std::size_t i = 0; i < n; ++i) {
    Vec<D> v;
    for (int a = 0; a < D; ++a) v[a] = unit(gen);
    c.x.push_back(v);
    c.p.push_back(pressure(gen));
    c.rho.push_back(density(gen));
    c.active.push_back(i % 7 == 3 ? 0 : 1);  // some targets off, as walls are
  }
  c.x[5] = c.x[4];  // a coincident pair: it counts W(0) in n and has no direction in the gradient
  return c;
}

template <int D>
void check_against_the_walks(std::size_t n) {
  const Cloud<D> c = cloud<D>(n, 17 + D);
  const Real h = D == 2 ? 0.05 : 0.12;
  const Kernel w{KernelType::spiky, h};
  const Real n0 = lattice_constants<D>(w, h / 3.1).n0;
  typename CellGrid<D>::Periodicity periodic{};
  periodic[0] = true;  // pairs across the periodic boundary take the minimum image
  CellGrid<D> grid(Vec<D>::Zero(), Vec<D>::Ones(), h, periodic);
  grid.build(c.x);
  std::vector<Real> n_walk(n, -1), n_kept(n, -1);
  number_density<D>(grid, c.x, w, n_walk, c.active);
  PairList<D> pairs;
  pairs.number_density_keeping_pairs(grid, c.x, w, n_kept, c.active);
  CHECK(std::memcmp(n_walk.data(), n_kept.data(), n * sizeof(Real)) == 0);
  CHECK(pairs.pairs() > 10 * n);  // a real neighbourhood
  std::vector<Vec<D>> g_walk(n, Vec<D>::Constant(-7)), g_kept(n, Vec<D>::Constant(-7));
  pressure_gradient<D>(grid, c.x, w, n0, c.p, c.rho, g_walk, c.active);
  pairs.pressure_gradient(grid, c.x, n0, c.p, c.rho, g_kept);
  Real worst = 0, scale = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!c.active[i]) {
      CHECK(g_kept[i] == Vec<D>::Constant(-7));  // untouched, as the operators leave inactive entries
      continue;
    }
    worst = std::max(worst, (g_walk[i] - g_kept[i]).cwiseAbs().maxCoeff());
    scale = std::max(scale, g_walk[i].cwiseAbs().maxCoeff());
  }
  MESSAGE(D << "-D: largest difference to the walk's pressure gradient " << worst / scale << " of its largest value");
  CHECK(scale > 0);
  CHECK(worst <= 1e-13 * scale);
}

}  // namespace

TEST_CASE("pair list: the number density to the bit, the pressure gradient to rounding, in 2-D and 3-D") {
  check_against_the_walks<2>(3000);
  check_against_the_walks<3>(3000);
}

TEST_CASE("pair list: the same bits on 1, 2 and 3 threads, whichever count built the pairs") {
  const wcmps::testing::ThreadCount guard(omp_get_max_threads());  // restores the count at the end
  const std::size_t n = 20000;
  const Cloud<2> c = cloud<2>(n, 5);
  const Kernel w{KernelType::spiky, 0.02};
  CellGrid<2> grid(Vec<2>::Zero(), Vec<2>::Ones(), 0.02, {true, false});
  grid.build(c.x);
  std::vector<Real> n_ref;
  std::vector<Vec<2>> g_ref;
  for (const int build_threads : {1, 2, 3})
    for (const int sum_threads : {1, 2, 3}) {
      CAPTURE(build_threads);
      CAPTURE(sum_threads);
      PairList<2> pairs;
      std::vector<Real> nd(n, 0);
      std::vector<Vec<2>> g(n, Vec<2>::Zero());
      omp_set_num_threads(build_threads);
      pairs.number_density_keeping_pairs(grid, c.x, w, nd, c.active);
      omp_set_num_threads(sum_threads);
      pairs.pressure_gradient(grid, c.x, 1.0, c.p, c.rho, g);
      if (n_ref.empty()) {
        n_ref = nd;
        g_ref = g;
      }
      CHECK(std::memcmp(nd.data(), n_ref.data(), n * sizeof(Real)) == 0);
      CHECK(std::memcmp(g.data(), g_ref.data(), n * sizeof(Vec<2>)) == 0);
    }
}

TEST_CASE("pair list: refuses a pressure gradient without pairs or on another grid") {
  const Cloud<2> c = cloud<2>(500, 9);
  const Kernel w{KernelType::spiky, 0.05};
  CellGrid<2> grid(Vec<2>::Zero(), Vec<2>::Ones(), 0.05);
  grid.build(c.x);
  PairList<2> pairs;
  std::vector<Vec<2>> g(c.x.size(), Vec<2>::Zero());
  CHECK_THROWS_AS(pairs.pressure_gradient(grid, c.x, 1.0, c.p, c.rho, g), std::invalid_argument);
  std::vector<Real> nd(c.x.size(), 0);
  pairs.number_density_keeping_pairs(grid, c.x, w, nd, c.active);
  std::vector<Vec<2>> fewer(c.x.begin(), c.x.begin() + 400);
  CellGrid<2> other(Vec<2>::Zero(), Vec<2>::Ones(), 0.05);
  other.build(fewer);
  std::vector<Real> p400(400, 0), rho400(400, 1);
  std::vector<Vec<2>> g400(400, Vec<2>::Zero());
  CHECK_THROWS_AS(pairs.pressure_gradient(other, fewer, 1.0, p400, rho400, g400), std::invalid_argument);
  std::vector<Vec<2>> short_out(10, Vec<2>::Zero());
  CHECK_THROWS_AS(pairs.pressure_gradient(grid, c.x, 1.0, c.p, c.rho, short_out), std::invalid_argument);
}
