// The DPC collision term (particle_collision.hpp) against the closed forms of a two-body
// inelastic collision: restitution 0 inside l_c/2, the weight sqrt(W(r)/W(l_c/2)) beyond, pairwise
// momentum kept, no change for separating, sliding or distant pairs, walls of infinite mass.
#include <doctest/doctest.h>

#include "plugins/step_hook/particle_collision/particle_collision.hpp"
#include "support/mps_test_support.hpp"

#include <cmath>
#include <vector>

using namespace wcmps;
using namespace wcmps::hooks;

namespace {

struct Pair {
  std::vector<Vec<2>> x, u, du, normal;
  std::vector<Real> rho;
  std::vector<std::uint8_t> phase;
  Index colliding = 0;
};

// Two particles (or a particle and a ghost, phase[1] = 0) on the x axis, r apart.
Pair collide(Real r, Vec<2> u0, Vec<2> u1, Real rho0, Real rho1, bool ghost, const CollisionInput& c) {
  Pair p;
  p.x = {Vec<2>(0.5, 0.5), Vec<2>(0.5 + r, 0.5)};
  p.u = {u0, u1};
  p.rho = {rho0, rho1};
  p.phase = {1, static_cast<std::uint8_t>(ghost ? 0 : 1)};
  p.normal = {Vec<2>::Zero(), ghost ? Vec<2>(-1, 0) : Vec<2>::Zero()};
  p.du.assign(2, Vec<2>::Constant(7));  // overwritten
  const auto grid = mps::test::grid_around<2>(p.x, 0.3);
  p.colliding = particle_collision<2>(grid, p.x, p.u, p.rho, p.phase, p.normal, c, p.du);
  return p;
}

const CollisionInput lc{0.1, mps::KernelType::spiky};

}  // namespace

TEST_CASE("DPC: a close head-on pair of equal masses leaves with a common velocity (restitution 0)") {
  const Real v = 0.8;
  const Pair p = collide(0.3 * lc.distance, Vec<2>(v, 0.1), Vec<2>(-v, -0.2), 1000, 1000, false, lc);
  CHECK(p.colliding == 2);
  // du_0 = 1/2 (u_01 . e) e = 1/2 (-2v) e_x.
  CHECK(p.du[0].x() == doctest::Approx(-v));
  CHECK(p.du[1].x() == doctest::Approx(v));
  CHECK(p.du[0].y() == 0);  // the tangential velocity is untouched
  CHECK(p.du[1].y() == 0);
  CHECK(p.u[0].x() + p.du[0].x() == doctest::Approx(p.u[1].x() + p.du[1].x()));
}

TEST_CASE("DPC: unequal masses share the impulse by m_j/(m_i+m_j), and momentum is kept") {
  const Pair p = collide(0.2 * lc.distance, Vec<2>(1.0, 0), Vec<2>(-0.5, 0), 1000, 3000, false, lc);
  const Real approach = -1.5;  // (u_1 - u_0) . e_x
  CHECK(p.du[0].x() == doctest::Approx(0.75 * approach));
  CHECK(p.du[1].x() == doctest::Approx(-0.25 * approach));
  CHECK(1000 * p.du[0].x() + 3000 * p.du[1].x() == doctest::Approx(0).epsilon(1e-12));
  // Restitution 0: both leave with the centre-of-mass velocity (1000 - 1500) / 4000.
  CHECK(p.u[0].x() + p.du[0].x() == doctest::Approx(-0.125));
  CHECK(p.u[1].x() + p.du[1].x() == doctest::Approx(-0.125));
}

TEST_CASE("DPC: between l_c/2 and l_c the share is weighted by sqrt(W(r, l_c) / W(l_c/2, l_c))") {
  const Real r = 0.75 * lc.distance;
  const Real k = std::sqrt(std::pow(0.25, 3) / std::pow(0.5, 3));  // spiky (1 - r/l_c)^3
  CHECK(collision_weight(lc, r) == doctest::Approx(k));
  CHECK(collision_weight(lc, 0.5 * lc.distance) == doctest::Approx(1));
  CHECK(collision_weight(lc, 0.49 * lc.distance) == 1);
  CHECK(collision_weight(lc, lc.distance) == 0);
  const CollisionInput kosh{0.1, mps::KernelType::koshizuka};  // W = l_c/r - 1: W(l_c/2) = 1
  CHECK(collision_weight(kosh, r) == doctest::Approx(std::sqrt(1 / 0.75 - 1)));
  const Pair p = collide(r, Vec<2>(0.4, 0), Vec<2>(0, 0), 1000, 1000, false, lc);
  CHECK(p.du[0].x() == doctest::Approx(k * 0.5 * -0.4));
  CHECK(p.du[1].x() == doctest::Approx(-k * 0.5 * -0.4));
}

TEST_CASE("DPC: separating, sliding and distant pairs are left alone") {
  const Pair apart = collide(0.3 * lc.distance, Vec<2>(-1, 0), Vec<2>(1, 0), 1000, 1000, false, lc);
  const Pair slide = collide(0.3 * lc.distance, Vec<2>(0, 1), Vec<2>(0, -1), 1000, 1000, false, lc);
  const Pair far = collide(1.01 * lc.distance, Vec<2>(1, 0), Vec<2>(-1, 0), 1000, 1000, false, lc);
  for (const Pair* p : {&apart, &slide, &far}) {
    CHECK(p->colliding == 0);
    CHECK(p->du[0] == Vec<2>::Zero());
    CHECK(p->du[1] == Vec<2>::Zero());
  }
}

TEST_CASE("DPC: a ghost is a wall of infinite mass moving with its normal velocity") {
  // The ghost's velocity (a mirrored tangential part of 3 m/s and a wall normal speed of 0.1 m/s
  // along -x) enters only through its normal part.
  const Pair p = collide(0.3 * lc.distance, Vec<2>(0.5, 0.2), Vec<2>(-0.1, 3.0), 1000, 1000, true, lc);
  CHECK(p.colliding == 1);
  CHECK(p.du[0].x() == doctest::Approx(-0.6));  // the particle leaves with the wall's -0.1
  CHECK(p.du[0].y() == 0);
  CHECK(p.du[1] == Vec<2>::Zero());  // ghosts get no correction
}
