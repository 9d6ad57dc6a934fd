// The granular surface finder (Eq. h_i, Sec. 3.2.1): depth h_i and surface particle j against a
// brute-force O(N^2) search, on random, tilted-surface, periodic and 3-D beds, with the vertical
// along any axis and either sign, and with gravity off the axes (an inclined bed, periodic along
// the slope); refusal of a zero gravity.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "granular_surface.hpp"  // plugins/effective_pressure/effective_pressure/
#include "unit/effective_pressure/ep_test_support.hpp"

using wcmps::Index;
using wcmps::Real;
using wcmps::Vec;
using wcmps::effective_pressure::GranularSurface;
using wcmps::ep_test::brute_force_surface;

namespace {

constexpr Real dl = wcmps::ep_test::dl;

/// A point set with target and candidate masks.
template <int D>
struct Cloud {
  std::vector<Vec<D>> x;
  std::vector<std::uint8_t> target, candidate;
  void add(const Vec<D>& p, bool is_target, bool is_candidate) {
    x.push_back(p);
    target.push_back(is_target ? 1 : 0);
    candidate.push_back(is_candidate ? 1 : 0);
  }
};

/// Runs the finder and the brute force on the cloud; checks equal depths and equal j for every
/// target, untouched entries elsewhere; returns how many targets found a j other than themselves
/// (so that a test can require a non-trivial case).
template <int D>
int compare(const Cloud<D>& c, const Vec<D>& gravity, const std::array<bool, D>& periodic = {},
            const Vec<D>& lower = Vec<D>::Zero(), const Vec<D>& upper = Vec<D>::Zero()) {
  GranularSurface<D> finder(gravity, dl, periodic, lower, upper);
  // The reach is dl up to the relative 1e-9 that keeps lattice neighbours (dl apart, up to
  // rounding) consistently out of it.
  CHECK(finder.reach() < dl);
  CHECK(finder.reach() > dl * (1 - 1e-8));
  const std::size_t n = c.x.size();
  std::vector<Real> depth(n, wcmps::ep_test::sentinel);
  std::vector<Index> surface(n, -2);
  finder.find(c.x, c.target, c.candidate, depth, surface);
  Vec<D> period = Vec<D>::Zero();
  for (int a = 0; a < D; ++a)
    if (periodic[static_cast<std::size_t>(a)]) period[a] = upper[a] - lower[a];
  std::vector<Real> depth_ref;
  std::vector<Index> surface_ref;
  brute_force_surface<D>(c.x, c.target, c.candidate, finder.vertical_axis(), finder.up_sign(), finder.reach(), period,
                         depth_ref, surface_ref);
  int mismatches = 0, others = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (depth[i] != depth_ref[i] || surface[i] != surface_ref[i]) {
      if (++mismatches <= 5)
        FAIL_CHECK("particle " << i << ": depth " << depth[i] << " (brute force " << depth_ref[i] << "), surface "
                               << surface[i] << " (brute force " << surface_ref[i] << ")");
    }
    if (c.target[i] && surface[i] >= 0 && surface[i] != static_cast<Index>(i)) ++others;
  }
  CHECK(mismatches == 0);
  return others;
}

template <int D>
Vec<D> down(int axis, Real sign = -1) {
  Vec<D> gv = Vec<D>::Zero();
  gv[axis] = sign * wcmps::ep_test::g;
  return gv;
}

}  // namespace

TEST_CASE("effective pressure: the surface finder matches a brute-force search on a random 2-D bed") {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<Real> ux(0, 40 * dl), uy(0, 30 * dl), u01(0, 1);
  Cloud<2> c;
  for (int k = 0; k < 2500; ++k) {
    const bool granular = u01(rng) < 0.9;
    c.add(Vec<2>(ux(rng), uy(rng)), granular, granular && u01(rng) < 0.6);
  }
  // Isolated particles (no candidate within dl horizontally), one of them a candidate itself.
  c.add(Vec<2>(100 * dl, 5 * dl), true, false);
  c.add(Vec<2>(-50 * dl, 5 * dl), true, true);
  // Non-finite positions: a target gets (0, -1), a candidate is ignored.
  c.add(Vec<2>(std::nan(""), 5 * dl), true, true);
  const int others = compare<2>(c, down<2>(1));
  CHECK(others > 1000);

  // The isolated ones: depth 0 and no surface, or themselves.
  GranularSurface<2> finder(down<2>(1), dl);
  std::vector<Real> depth(c.x.size(), -1);
  std::vector<Index> surface(c.x.size(), -2);
  finder.find(c.x, c.target, c.candidate, depth, surface);
  const std::size_t n = c.x.size();
  CHECK(surface[n - 3] == -1);
  CHECK(depth[n - 3] == 0);
  CHECK(surface[n - 2] == static_cast<Index>(n - 2));
  CHECK(depth[n - 2] == 0);
  CHECK(surface[n - 1] == -1);
  CHECK(depth[n - 1] == 0);

  // Two clusters 1e5 dl apart: the columns span far more ids than there are candidates, so they
  // are looked up by binary search instead of the dense table.
  Cloud<2> far = c;
  for (std::size_t i = 0; i + 3 < n; ++i) far.add(Vec<2>(c.x[i][0] + 1e5 * dl, c.x[i][1]), c.target[i], c.candidate[i]);
  CHECK(compare<2>(far, down<2>(1)) > 2000);
}

TEST_CASE("effective pressure: the surface finder matches a brute-force search under tilted surfaces") {
  // Lattice beds under a surface y < 8 dl + x tan(theta): exact lattice columns (exactly dl apart,
  // never within reach: only the own column counts), columns jittered horizontally only (the
  // neighbouring columns in reach, rows of equal height: ties broken by the index), and jittered
  // in both directions.
  for (const Real theta : {0.0, 25.0, 60.0}) {
    for (const Real jitter : {0.0, 0.3, -0.3}) {
      CAPTURE(theta);
      CAPTURE(jitter);
      std::mt19937_64 rng(7);
      const Real jx = std::abs(jitter) * dl, jy = jitter > 0 ? jitter * dl : 0.0;
      std::uniform_real_distribution<Real> ux(-jx, jx), uy(-jy, jy), u01(0, 1);
      Cloud<2> c;
      const Real slope = std::tan(theta * 3.14159265358979323846 / 180);
      for (int i = 0; i < 40; ++i) {
        for (int k = 0; k < 60; ++k) {
          const Real x = (i + 0.5) * dl, y = (k + 0.5) * dl;
          if (y > 8 * dl + x * slope) continue;
          // Candidates everywhere except a few holes; the top rows sometimes below phi = 0.5.
          c.add(Vec<2>(x + ux(rng), y + (jy > 0 ? uy(rng) : 0.0)), true, u01(rng) < 0.9);
        }
      }
      const int others = compare<2>(c, down<2>(1));
      if (jitter != 0) CHECK(others > 100);
    }
  }
}

TEST_CASE("effective pressure: the surface finder matches a brute-force search with the vertical along x or upward") {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<Real> ux(0, 20 * dl), uy(0, 30 * dl), u01(0, 1);
  Cloud<2> c;
  for (int k = 0; k < 1500; ++k) c.add(Vec<2>(ux(rng), uy(rng)), u01(rng) < 0.8, u01(rng) < 0.7);
  CHECK(compare<2>(c, down<2>(0, -1)) > 300);  // gravity along -x: "up" is +x
  CHECK(compare<2>(c, down<2>(0, +1)) > 300);  // gravity along +x: "up" is -x
  CHECK(compare<2>(c, down<2>(1, +1)) > 300);  // gravity along +y: "up" is -y
  GranularSurface<2> f(down<2>(0, +1), dl);
  CHECK(f.vertical_axis() == 0);
  CHECK(f.up_sign() == -1);
}

TEST_CASE("effective pressure: the surface finder takes the minimum image along a periodic axis") {
  // Period 10.5 dl (not a multiple of dl: columns wider than dl), positions inside the period and
  // crowded near both ends, so that many reaches cross the seam.
  const Real period = 10.5 * dl;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> ux(0, period), uy(0, 20 * dl), edge(0, 1.5 * dl), u01(0, 1);
  Cloud<2> c;
  for (int k = 0; k < 1200; ++k) {
    Real x = ux(rng);
    if (k % 3 == 0) x = edge(rng);
    if (k % 3 == 1) x = period - edge(rng);
    c.add(Vec<2>(x, uy(rng)), u01(rng) < 0.9, u01(rng) < 0.6);
  }
  const std::array<bool, 2> periodic{true, false};
  CHECK(compare<2>(c, down<2>(1), periodic, Vec<2>(0, -1), Vec<2>(period, 1)) > 500);
  // A period shorter than three columns (every column is a neighbour of every other, via the
  // seam on both sides), and one shorter than dl (one column, three images).
  for (const Real p : {2.5 * dl, 0.7 * dl}) {
    CAPTURE(p);
    Cloud<2> s;
    std::uniform_real_distribution<Real> up(0, p);
    for (int k = 0; k < 300; ++k) s.add(Vec<2>(up(rng), uy(rng)), u01(rng) < 0.9, u01(rng) < 0.6);
    compare<2>(s, down<2>(1), periodic, Vec<2>(0, -1), Vec<2>(p, 1));
  }
}

TEST_CASE("effective pressure: the surface finder matches a brute-force search in 3-D") {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<Real> uh(0, 15 * dl), uv(0, 15 * dl), u01(0, 1);
  Cloud<3> c;
  for (int k = 0; k < 3000; ++k) {
    const bool granular = u01(rng) < 0.9;
    c.add(Vec<3>(uh(rng), uh(rng), uv(rng)), granular, granular && u01(rng) < 0.6);
  }
  CHECK(compare<3>(c, down<3>(2)) > 1000);
  // Vertical along y (the horizontal plane is x-z), periodic in z.
  const std::array<bool, 3> periodic{false, false, true};
  CHECK(compare<3>(c, down<3>(1), periodic, Vec<3>(0, 0, 0), Vec<3>(15 * dl, 15 * dl, 15 * dl)) > 1000);
  // A lattice bed under a tilted plane: lattice neighbours (dl and sqrt(2) dl away) never count.
  Cloud<3> t;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      for (int k = 0; k < 20; ++k) {
        const Vec<3> p((i + 0.5) * dl, (j + 0.5) * dl, (k + 0.5) * dl);
        if (p[2] < 5 * dl + 0.5 * p[0] + 0.3 * p[1]) t.add(p, true, true);
      }
  CHECK(compare<3>(t, down<3>(2)) > 1000);
  // On the lattice every particle's surface is the top of its own column.
  GranularSurface<3> f(down<3>(2), dl);
  std::vector<Real> depth(t.x.size());
  std::vector<Index> surface(t.x.size());
  f.find(t.x, t.target, t.candidate, depth, surface);
  int off_column = 0;
  for (std::size_t i = 0; i < t.x.size(); ++i) {
    const Vec<3>& xj = t.x[static_cast<std::size_t>(surface[i])];
    if (xj[0] != t.x[i][0] || xj[1] != t.x[i][1]) ++off_column;
  }
  CHECK(off_column == 0);
}

// Off the axes: the brute force over every candidate and its periodic images (n = -4..4 along
// each periodic axis that gravity is not normal to; the minimum image along one it is normal to),
// with the height s = up . (x_j + shift) and the horizontal distance |d - (up . d) up|.
template <int D>
int compare_inclined(const Cloud<D>& c, const Vec<D>& gravity, const std::array<bool, D>& periodic, const Vec<D>& lower,
                     const Vec<D>& upper) {
  GranularSurface<D> finder(gravity, dl, periodic, lower, upper);
  REQUIRE_FALSE(finder.axis_aligned());
  const Vec<D> up = finder.up();
  CHECK(std::abs(up.norm() - 1) < 1e-15);
  CHECK(std::abs(up.dot(gravity) + gravity.norm()) < 1e-12 * gravity.norm());
  const std::size_t n = c.x.size();
  std::vector<Real> depth(n, wcmps::ep_test::sentinel);
  std::vector<Index> surface(n, -2);
  finder.find(c.x, c.target, c.candidate, depth, surface);
  std::vector<Vec<D>> shifts{Vec<D>::Zero()};
  for (int a = 0; a < D; ++a) {
    if (!periodic[static_cast<std::size_t>(a)] || gravity[a] == 0) continue;
    std::vector<Vec<D>> more;
    for (const Vec<D>& b : shifts)
      for (int m = -4; m <= 4; ++m) more.push_back(b + static_cast<Real>(m) * (upper[a] - lower[a]) * Vec<D>::Unit(a));
    shifts = more;
  }
  const Real reach2 = finder.reach() * finder.reach();
  int mismatches = 0, others = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!c.target[i]) {
      CHECK(depth[i] == wcmps::ep_test::sentinel);
      continue;
    }
    Real best = -std::numeric_limits<Real>::infinity();
    Index best_j = -1;
    for (std::size_t j = 0; j < n; ++j) {
      if (!c.candidate[j]) continue;
      for (const Vec<D>& shift : shifts) {
        const Vec<D> xj = c.x[j] + shift;
        Vec<D> d = xj - c.x[i];
        for (int a = 0; a < D; ++a)
          if (periodic[static_cast<std::size_t>(a)] && gravity[a] == 0)
            d[a] -= (upper[a] - lower[a]) * std::round(d[a] / (upper[a] - lower[a]));
        const Real along = up.dot(d);
        if (!((d - along * up).squaredNorm() < reach2)) continue;
        const Real sj = up.dot(xj);
        if (sj > best || (sj == best && static_cast<Index>(j) < best_j)) {
          best = sj;
          best_j = static_cast<Index>(j);
        }
      }
    }
    const Real expected = best_j >= 0 ? std::max(Real(0), best - up.dot(c.x[i])) : 0.0;
    if (surface[i] != best_j || std::abs(depth[i] - expected) > 1e-12) {
      if (++mismatches <= 5)
        FAIL_CHECK("particle " << i << ": depth " << depth[i] << " (brute force " << expected << "), surface "
                               << surface[i] << " (brute force " << best_j << ")");
    }
    if (surface[i] >= 0 && surface[i] != static_cast<Index>(i)) ++others;
  }
  CHECK(mismatches == 0);
  return others;
}

TEST_CASE("effective pressure: the surface finder matches a brute-force search with an inclined gravity") {
  std::mt19937_64 rng(25);
  std::uniform_real_distribution<Real> u01(0, 1);
  const Real theta = 25.0 * M_PI / 180.0, g = wcmps::ep_test::g;
  const Vec<2> inclined(g * std::sin(theta), -g * std::cos(theta));  // down the slope along +x
  SUBCASE("2-D, a layer periodic along the slope (the material above wraps across the seam)") {
    const Real length = 10.5 * dl, height = 20 * dl;
    Cloud<2> c;
    for (int k = 0; k < 1500; ++k) {
      const Real x = length * u01(rng), y = height * u01(rng);
      const bool granular = y < 12 * dl + 3 * dl * std::sin(6.28 * x / length);
      c.add(Vec<2>(x, y), granular || u01(rng) < 0.1, granular && u01(rng) < 0.8);
    }
    const std::array<bool, 2> periodic{true, false};
    CHECK(compare_inclined<2>(c, inclined, periodic, Vec<2>(0, 0), Vec<2>(length, height)) > 500);
    // A period shorter than the horizontal reach of a column: many images.
    Cloud<2> s;
    for (int k = 0; k < 400; ++k) s.add(Vec<2>(2.5 * dl * u01(rng), height * u01(rng)), true, u01(rng) < 0.7);
    compare_inclined<2>(s, inclined, periodic, Vec<2>(0, 0), Vec<2>(2.5 * dl, height));
  }
  SUBCASE("2-D, no periodic axis, gravity up the other way") {
    Cloud<2> c;
    for (int k = 0; k < 1200; ++k) c.add(Vec<2>(15 * dl * u01(rng), 15 * dl * u01(rng)), true, u01(rng) < 0.6);
    CHECK(compare_inclined<2>(c, Vec<2>(-3.0, 9.0), {false, false}, Vec<2>(0, 0), Vec<2>(15 * dl, 15 * dl)) > 300);
  }
  SUBCASE("3-D, gravity in the x-z plane, periodic along x (inclined) and y (normal to gravity)") {
    Cloud<3> c;
    for (int k = 0; k < 2500; ++k)
      c.add(Vec<3>(8.5 * dl * u01(rng), 6.5 * dl * u01(rng), 12 * dl * u01(rng)), u01(rng) < 0.9, u01(rng) < 0.6);
    const Vec<3> g3(g * std::sin(theta), 0.0, -g * std::cos(theta));
    CHECK(compare_inclined<3>(c, g3, {true, true, false}, Vec<3>(0, 0, 0), Vec<3>(8.5 * dl, 6.5 * dl, 12 * dl)) > 800);
  }
  SUBCASE("3-D, gravity off every axis, periodic along x") {
    Cloud<3> c;
    for (int k = 0; k < 2000; ++k)
      c.add(Vec<3>(9 * dl * u01(rng), 9 * dl * u01(rng), 12 * dl * u01(rng)), true, u01(rng) < 0.6);
    CHECK(compare_inclined<3>(c, Vec<3>(2.0, -1.5, -9.0), {true, false, false}, Vec<3>(0, 0, 0),
                              Vec<3>(9 * dl, 9 * dl, 12 * dl)) > 600);
  }
}

TEST_CASE("effective pressure: the surface finder gives depth = top minus height on a lattice column") {
  Cloud<2> c;
  for (int k = 0; k < 10; ++k) c.add(Vec<2>(0.5 * dl, (k + 0.5) * dl), true, k < 8);  // two top ones loose
  GranularSurface<2> f(down<2>(1), dl);
  std::vector<Real> depth(10, -1);
  std::vector<Index> surface(10, -2);
  f.find(c.x, c.target, c.candidate, depth, surface);
  for (int k = 0; k < 10; ++k) {
    CAPTURE(k);
    CHECK(surface[static_cast<std::size_t>(k)] == 7);
    CHECK(depth[static_cast<std::size_t>(k)] == std::max(Real(0), c.x[7][1] - c.x[static_cast<std::size_t>(k)][1]));
  }
  CHECK(depth[9] == 0);  // above its surface: clamped
}

TEST_CASE("effective pressure: the surface finder refuses a zero or non-finite gravity and bad sizes") {
  CHECK_THROWS_AS(GranularSurface<2>(Vec<2>(0.0, 0.0), dl), std::invalid_argument);
  CHECK_THROWS_AS(GranularSurface<2>(Vec<2>(0.0, std::nan("")), dl), std::invalid_argument);
  CHECK_THROWS_AS(GranularSurface<2>(Vec<2>(0.0, -9.81), 0.0), std::invalid_argument);
  CHECK_NOTHROW(GranularSurface<2>(Vec<2>(1.0, -9.81), dl));
  CHECK_NOTHROW(GranularSurface<3>(Vec<3>(0.0, 1e-3, -9.81), dl));
  std::string message;
  try {
    const GranularSurface<2> bad(Vec<2>(0.0, 0.0), dl);
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  WCMPS_CHECK_CONTAINS(message, "gravity [0, 0] is zero");
  // Gravity a hair off a short periodic axis: the material above a particle would wrap around the
  // period hundreds of times.
  message.clear();
  try {
    const GranularSurface<2> bad(Vec<2>(1.0, -1e-4), dl, {true, false}, Vec<2>(0, 0), Vec<2>(2 * dl, 100 * dl));
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  WCMPS_CHECK_CONTAINS(message, "spans more than 64 periods");
  GranularSurface<2> f(down<2>(1), dl);
  std::vector<Vec<2>> x(3, Vec<2>::Zero());
  std::vector<std::uint8_t> m3(3, 1), m2(2, 1);
  std::vector<Real> d3(3), d2(2);
  std::vector<Index> s3(3), s2(2);
  CHECK_THROWS_AS(f.find(x, m2, m3, d3, s3), std::invalid_argument);
  CHECK_THROWS_AS(f.find(x, m3, m3, d2, s3), std::invalid_argument);
  CHECK_THROWS_AS(f.find(x, m3, m3, d3, s2), std::invalid_argument);
  CHECK_NOTHROW(f.find(x, m3, m3, d3, s3));
}
