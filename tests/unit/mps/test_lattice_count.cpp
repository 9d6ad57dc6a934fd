// The lattice counts the run's size estimate uses (docs/robustness.md, "Estimate before
// allocating") against the points they count: lattice_count_in_box is the size of
// lattice_points_in_box, and solid_box_ghost_estimate bounds solid_box_ghosts from above, on boxes
// placed on and off the lattice, in 2-D and 3-D.
#include "wcmps/models/ghost_layout.hpp"
#include "wcmps/mps/lattice.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace wcmps;

namespace {

template <int D>
void check_random_boxes(std::mt19937& rng) {
  std::uniform_real_distribution<Real> corner(-0.2, 0.2), size(0.0, 0.15), thickness(0.005, 0.04);
  const Real dl = 0.01;
  for (int k = 0; k < 200; ++k) {
    Vec<D> lo, hi;
    for (int a = 0; a < D; ++a) {
      lo[a] = corner(rng);
      hi[a] = lo[a] + size(rng);
    }
    // every fifth box on the lattice's edges, where rounding at the ends decides
    if (k % 5 == 0)
      for (int a = 0; a < D; ++a) lo[a] = std::round(lo[a] / dl) * dl, hi[a] = std::round(hi[a] / dl) * dl;
    CAPTURE(k);
    const auto points = mps::lattice_points_in_box<D>(lo, hi, dl);
    CHECK(mps::lattice_count_in_box<D>(lo, hi, dl) == static_cast<double>(points.size()));
    const Real t = thickness(rng);
    const auto ghosts = solid_box_ghosts<D>(lo, hi, t, dl);
    const double estimate = solid_box_ghost_estimate<D>(lo, hi, t, dl);
    CHECK(estimate >= static_cast<double>(ghosts.position.size()));
    CHECK(estimate <= static_cast<double>(points.size()));  // never more than the box holds
  }
}

}  // namespace

TEST_CASE("lattice count: the count of a box's lattice points without laying them, in 2-D and 3-D") {
  std::mt19937 rng(12345);
  check_random_boxes<2>(rng);
  check_random_boxes<3>(rng);
  // A box of 10 x 20 spacings on the lattice's edges: 200 points.
  CHECK(mps::lattice_count_in_box<2>(Vec<2>(0, 0), Vec<2>(0.1, 0.2), 0.01) == 200);
  // Empty and inverted boxes hold none.
  CHECK(mps::lattice_count_in_box<2>(Vec<2>(0, 0), Vec<2>(0, 0.2), 0.01) == 0);
  CHECK(mps::lattice_count_in_box<3>(Vec<3>(0, 0, 0), Vec<3>(-0.1, 0.2, 0.1), 0.01) == 0);
}

TEST_CASE("lattice count: a box without bound counts as infinitely many ghosts, not as none") {
  const Real huge = std::numeric_limits<Real>::max();
  const double e = solid_box_ghost_estimate<2>(Vec<2>(0, -huge), Vec<2>(0.008, 0), 0.01, 0.0005);
  CHECK(std::isinf(e));
}
