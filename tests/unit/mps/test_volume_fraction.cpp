// Eq. (vf): the particle volume fraction phi_p,i = (n_i / n0) sum_{j granular} W / sum_{j not wall} W,
// against a brute-force evaluation and its closed-form limits.
#include "support/mps_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cstdint>

using namespace wcmps;
using namespace wcmps::mps;

TEST_CASE("volume fraction: granular bed under fluid over a wall matches brute force and its limits") {
  const Real dl = 0.01;
  const Kernel kernel{KernelType::spiky, 3.1 * dl};
  const Real n0 = lattice_constants<2>(kernel, dl).n0;
  // 30 x 30 lattice: rows 0-3 wall, rows 4-15 granular, rows 16-29 fluid.
  const std::array<int, 2> count{30, 30};
  const auto x = test::make_lattice<2>(count, dl, Vec<2>::Zero());
  std::vector<std::uint8_t> wall(x.size()), granular(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int row = static_cast<int>(std::lround(x[i][1] / dl));
    wall[i] = row < 4;
    granular[i] = row >= 4 && row < 16;
  }
  const auto grid = test::grid_around<2>(x, kernel.re);
  std::vector<Real> phi(x.size(), -1.0);
  std::vector<std::uint8_t> active(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) active[i] = !wall[i];
  volume_fraction<2>(grid, x, kernel, n0, granular, wall, phi, active);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (wall[i]) {
      CHECK(phi[i] == -1.0);  // inactive: untouched
      continue;
    }
    Real n = 0, wg = 0, wm = 0;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (j == i) continue;
      const Real w = kernel((x[j] - x[i]).norm());
      n += w;
      if (!wall[j]) wm += w;
      if (granular[j]) wg += w;
    }
    CHECK(phi[i] == doctest::Approx(std::clamp(n / n0 * wg / wm, 0.0, 1.0)).epsilon(1e-13));
  }
  // Closed-form limits, away from the side edges (columns 5-24): a full granular neighbourhood
  // (walls included) gives 1 exactly; a full fluid one 0; the interface rows lie between.
  for (std::size_t i = 0; i < x.size(); ++i) {
    const int col = static_cast<int>(std::lround(x[i][0] / dl)), row = static_cast<int>(std::lround(x[i][1] / dl));
    if (col < 5 || col > 24 || wall[i]) continue;
    CAPTURE(row);
    if (row >= 4 && row <= 12) CHECK(phi[i] == doctest::Approx(1.0).epsilon(1e-12));  // next to the wall too
    if (row >= 19 && row <= 26) CHECK(phi[i] == 0.0);
    if (row == 15) CHECK((phi[i] > 0.5 && phi[i] < 1.0));  // top granular row: more grains than fluid around
    if (row == 16) CHECK((phi[i] > 0.0 && phi[i] < 0.5));  // bottom fluid row
  }
}

TEST_CASE("volume fraction: a dry free surface gives n_i / n0, and a lone particle its own phase") {
  const Real dl = 0.01;
  const Kernel kernel{KernelType::spiky, 3.1 * dl};
  const Real n0 = lattice_constants<2>(kernel, dl).n0;
  auto x = test::make_lattice<2>({20, 10}, dl, Vec<2>::Zero());
  x.push_back(Vec<2>(0.1, 0.5));  // far from the rest
  std::vector<std::uint8_t> wall(x.size(), 0), granular(x.size(), 1);
  const auto grid = test::grid_around<2>(x, kernel.re);
  std::vector<Real> phi(x.size()), n(x.size());
  volume_fraction<2>(grid, x, kernel, n0, granular, wall, phi);
  number_density<2>(grid, x, kernel, n);
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    CHECK(phi[i] == doctest::Approx(std::min(1.0, n[i] / n0)).epsilon(1e-14));
  CHECK(phi.back() == 0.0);  // n = 0: no neighbours, no volume
}
