// Particle shifting (particle_shifting.hpp) on lattices against what it must do: nothing on a
// regular lattice, a displaced particle pushed back toward its site by -A dl |u| dt grad C, the
// step's limit, only along a free surface, and the velocity carried to first order in a linear
// shear (the MPS gradient of a linear field is exact on a square lattice: sum r_ij r_ij W / r_ij^2
// = n0 I / D there).
#include <doctest/doctest.h>

#include "plugins/step_hook/particle_shifting/particle_shifting.hpp"
#include "support/mps_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"

#include <cmath>
#include <vector>

using namespace wcmps;
using namespace wcmps::hooks;

namespace {

constexpr Real dl = 0.01;

struct Cloud {
  std::vector<Vec<2>> x, u, dr, du;
  std::vector<Real> n;
  std::vector<std::uint8_t> phase;
  mps::Kernel kernel{mps::KernelType::spiky, 3.1 * dl};
  Real n0 = mps::lattice_constants<2>(kernel, dl).n0;
  Real largest = 0;
  Cloud(int nx, int ny) {
    x = mps::test::make_lattice<2>({nx, ny}, dl, Vec<2>(0.5 * dl, 0.5 * dl));
    u.assign(x.size(), Vec<2>(1.0, 0.0));
    n.assign(x.size(), n0);  // a full neighbourhood unless a test says otherwise
    phase.assign(x.size(), 1);
  }
  std::size_t at(int i, int j, int nx) const { return static_cast<std::size_t>(j * nx + i); }
  void shift(const ShiftingInput& s, Real dt) {
    dr.assign(x.size(), Vec<2>::Constant(7));  // overwritten
    du.assign(x.size(), Vec<2>::Constant(7));
    const auto grid = mps::test::grid_around<2>(x, kernel.re);
    largest = particle_shift<2>(grid, x, u, n, phase, kernel, n0, dl, dt, s, dr, du);
  }
  // D/n0 sum_j (r_j - r_i) / r_ij^2 W_ij by brute force.
  Vec<2> grad_c(std::size_t i) const {
    Vec<2> g = Vec<2>::Zero();
    for (std::size_t j = 0; j < x.size(); ++j) {
      const Vec<2> d = x[j] - x[i];
      const Real r = d.norm();
      if (j != i && r < kernel.re) g += kernel(r) / (r * r) * d;
    }
    return 2.0 / n0 * g;
  }
};

}  // namespace

TEST_CASE("particle shifting: nothing moves on a regular lattice") {
  Cloud c(15, 15);
  c.shift(ShiftingInput{}, 1e-3);
  const std::size_t i = c.at(7, 7, 15);  // a full neighbourhood
  CHECK(c.dr[i].norm() < 1e-12 * dl);
  CHECK(c.du[i].norm() < 1e-9);
}

TEST_CASE("particle shifting: a displaced particle goes back toward its site, by -A dl |u| dt grad C") {
  Cloud c(15, 15);
  const std::size_t i = c.at(7, 7, 15);
  c.x[i] += Vec<2>(0.2 * dl, 0.1 * dl);
  c.u.assign(c.x.size(), Vec<2>::Zero());
  c.u[i] = Vec<2>(3.0, 4.0);  // |u| = 5; the others at rest: no velocity change from them matters here
  const Real dt = 1e-4;
  ShiftingInput s;
  s.correct_velocity = false;
  c.shift(s, dt);
  const Vec<2> expected = -s.coefficient * dl * 5.0 * dt * c.grad_c(i);
  CHECK((c.dr[i] - expected).norm() < 1e-12 * expected.norm());
  CHECK(c.dr[i].x() < 0);  // back toward the site
  CHECK(c.dr[i].y() < 0);
  CHECK(c.du[i] == Vec<2>::Zero());
  // Particles at rest are not shifted (|u| = 0); ghosts (phase 0) neither.
  CHECK(c.dr[c.at(6, 7, 15)] == Vec<2>::Zero());
  // A step a thousand times longer: the shift is limited to max_shift dl, in the same direction.
  c.shift(s, 0.1);
  CHECK(c.dr[i].norm() == doctest::Approx(s.max_shift * dl));
  CHECK(c.dr[i].normalized().dot(expected.normalized()) == doctest::Approx(1.0));
  CHECK(c.largest == doctest::Approx(s.max_shift));
}

TEST_CASE("particle shifting: a free-surface particle moves only along the surface") {
  Cloud c(15, 6);
  const std::size_t i = c.at(7, 5, 15);  // the top row
  c.x[i] += Vec<2>(0.2 * dl, 0.0);
  c.n[i] = 0.6 * c.n0;  // below surface_fraction n0
  c.shift(ShiftingInput{}, 1e-3);
  // The surface normal: the kernel-weighted first moment of the neighbours, into the bulk.
  Vec<2> m = Vec<2>::Zero();
  for (std::size_t j = 0; j < c.x.size(); ++j) {
    const Real r = (c.x[j] - c.x[i]).norm();
    if (j != i && r < c.kernel.re) m += c.kernel(r) * (c.x[j] - c.x[i]);
  }
  CHECK(m.y() < 0);
  CHECK(std::abs(c.dr[i].dot(m)) < 1e-12 * c.dr[i].norm() * m.norm());
  CHECK(c.dr[i].x() < 0);  // back along the surface toward its site
  // The same particle taken for an interior one is pushed out of the bulk (grad C points into it).
  c.n[i] = c.n0;
  c.shift(ShiftingInput{}, 1e-3);
  CHECK(c.dr[i].y() > 1e-3 * c.dr[i].norm());
}

TEST_CASE("particle shifting: the velocity is carried to first order in a linear shear") {
  Cloud c(15, 15);
  const Real shear = 40.0;  // u = (shear y, 0)
  for (std::size_t k = 0; k < c.x.size(); ++k) c.u[k] = Vec<2>(2.0 + shear * c.x[k].y(), 0.0);
  const std::size_t i = c.at(7, 7, 15);
  c.x[i] += Vec<2>(0.15 * dl, 0.25 * dl);
  c.u[i] = Vec<2>(2.0 + shear * c.x[i].y(), 0.0);
  c.shift(ShiftingInput{}, 1e-3);
  REQUIRE(std::abs(c.dr[i].y()) > 0);
  // du = (grad u) dr = (shear dr_y, 0) up to the neighbourhood's irregularity around the displaced
  // particle (its own displacement is a quarter spacing): within 10 %.
  CHECK(c.du[i].x() == doctest::Approx(shear * c.dr[i].y()).epsilon(0.1));
  CHECK(std::abs(c.du[i].y()) < 1e-12);
  ShiftingInput kept;
  kept.correct_velocity = false;
  c.shift(kept, 1e-3);
  CHECK(c.du[i] == Vec<2>::Zero());
}

TEST_CASE("particle shifting: with the corrected gradient the velocity is carried exactly in a linear shear") {
  // The displaced particle of the test above (its neighbourhood irregular by a quarter spacing), and a
  // lattice whose rows slide (row k shifted by 0.3 k dl, as in a sheared flow): the corrected gradient
  // is exact for the linear field there; the paper's reads off on the sliding rows.
  for (const bool sliding : {false, true}) {
    CAPTURE(sliding);
    Cloud c(15, 15);
    const Real shear = 40.0;
    const std::size_t i = c.at(7, 7, 15);
    if (sliding)
      for (auto& p : c.x) p.x() += 0.3 * (p.y() / dl - 0.5) * dl;
    c.x[i] += Vec<2>(0.15 * dl, 0.25 * dl);
    for (std::size_t k = 0; k < c.x.size(); ++k) c.u[k] = Vec<2>(2.0 + shear * c.x[k].y(), -0.5);
    ShiftingInput corrected;
    corrected.corrected_gradient = true;
    c.shift(corrected, 1e-3);
    REQUIRE(std::abs(c.dr[i].y()) > 0);
    CHECK(c.du[i].x() == doctest::Approx(shear * c.dr[i].y()).epsilon(1e-10));
    CHECK(std::abs(c.du[i].y()) < 1e-12);
    const Vec<2> corrected_du = c.du[i];
    c.shift(ShiftingInput{}, 1e-3);
    MESSAGE("paper's du / exact: " << c.du[i].x() / (shear * c.dr[i].y()));
    if (sliding) CHECK(std::abs(c.du[i].x() - corrected_du.x()) > 0.01 * std::abs(corrected_du.x()));
  }
}

TEST_CASE("particle shifting: with speed shear a translating lattice is not shifted, a sheared one is") {
  // The displaced particle: with |u| as the speed (Skillen et al.) a uniform translation shifts it;
  // with the shear's speed dl |E| only the motion relative to its neighbours does, as in any frame.
  Cloud c(15, 15);
  const std::size_t i = c.at(7, 7, 15);
  c.x[i] += Vec<2>(0.15 * dl, 0.25 * dl);
  ShiftingInput shear;
  shear.shear_speed = true;
  c.shift(ShiftingInput{}, 1e-3);
  CHECK(c.dr[i].norm() > 0);
  c.shift(shear, 1e-3);
  CHECK(c.dr[i] == Vec<2>::Zero());
  // u = (2 + 40 y, 0): the paper's E_i of the particle is the shear's to within its neighbourhood's
  // irregularity, so the shift is -A dl (dl |E_i|) dt grad C with |E| = 40 / sqrt(2).
  for (std::size_t k = 0; k < c.x.size(); ++k) c.u[k] = Vec<2>(2.0 + 40.0 * c.x[k].y(), 0.0);
  c.shift(shear, 1e-3);
  const Vec<2> expected = -2.0 * dl * (dl * 40.0 / std::sqrt(2.0)) * 1e-3 * c.grad_c(i);
  CHECK(c.dr[i].norm() == doctest::Approx(expected.norm()).epsilon(0.1));
  CHECK(c.dr[i].dot(expected) > 0.99 * c.dr[i].norm() * expected.norm());
}
