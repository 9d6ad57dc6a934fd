// The free-surface profile h(x) of a body and the area under it, against a lattice trapezoid
// whose column heights are known exactly.
#include "wcmps/measure/surface_profile.hpp"

#include <doctest/doctest.h>

#include <cmath>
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

TEST_CASE("measure: the smoothed surface removes one-column teeth and keeps steps and slopes where they are") {
  const Real dl = 0.01;
  // A flat top 20 dl high over columns 0-11, a slope 2 dl a column down from there to column 19; a
  // grain 4 dl above the top at column 3, a gap 3 dl deep at column 8. The median of 5 columns gives
  // back the top and the slope exactly (both are monotone); the windows of the end columns shrink to
  // the column itself.
  auto height = [](int k) { return (k <= 11 ? 20 : 20 - 2 * (k - 11)) * 1.0; };
  std::vector<SurfacePoint> teeth;
  for (int k = 0; k < 20; ++k) teeth.push_back({(k + 0.5) * dl, height(k) * dl});
  teeth[3].h += 4 * dl;
  teeth[8].h -= 3 * dl;
  const auto smooth = smoothed_surface(teeth, 2, dl);
  REQUIRE(smooth.size() == teeth.size());
  for (int k = 0; k < 20; ++k) {
    CAPTURE(k);
    const auto uk = static_cast<std::size_t>(k);
    CHECK(smooth[uk].x == teeth[uk].x);
    CHECK(smooth[uk].h == doctest::Approx(height(k) * dl));
  }
  // A step of 5 dl between columns 9 and 10 (a flat top ending at a wall of grains) stays there.
  std::vector<SurfacePoint> step;
  for (int k = 0; k < 20; ++k) step.push_back({(k + 0.5) * dl, (k < 10 ? 20 : 15) * dl});
  const auto kept = smoothed_surface(step, 2, dl);
  for (int k = 0; k < 20; ++k) CHECK(kept[static_cast<std::size_t>(k)].h == step[static_cast<std::size_t>(k)].h);
  // A column that holds no particle is no part of a window: column 10, far from the others, is its
  // own, and so are the ends 0 and 1 (one neighbour on one side only).
  const std::vector<SurfacePoint> apart{
      {0.5 * dl, 3 * dl}, {1.5 * dl, 9 * dl}, {2.5 * dl, 4 * dl}, {10.5 * dl, 1 * dl}};
  const auto alone = smoothed_surface(apart, 2, dl);
  CHECK(alone[0].h == doctest::Approx(3 * dl));
  CHECK(alone[1].h == doctest::Approx(4 * dl));  // {3, 9, 4}
  CHECK(alone[2].h == doctest::Approx(4 * dl));  // its own: one neighbour to the left, none within reach to the right
  CHECK(alone[3].h == doctest::Approx(1 * dl));
}

TEST_CASE("measure: the RMSE of one surface profile against another, over the points of both") {
  // Against itself: 0; a profile raised by c everywhere on the same columns: c.
  std::vector<SurfacePoint> flat;
  for (int k = 0; k < 10; ++k) flat.push_back({k + 0.5, 1.0});
  std::vector<SurfacePoint> raised = flat;
  for (auto& p : raised) p.h += 0.25;
  CHECK(profile_rmse(flat, flat) == 0);
  CHECK(profile_rmse(raised, flat) == doctest::Approx(0.25));
  // h = x sampled at x = 0..10 (11 points) against h = x at x = 0.5..9.5 (10): linear between the
  // points, so they agree inside; at x = 0 the shorter one holds its first height 0.5 (d = 0.5),
  // at x = 10 it has ended (h = 0, d = 10): sqrt((0.25 + 100) / 21).
  std::vector<SurfacePoint> long_one, short_one;
  for (int k = 0; k <= 10; ++k) long_one.push_back({Real(k), Real(k)});
  for (int k = 0; k < 10; ++k) short_one.push_back({k + 0.5, k + 0.5});
  CHECK(profile_rmse(short_one, long_one) == doctest::Approx(std::sqrt(100.25 / 21)));
  CHECK(profile_rmse(long_one, short_one) == doctest::Approx(std::sqrt(100.25 / 21)));
  CHECK(std::isnan(profile_rmse({}, flat)));
  CHECK(std::isnan(profile_rmse(flat, {})));
}
