// The Coulomb limit of a ghost wall (stepping/wall_friction.hpp) in both forms of operator II.
// Closed form: in a uniform shear u = gamma y above a floor at y = 0, continued linearly into the
// floor's ghosts (u_g = gamma y_g), every ghost pair has |du_t| = gamma delta, so the measured wall
// stress is tau_w,i = eta gamma for every particle within r_e of the floor. The ghost part of the
// viscous force of particle i must then be scaled by s_i = min(1, mu_w p'_i / (eta gamma)), and
// nothing else may change; a particle with no normal stress (normal_stress < 0: not granular)
// keeps its full ghost part.
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/stepping/implicit_viscosity.hpp"
#include "wcmps/stepping/viscous_term.hpp"

#include <doctest/doctest.h>

#include <limits>

using namespace wcmps;

namespace {

constexpr Real dl = 0.01, eta = 2.0, gamma_ = 3.0, mu_w = 0.5;  // eta gamma = 6 Pa
constexpr Real inf = std::numeric_limits<Real>::infinity();

struct ShearLayer {
  std::vector<Vec<2>> x, u, normal;
  std::vector<Real> eta, rho, mu, p_eff;
  std::vector<std::uint8_t> wall;
};

// 30 x 10 particles above the floor, 3 rows of ghosts below it.
ShearLayer shear_layer() {
  ShearLayer s;
  for (int j = -3; j < 10; ++j)
    for (int i = 0; i < 30; ++i) {
      const Vec<2> x((i + 0.5) * dl, (j + 0.5) * dl);
      const bool ghost = j < 0;
      s.x.push_back(x);
      s.u.emplace_back(gamma_ * x[1], 0.0);  // continued linearly into the ghosts
      s.normal.push_back(ghost ? Vec<2>(0, 1) : Vec<2>::Zero());
      s.eta.push_back(eta);
      s.rho.push_back(1000.0);
      s.wall.push_back(ghost ? 1 : 0);
      s.mu.push_back(ghost ? mu_w : inf);
      // p' = 10 Pa in the first row (mu_w p' = 5 Pa, under eta gamma: limited) and 30 Pa in the
      // second (15 Pa: not limited); every third column is not granular (no limit).
      s.p_eff.push_back(ghost ? 0.0 : (i % 3 == 2 ? -1.0 : 200.0 * x[1] / (10 * dl)));
    }
  return s;
}

// The ghost part of (div tau)_i of Eq. (SS2), summed here pair by pair.
Vec<2> ghost_part(const ShearLayer& s, std::size_t i, const mps::Kernel& kernel, Real k) {
  Vec<2> sum = Vec<2>::Zero();
  for (std::size_t g = 0; g < s.x.size(); ++g) {
    const Real r = (s.x[g] - s.x[i]).norm();
    if (s.wall[g] && r < kernel.re) sum += k * (eta / 2) * kernel(r) * (s.u[g] - s.u[i]);
  }
  return sum;
}

Real expected_scale(const ShearLayer& s, std::size_t i) {
  if (s.p_eff[i] < 0) return 1;
  return std::min<Real>(1, mu_w * s.p_eff[i] / (eta * gamma_));
}

}  // namespace

TEST_CASE("wall friction: the ghost part of operator II is scaled by min(1, mu_w p' / tau_w), explicit and implicit") {
  const ShearLayer s = shear_layer();
  const mps::Kernel kernel{mps::KernelType::spiky, 2.1 * dl};
  const auto lc = mps::lattice_constants<2>(kernel, dl);
  mps::CellGrid<2> grid(Vec<2>(0, -0.04), Vec<2>(0.3, 0.1), kernel.re);
  grid.build(s.x);
  const WallFriction<2> friction{s.mu, s.normal, s.p_eff};
  const ViscousInput<2> plain{grid, s.x, s.u, s.eta, s.wall, kernel, lc.n0, lc.lambda};
  ViscousInput<2> coulomb = plain;
  coulomb.wall_friction = &friction;
  const Real k = 4.0 * 2 / (lc.lambda * lc.n0);
  const std::size_t n = s.x.size();

  std::vector<Vec<2>> f_plain(n), f_coulomb(n);
  std::vector<Mat<2>> scratch(n);
  viscous_term<2>(ViscousOperator::harmonic_mean, plain, f_plain, scratch);
  viscous_term<2>(ViscousOperator::harmonic_mean, coulomb, f_coulomb, scratch);

  ImplicitViscousOperator<2> a_plain, a_coulomb;
  const Real dt = 1e-3;
  a_plain.assemble(plain, s.rho, dt);
  a_coulomb.assemble(coulomb, s.rho, dt);
  std::vector<Vec<2>> b(n, Vec<2>::Zero());
  const Eigen::VectorXd rhs_plain = a_plain.right_hand_side(b, 0), rhs_coulomb = a_coulomb.right_hand_side(b, 0);

  int limited = 0, free = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.wall[i]) continue;
    const Vec<2> g = ghost_part(s, i, kernel, k);
    const Real sc = expected_scale(s, i);
    if (g.norm() == 0) continue;  // beyond r_e of the floor
    (sc < 1 ? limited : free) += 1;
    CAPTURE(i);
    CAPTURE(sc);
    // Explicit: only the ghost part changes, by the factor s_i.
    const Vec<2> expected = f_plain[i] - g + sc * g;
    CHECK((f_coulomb[i] - expected).norm() <= 1e-9 * f_plain[i].norm() + 1e-9 * g.norm());
    // Implicit: the ghost couplings in the diagonal and the ghost velocities on the right-hand
    // side are scaled by s_i; the phase-phase entries are unchanged.
    const auto r = static_cast<std::size_t>(a_plain.row_of(i));
    Real ghost_c = 0, ghost_flux = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const Real dist = (s.x[q] - s.x[i]).norm();
      if (s.wall[q] && dist < kernel.re) ghost_c += k * (eta / 2) * kernel(dist), ghost_flux += k * (eta / 2) * kernel(dist) * s.u[q][0];
    }
    CHECK(a_coulomb.entry(r, r) == doctest::Approx(a_plain.entry(r, r) - (1 - sc) * ghost_c).epsilon(1e-12));
    CHECK(rhs_coulomb[static_cast<Eigen::Index>(r)] ==
          doctest::Approx(rhs_plain[static_cast<Eigen::Index>(r)] - (1 - sc) * ghost_flux).epsilon(1e-12));
    if (r + 1 < a_plain.rows()) CHECK(a_coulomb.entry(r, r + 1) == a_plain.entry(r, r + 1));
  }
  // Both cases occur: rows under the limit and rows above it (and the non-granular columns).
  CHECK(limited == 20);
  CHECK(free == 40);
}

TEST_CASE("wall friction: a free-slip ghost (no tangential jump) carries no traction and is never scaled") {
  CoulombSums<2> s;
  const std::vector<Real> mu{inf, 0.3};
  const std::vector<Vec<2>> normal{Vec<2>::Zero(), Vec<2>(0, 1)};
  const std::vector<Real> p_eff{10.0, 0.0};
  const WallFriction<2> f{mu, normal, p_eff};
  CHECK(coulomb_limited<2>(&f, 0, 1));
  CHECK_FALSE(coulomb_limited<2>(&f, 0, 0));          // a ghost of a wall with no limit
  CHECK_FALSE(coulomb_limited<2>(nullptr, 0, 1));     // no Coulomb walls in the scene
  // Same tangential velocity as the particle, only a normal jump: traction 0, scale 1.
  add_coulomb_pair<2>(s, f, 1, 5.0, 0.5, 1.0, Vec<2>(0, -0.01), Vec<2>(1.0, 0.2), Vec<2>(1.0, 0.0));
  CHECK(s.traction == doctest::Approx(0.0));
  CHECK(s.limit == doctest::Approx(1.0 * 0.5 * 0.01 * 0.3));
  CHECK(coulomb_scale(s, 10.0) == 1.0);
  // With a tangential jump of 2 m/s: traction 5 * 2 = 10 against the cap 10 * 0.0015 = 0.015.
  add_coulomb_pair<2>(s, f, 1, 5.0, 0.5, 1.0, Vec<2>(0, -0.01), Vec<2>(1.0, 0.0), Vec<2>(-1.0, 0.0));
  CHECK(coulomb_scale(s, 10.0) == doctest::Approx(10.0 * 2 * 0.0015 / 10.0));
  CHECK(coulomb_scale(s, 0.0) == 0.0);  // no normal stress: no friction
}
