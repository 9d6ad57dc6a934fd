// The free-surface profile h(x) of a body and the area under it, against a lattice trapezoid
// whose column heights are known exactly.
#include "wcmps/measure/surface_profile.hpp"

#include <doctest/doctest.h>

#include <numeric>

using namespace wcmps;

TEST_CASE("measure: the surface profile of a lattice trapezoid is its column tops and its area the trapezoid's") {
  const Real dl = 0.01, origin = 0.0, base = 0.0;
  // Column k (x = (k + 1/2) dl, k = 0..9) holds 20 - k particles: top at (20 - k) dl.
  ParticleSet<2> ps;
  std::vector<Vec<2>> x;
  for (int k = 0; k < 10; ++k)
    for (int r = 0; r < 20 - k; ++r) x.emplace_back((k + 0.5) * dl, (r + 0.5) * dl);
  x.emplace_back(0.5, 0.5);  // not a member: ignored
  ps.resize(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) ps.position()[i] = x[i];
  std::vector<std::size_t> members(x.size() - 1);
  std::iota(members.begin(), members.end(), std::size_t{0});
  const auto profile = surface_profile<2>(ps, members, 0, origin, base, dl);
  REQUIRE(profile.size() == 10);
  Real cells = 0;
  for (int k = 0; k < 10; ++k) {
    CHECK(profile[static_cast<std::size_t>(k)].x == doctest::Approx((k + 0.5) * dl));
    CHECK(profile[static_cast<std::size_t>(k)].h == doctest::Approx((20 - k) * dl));
    cells += 20 - k;
  }
  // Every particle stands for dl^2: the area is the particle count times dl^2.
  CHECK(profile_area(profile, dl) == doctest::Approx(cells * dl * dl));
  // A raised base lowers every height by the same amount; an origin shift moves the columns.
  const auto shifted = surface_profile<2>(ps, members, 0, -0.05, 0.02, dl);
  CHECK(shifted.front().x == doctest::Approx(0.055));
  CHECK(shifted.front().h == doctest::Approx(0.18));
}
