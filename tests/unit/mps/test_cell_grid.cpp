// The cell grid's neighbour search against a brute-force O(N^2) search.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include "support/mps_test_support.hpp"
#include "wcmps/mps/cell_grid.hpp"

using wcmps::Index;
using wcmps::Real;
using wcmps::Vec;
using namespace wcmps::mps;

namespace {

template <int D>
struct Pair {
  Index j;
  Vec<D> d;
  Real r;
};

/// Brute force: every j != i, the image of r_j closest to r_i found by trying shifts of -2..2
/// periods on each periodic axis (no rounding formula), kept when |d| < re.
template <int D>
std::vector<Pair<D>> brute_neighbours(const std::vector<Vec<D>>& x, const Vec<D>& xi, Index skip, Real re,
                                      const Vec<D>& lo, const Vec<D>& hi, const std::array<bool, D>& periodic) {
  std::vector<Pair<D>> out;
  for (Index j = 0; j < static_cast<Index>(x.size()); ++j) {
    if (j == skip) continue;
    Vec<D> d;
    for (int a = 0; a < D; ++a) {
      const Real plain = x[static_cast<std::size_t>(j)][a] - xi[a];
      d[a] = plain;
      if (!periodic[a]) continue;
      const Real period = hi[a] - lo[a];
      for (int k = -2; k <= 2; ++k) {
        const Real shifted = (x[static_cast<std::size_t>(j)][a] + k * period) - xi[a];
        if (std::abs(shifted) < std::abs(d[a])) d[a] = shifted;
      }
    }
    const Real r = d.norm();
    if (r < re) out.push_back({j, d, r});
  }
  return out;
}

template <int D>
std::vector<Pair<D>> grid_neighbours(const CellGrid<D>& grid, const std::vector<Vec<D>>& x, Index i, Real re) {
  std::vector<Pair<D>> out;
  grid.for_each_neighbour(std::span<const Vec<D>>(x), i, re, [&](Index j, const Vec<D>& d, Real r) {
    out.push_back({j, d, r});
  });
  return out;
}

template <int D>
void sort_by_j(std::vector<Pair<D>>& v) {
  std::sort(v.begin(), v.end(), [](const Pair<D>& a, const Pair<D>& b) { return a.j < b.j; });
}

/// Compares the grid's neighbours of every particle (and of a few free points) with brute force;
/// returns the total number of pairs seen.
template <int D>
std::size_t compare_with_brute_force(const CellGrid<D>& grid, const std::vector<Vec<D>>& x, Real re) {
  const Real scale = grid.extent().maxCoeff();
  std::size_t pairs = 0;
  for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
    auto got = grid_neighbours(grid, x, i, re);
    auto want =
        brute_neighbours<D>(x, x[static_cast<std::size_t>(i)], i, re, grid.lower(), grid.upper(), grid.periodic());
    sort_by_j(got);
    sort_by_j(want);
    CAPTURE(i);
    REQUIRE(got.size() == want.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
      REQUIRE(got[k].j == want[k].j);  // also: no j seen twice
      CHECK((got[k].d - want[k].d).norm() <= 1e-13 * scale);
      CHECK(std::abs(got[k].r - got[k].d.norm()) <= 1e-15 * scale);
      CHECK(got[k].r < re);
    }
    pairs += got.size();
  }
  // Neighbours of free points (no particle excluded).
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<Real> u(0, 1);
  for (int k = 0; k < 50; ++k) {
    Vec<D> p;
    for (int a = 0; a < D; ++a) {
      p[a] = grid.lower()[a] + (1.2 * u(rng) - 0.1) * grid.extent()[a];
    }
    std::vector<Pair<D>> got;
    grid.for_each_neighbour_of_point(std::span<const Vec<D>>(x), p, re, [&](Index j, const Vec<D>& d, Real r) {
      got.push_back({j, d, r});
    });
    auto want = brute_neighbours<D>(x, p, -1, re, grid.lower(), grid.upper(), grid.periodic());
    sort_by_j(got);
    sort_by_j(want);
    REQUIRE(got.size() == want.size());
    for (std::size_t q = 0; q < got.size(); ++q) {
      REQUIRE(got[q].j == want[q].j);
      CHECK((got[q].d - want[q].d).norm() <= 1e-13 * scale);
    }
  }
  return pairs;
}

/// Random particles in the box, with a share snapped exactly onto cell borders (the lower and
/// upper domain edges included) and a few outside the box.
template <int D>
std::vector<Vec<D>> random_particles(const CellGrid<D>& grid, int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> u(0, 1);
  std::vector<Vec<D>> x;
  for (int k = 0; k < n; ++k) {
    Vec<D> p;
    for (int a = 0; a < D; ++a) {
      const Real t = u(rng);
      if (k % 4 == 0) {
        // exactly on a cell border k * width from the lower corner, 0..n_a (both edges)
        const auto border = static_cast<Index>(t * Real(grid.cells_per_axis()[a] + 1));
        p[a] = grid.lower()[a] + Real(border) * grid.cell_width()[a];
      } else if (k % 37 == 1) {
        p[a] = grid.lower()[a] + (1.3 * t - 0.15) * grid.extent()[a];  // maybe outside
      } else {
        p[a] = grid.lower()[a] + t * grid.extent()[a];
      }
    }
    x.push_back(p);
  }
  // Corners of the box.
  x.push_back(grid.lower());
  x.push_back(grid.upper());
  return x;
}

template <int D>
void check_sort(const CellGrid<D>& grid, const std::vector<Vec<D>>& x) {
  const auto sorted = grid.sorted_indices();
  const auto start = grid.cell_start();
  REQUIRE(static_cast<Index>(start.size()) == grid.num_cells() + 1);
  REQUIRE(sorted.size() == x.size());
  CHECK(start.front() == 0);
  CHECK(start.back() == static_cast<Index>(x.size()));
  std::vector<int> seen(x.size(), 0);
  for (Index c = 0; c < grid.num_cells(); ++c) {
    const auto cu = static_cast<std::size_t>(c);
    REQUIRE(start[cu] <= start[cu + 1]);
    for (Index s = start[cu]; s < start[cu + 1]; ++s) {
      const Index i = sorted[static_cast<std::size_t>(s)];
      ++seen[static_cast<std::size_t>(i)];
      CHECK(grid.cell_of(i) == c);
      CHECK(grid.cell_index(x[static_cast<std::size_t>(i)]) == c);
      if (s > start[cu]) CHECK(sorted[static_cast<std::size_t>(s) - 1] < i);  // stable
    }
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int v) { return v == 1; }));
}

}  // namespace

TEST_CASE("mps cell grid: 2-D random particles, borders and edges, match brute force") {
  // Extent 1 / reach 0.07: 14 cells of width 0.0714 > re (no pair sits at exactly re), or s times
  // as many with s subdivisions (the particles snapped onto their borders).
  for (int s = 1; s <= CellGrid<2>::max_subdivisions; ++s) {
    for (const bool periodic_x : {false, true}) {
      CAPTURE(s);
      CAPTURE(periodic_x);
      CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 0.8), 0.07, {periodic_x, false}, s);
      CHECK(grid.cells_per_axis()[0] == static_cast<Index>(std::floor(1 / (0.07 / s))));
      const auto x = random_particles(grid, 800, 7);
      grid.build(x);
      check_sort(grid, x);
      CHECK(compare_with_brute_force(grid, x, 0.07) > 1000);
      CHECK(compare_with_brute_force(grid, x, 0.05) > 500);  // radius below the reach
      CHECK(compare_with_brute_force(grid, x, 0.012) > 10);  // below one cell of the finest grid
    }
  }
}

TEST_CASE("mps cell grid: 3-D random particles, periodic x and z, match brute force") {
  for (int s = 1; s <= 3; ++s) {
    CAPTURE(s);
    CellGrid<3> grid(Vec<3>(-0.5, 0, 1), Vec<3>(0.5, 0.7, 1.6), 0.11, {true, false, true}, s);
    const auto x = random_particles(grid, 1200, 11);
    grid.build(x);
    check_sort(grid, x);
    CHECK(compare_with_brute_force(grid, x, 0.11) > 2000);
    CHECK(compare_with_brute_force(grid, x, 0.06) > 300);
    CellGrid<3> closed(Vec<3>(-0.5, 0, 1), Vec<3>(0.5, 0.7, 1.6), 0.11, {}, s);
    closed.build(x);
    check_sort(closed, x);
    CHECK(compare_with_brute_force(closed, x, 0.11) > 2000);
  }
}

TEST_CASE("mps cell grid: a periodic axis of the fewest cells sees each neighbour once") {
  // 2 s + 1 cells along the periodic axes: the cells within s of a particle's are all of them.
  for (int s = 1; s <= 3; ++s) {
    CAPTURE(s);
    const Real reach = 0.1;
    const Real extent = (2 * s + 1) * reach / s + 1e-9;
    CellGrid<3> grid(Vec<3>(0, 0, 0), Vec<3>(extent, extent, 0.5), reach, {true, true, false}, s);
    REQUIRE(grid.cells_per_axis()[0] == 2 * s + 1);
    const auto x = random_particles(grid, 400, 5);
    grid.build(x);
    CHECK(compare_with_brute_force(grid, x, reach) > 400);
  }
}

TEST_CASE("mps cell grid: lattice particles exactly on cell borders and domain edges") {
  // Spacing 0.125 and cell width 0.25 are exact binary fractions: every lattice point with an
  // even index lies exactly on a cell border, the last ones exactly on the upper edge, and all
  // distances are exact (the pairs at exactly re = 0.25 are excluded by both searches).
  SUBCASE("2-D") {
    const auto x = wcmps::mps::test::make_lattice<2>({17, 17}, 0.125, Vec<2>(0, 0));
    for (const bool periodic : {false, true}) {
      CAPTURE(periodic);
      // Periodic: the points on x = 2 coincide with those on x = 0 (r = 0 neighbours).
      for (int s = 1; s <= 2; ++s) {  // cells 0.25 and 0.125 wide: every lattice point on a border
        CAPTURE(s);
        CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(2, 2), 0.25, {periodic, periodic}, s);
        grid.build(x);
        check_sort(grid, x);
        const auto pairs = compare_with_brute_force(grid, x, 0.25);
        CHECK(pairs > 17 * 17 * 4);
        if (!periodic) CHECK(pairs == 2 * (2 * 17 * 16) + 2 * (2 * 16 * 16));  // 4- and diagonal
      }
    }
  }
  SUBCASE("3-D") {
    const auto x = wcmps::mps::test::make_lattice<3>({9, 9, 9}, 0.25, Vec<3>(0, 0, 0));
    for (const bool periodic : {false, true}) {
      CAPTURE(periodic);
      for (int s = 1; s <= 2; ++s) {
        CAPTURE(s);
        CellGrid<3> grid(Vec<3>(0, 0, 0), Vec<3>(2, 2, 2), 0.5, {periodic, false, periodic}, s);
        grid.build(x);
        check_sort(grid, x);
        CHECK(compare_with_brute_force(grid, x, 0.5) > 729 * 6);
        CHECK(compare_with_brute_force(grid, x, 0.3) > 729 * 4);
      }
    }
  }
}

TEST_CASE("mps cell grid: neighbour relation is symmetric and antisymmetric in r_ij") {
  CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {true, true});
  const auto x = random_particles(grid, 500, 3);
  grid.build(x);
  for (Index i = 0; i < static_cast<Index>(x.size()); ++i) {
    grid.for_each_neighbour(std::span<const Vec<2>>(x), i, 0.1, [&](Index j, const Vec<2>& d, Real) {
      bool found = false;
      grid.for_each_neighbour(std::span<const Vec<2>>(x), j, 0.1, [&](Index k, const Vec<2>& dk, Real) {
        if (k == i) {
          found = true;
          CHECK((d + dk).norm() <= 1e-15);
        }
      });
      CHECK(found);
    });
  }
}

TEST_CASE("mps cell grid: wrap and minimum-image displacement") {
  CellGrid<2> grid(Vec<2>(1, -1), Vec<2>(3, 1), 0.3, {true, false});
  CHECK(grid.cells_per_axis()[0] == 6);
  CHECK(grid.cell_width()[0] == doctest::Approx(2.0 / 6));
  Vec<2> p(0.9, 5.0);
  grid.wrap(p);
  CHECK(p[0] == doctest::Approx(2.9));
  CHECK(p[1] == 5.0);  // non-periodic axis untouched
  p = Vec<2>(3.0, 0.0);
  grid.wrap(p);
  CHECK(p[0] == 1.0);
  p = Vec<2>(3.0 + 2 * 2.0 + 0.5, 0.0);
  grid.wrap(p);
  CHECK(p[0] == doctest::Approx(1.5));
  p = Vec<2>(1.0 - 1e-17, 0.0);  // rounds onto the upper edge: must stay in [lower, upper)
  grid.wrap(p);
  CHECK(p[0] >= 1.0);
  CHECK(p[0] < 3.0);
  const Vec<2> d = grid.displacement(Vec<2>(1.05, -0.95), Vec<2>(2.95, 0.95));
  CHECK(d[0] == doctest::Approx(-0.1));
  CHECK(d[1] == doctest::Approx(1.9));
  const Vec<2> far = grid.displacement(Vec<2>(1.05, 0), Vec<2>(2.95 + 4.0, 0));  // 2 periods off
  CHECK(far[0] == doctest::Approx(-0.1));
}

TEST_CASE("mps cell grid: outside and non-finite positions do not crash") {
  for (int s = 1; s <= 3; ++s) {
    CAPTURE(s);
    CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {true, false}, s);
    const Real nan = std::numeric_limits<Real>::quiet_NaN();
    const Real inf = std::numeric_limits<Real>::infinity();
    std::vector<Vec<2>> x = {Vec<2>(0.5, 0.5),   Vec<2>(0.55, 0.5),     Vec<2>(nan, 0.5),  Vec<2>(0.5, inf),
                             Vec<2>(-inf, -inf), Vec<2>(1e300, -1e300), Vec<2>(0.5, 1.05), Vec<2>(0.52, 1.1)};
    grid.build(x);
    check_sort(grid, x);
    auto count = [&](Index i) {
      int c = 0;
      grid.for_each_neighbour(std::span<const Vec<2>>(x), i, 0.1, [&](Index, const Vec<2>&, Real) { ++c; });
      return c;
    };
    CHECK(count(0) == 1);
    CHECK(count(1) == 1);
    CHECK(count(2) == 0);
    CHECK(count(3) == 0);
    CHECK(count(4) == 0);
    CHECK(count(5) == 0);
    CHECK(count(6) == 1);  // both above the box: clamped into the top row, still neighbours
    CHECK(count(7) == 1);
  }
}

TEST_CASE("mps cell grid: invalid construction and radius throw") {
  using P = CellGrid<2>::Periodicity;
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.0), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), -0.1), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), std::numeric_limits<Real>::quiet_NaN()),
                  std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 1), Vec<2>(1, 1), 0.1), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 2), Vec<2>(1, 1), 0.1), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<3>(Vec<3>(0, 0, 0), Vec<3>(1, 1, 1), 1e-4), std::invalid_argument);
  // A periodic axis needs >= 3 cells: extent 1 with cell size 0.4 gives 2.
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.4, P{true, false}), std::invalid_argument);
  CHECK_NOTHROW(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.4, P{false, false}));
  CHECK_NOTHROW(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 1.0 / 3, P{true, true}));
  // With s subdivisions it needs 2 s + 1: 1 / (0.4 / 2) gives 5, enough for 2; 1 / (0.45 / 3) gives 6, not 7.
  CHECK_NOTHROW(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.4, P{true, false}, 2));
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.45, P{true, false}, 3), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, P{}, 0), std::invalid_argument);
  CHECK_THROWS_AS(CellGrid<2>(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, P{}, CellGrid<2>::max_subdivisions + 1),
                  std::invalid_argument);
  // A box smaller than one cell is one cell along that axis.
  const CellGrid<2> small(Vec<2>(0, 0), Vec<2>(0.05, 1), 0.1);
  CHECK(small.cells_per_axis()[0] == 1);
  CHECK(small.cell_width()[0] == doctest::Approx(0.05));  // one cell: width < cell size is fine
  const CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1, 1), 0.1);
  CHECK_NOTHROW(grid.require_radius(0.1));
  CHECK_NOTHROW(grid.require_radius(0.05));
  CHECK_THROWS_AS(grid.require_radius(0.1000001), std::invalid_argument);
  CHECK_THROWS_AS(grid.require_radius(0.0), std::invalid_argument);
  CHECK_THROWS_AS(grid.require_radius(std::numeric_limits<Real>::infinity()), std::invalid_argument);
  const CellGrid<2> fine(Vec<2>(0, 0), Vec<2>(1, 1), 0.1, {}, 4);  // the reach, not the cell, bounds it
  CHECK(fine.cell_size() == doctest::Approx(0.025));
  CHECK(fine.reach() == 0.1);
  CHECK_NOTHROW(fine.require_radius(0.1));
  CHECK_THROWS_AS(fine.require_radius(0.1000001), std::invalid_argument);
  // Every width is >= the cell size, despite rounding.
  for (const Real h : {0.1, 0.07, 1.0 / 3, 0.2 + 1e-16}) {
    const CellGrid<3> g(Vec<3>(0, 0, 0), Vec<3>(1, 0.7, 0.3), h);
    for (int a = 0; a < 3; ++a) {
      if (g.cells_per_axis()[a] > 1) CHECK(g.cell_width()[a] >= h);
    }
  }
}

TEST_CASE("cell grid: any_cell_around sees exactly the flagged cells within s cells, wrapped where periodic") {
  std::mt19937 rng(7);
  for (int s = 1; s <= 2; ++s)
    for (const bool wrap : {false, true}) {
      CAPTURE(s);
      const CellGrid<3> grid(Vec<3>(0, 0, 0), Vec<3>(1.0, 0.6, 0.5), 0.1 * s, {wrap, false, wrap}, s);
      const auto& n = grid.cells_per_axis();
      std::vector<std::uint8_t> flags(static_cast<std::size_t>(grid.num_cells()));
      for (int trial = 0; trial < 200; ++trial) {
        std::fill(flags.begin(), flags.end(), 0);
        const Index flagged = std::uniform_int_distribution<Index>(0, grid.num_cells() - 1)(rng);
        flags[static_cast<std::size_t>(flagged)] = 1;
        const auto f = grid.cell_coords(flagged);
        for (Index c = 0; c < grid.num_cells(); ++c) {
          // Brute force: the flagged cell is within s cells on every axis (by the minimum image where periodic).
          const auto k = grid.cell_coords(c);
          bool near = true;
          for (int a = 0; a < 3; ++a) {
            Index d = std::abs(k[a] - f[a]);
            if (grid.periodic()[a]) d = std::min(d, n[a] - d);
            near = near && d <= s;
          }
          CHECK(grid.any_cell_around(c, flags) == near);
        }
      }
    }
}

TEST_CASE("cell grid: dilate gives any_cell_around of every cell, in 2-D and 3-D, wrapped where periodic") {
  std::mt19937 rng(11);
  auto check = [&](const auto& grid, bool partial) {
    const auto cells = static_cast<std::size_t>(grid.num_cells());
    std::vector<std::uint8_t> flags(cells), out, scratch;
    // none flagged, three cells flagged, a fifth of them flagged
    for (const int flagged : {0, 3, -5}) {
      std::fill(flags.begin(), flags.end(), 0);
      if (flagged > 0)
        for (int k = 0; k < flagged; ++k) flags[std::uniform_int_distribution<std::size_t>(0, cells - 1)(rng)] = 1;
      if (flagged < 0)
        for (auto& f : flags) f = std::uniform_int_distribution<int>(0, -flagged - 1)(rng) == 0 ? 1 : 0;
      grid.dilate(flags, out, scratch);
      REQUIRE(out.size() == cells);
      std::size_t set = 0;
      for (Index c = 0; c < grid.num_cells(); ++c) {
        CHECK(static_cast<bool>(out[static_cast<std::size_t>(c)]) == grid.any_cell_around(c, flags));
        set += out[static_cast<std::size_t>(c)];
      }
      if (flagged == 0) CHECK(set == 0);
      if (flagged == 3 && partial) {  // the comparison saw both answers
        CHECK(set > 0);
        CHECK(set < cells);
      }
    }
  };
  for (int s = 1; s <= 3; ++s) {
    for (const bool wrap : {false, true}) {
      CAPTURE(s);
      CAPTURE(wrap);
      check(CellGrid<3>(Vec<3>(0, 0, 0), Vec<3>(1.6, 0.9, 0.8), 0.1 * s, {wrap, false, wrap}, s), true);
      check(CellGrid<3>(Vec<3>(0, 0, 0), Vec<3>(0.3, 0.75, 0.4), 0.1 * s, {false, wrap, false}, s), s == 1);
      check(CellGrid<2>(Vec<2>(0, 0), Vec<2>(2.3, 0.95), 0.1 * s, {wrap, wrap}, s), true);
    }
  }
}

TEST_CASE("cell grid: a grid of some members gives their neighbours alone, in the full grid's order") {
  for (int s = 1; s <= 2; ++s) {
    CAPTURE(s);
    CellGrid<3> full(Vec<3>(0, 0, 0), Vec<3>(1.0, 0.7, 0.6), 0.12, {true, false, false}, s);
    const auto x = random_particles(full, 1500, 21);
    full.build(x);
    std::vector<Index> members;
    std::vector<std::uint8_t> is_member(x.size(), 0);
    for (std::size_t i = 0; i < x.size(); ++i)
      if (i % 3 != 0) members.push_back(static_cast<Index>(i)), is_member[i] = 1;
    CellGrid<3> some = full;
    some.build(x, members);
    REQUIRE(some.sorted_indices().size() == members.size());
    CHECK(some.cell_start().back() == static_cast<Index>(members.size()));
    for (const Index i : members) CHECK(some.cell_of(i) == full.cell_of(i));
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      // The full grid's neighbours of r_i that are members, in its order, against the member grid's.
      std::vector<Index> want, got;
      full.for_each_neighbour_of_point(std::span<const Vec<3>>(x), x[i], 0.12, [&](Index j, const Vec<3>&, Real) {
        if (is_member[static_cast<std::size_t>(j)]) want.push_back(j);
      });
      some.for_each_neighbour_of_point(std::span<const Vec<3>>(x), x[i], 0.12,
                                       [&](Index j, const Vec<3>&, Real) { got.push_back(j); });
      CAPTURE(i);
      REQUIRE(got == want);
      pairs += got.size();
    }
    CHECK(pairs > 3000);
  }
}

TEST_CASE("cell grid: on a periodic axis of 2 s + 1 cells the nearer image of a cell is the one walked") {
  // Reach 0.25 and 2 subdivisions: cells 0.125 wide, 5 across the period 0.625 (all exact binary
  // fractions). From y = 0.375 + 2e-10 the cells within reach along y are 0..5: cell 0 twice, once
  // 0.25 + 2e-10 below (out of reach) and once, through the period, 0.25 - 1e-10 above, where the
  // particle at y = 1e-10 is a neighbour.
  const Real y_i = 0.375 + 2e-10, y_j = 1e-10;
  SUBCASE("2-D") {
    CellGrid<2> grid(Vec<2>(0, 0), Vec<2>(1.0, 0.625), 0.25, {false, true}, 2);
    REQUIRE(grid.cells_per_axis()[1] == 5);
    const std::vector<Vec<2>> x = {Vec<2>(0.3, y_i), Vec<2>(0.3, y_j)};
    grid.build(x);
    CHECK(compare_with_brute_force(grid, x, 0.25) == 2);
  }
  SUBCASE("3-D") {
    CellGrid<3> grid(Vec<3>(0, 0, 0), Vec<3>(0.625, 1.0, 0.625), 0.25, {true, false, true}, 2);
    const std::vector<Vec<3>> x = {Vec<3>(0.3, 0.4, y_i), Vec<3>(0.3, 0.4, y_j), Vec<3>(y_i, 0.6, 0.2),
                                   Vec<3>(y_j, 0.6, 0.2)};
    grid.build(x);
    CHECK(compare_with_brute_force(grid, x, 0.25) == 4);
  }
}
