// The Coulomb limit of a ghost wall: the core's scaled wall coupling in both forms of operator II
// (stepping/viscous_term.hpp, WallCouplingScale), and the wall plugin's Coulomb law and hook that
// set the scale (plugins/boundary/wall/coulomb_friction.hpp and .cpp).
// Closed form: in a uniform shear u = gamma y above a floor at y = 0, continued linearly into the
// floor's ghosts (u_g = gamma y_g), every ghost pair has |du_t| = gamma delta, so the measured wall
// stress is tau_w,i = eta gamma for every particle within r_e of the floor. The ghost part of the
// viscous force of particle i must then be scaled by s_i = min(1, mu_w p'_i / (eta gamma)), and
// nothing else may change; a particle that is not granular keeps its full ghost part.
#include "plugins/boundary/wall/coulomb_friction.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/particles/field_names.hpp"
#include "wcmps/plugin/loader.hpp"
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
  std::vector<std::int32_t> phase;  // 0: grains, 1: a fluid (every third column)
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
      const bool fluid = !ghost && i % 3 == 2;
      s.phase.push_back(ghost ? 0 : (fluid ? 1 : 0));
      // p' = 10 Pa in the first row (mu_w p' = 5 Pa, under eta gamma: limited) and 30 Pa in the
      // second (15 Pa: not limited).
      s.p_eff.push_back(ghost ? 0.0 : 200.0 * x[1] / (10 * dl));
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

// s_i of the closed form; -1 (unscaled) for the fluid columns.
Real expected_scale(const ShearLayer& s, std::size_t i) {
  if (s.phase[i] == 1) return -1;
  return std::min<Real>(1, mu_w * s.p_eff[i] / (eta * gamma_));
}

struct Setting {
  mps::Kernel kernel{mps::KernelType::spiky, 2.1 * dl};
  mps::LatticeConstants lc = mps::lattice_constants<2>(kernel, dl);
  mps::CellGrid<2> grid{Vec<2>(0, -0.04), Vec<2>(0.3, 0.1), kernel.re};
};

}  // namespace

TEST_CASE("wall coupling: operator II scales the ghost part by s_i where a wall law set it, explicit and implicit") {
  const ShearLayer s = shear_layer();
  Setting z;
  z.grid.build(s.x);
  const std::size_t n = s.x.size();
  std::vector<Real> scale(n);
  for (std::size_t i = 0; i < n; ++i) scale[i] = s.wall[i] ? -1 : expected_scale(s, i);
  const WallCouplingScale coupling{scale, s.wall};
  const ViscousInput<2> plain{z.grid, s.x, s.u, s.eta, s.wall, z.kernel, z.lc.n0, z.lc.lambda};
  ViscousInput<2> scaled = plain;
  scaled.wall_scale = &coupling;
  const Real k = 4.0 * 2 / (z.lc.lambda * z.lc.n0);

  std::vector<Vec<2>> f_plain(n), f_scaled(n);
  std::vector<Mat<2>> scratch(n);
  viscous_term<2>(ViscousOperator::harmonic_mean, plain, f_plain, scratch);
  viscous_term<2>(ViscousOperator::harmonic_mean, scaled, f_scaled, scratch);
  CHECK_THROWS_AS(viscous_term<2>(ViscousOperator::stress_divergence, scaled, f_scaled, scratch),
                  std::invalid_argument);

  ImplicitViscousOperator<2> a_plain, a_scaled;
  const Real dt = 1e-3;
  a_plain.assemble(plain, s.rho, dt);
  a_scaled.assemble(scaled, s.rho, dt);
  std::vector<Vec<2>> b(n, Vec<2>::Zero());
  const Eigen::VectorXd rhs_plain = a_plain.right_hand_side(b, 0), rhs_scaled = a_scaled.right_hand_side(b, 0);

  int limited = 0, free = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.wall[i]) continue;
    const Vec<2> g = ghost_part(s, i, z.kernel, k);
    const Real sc = scale[i] < 0 ? 1 : scale[i];
    if (g.norm() == 0) continue;  // beyond r_e of the floor
    (sc < 1 ? limited : free) += 1;
    CAPTURE(i);
    CAPTURE(sc);
    // Explicit: only the ghost part changes, by the factor s_i.
    const Vec<2> expected = f_plain[i] - g + sc * g;
    CHECK((f_scaled[i] - expected).norm() <= 1e-9 * f_plain[i].norm() + 1e-9 * g.norm());
    // Implicit: the ghost couplings in the diagonal and the ghost velocities on the right-hand
    // side are scaled by s_i; the phase-phase entries are unchanged.
    const auto r = static_cast<std::size_t>(a_plain.row_of(i));
    Real ghost_c = 0, ghost_flux = 0;
    for (std::size_t q = 0; q < n; ++q) {
      const Real dist = (s.x[q] - s.x[i]).norm();
      if (s.wall[q] && dist < z.kernel.re)
        ghost_c += k * (eta / 2) * z.kernel(dist), ghost_flux += k * (eta / 2) * z.kernel(dist) * s.u[q][0];
    }
    CHECK(a_scaled.entry(r, r) == doctest::Approx(a_plain.entry(r, r) - (1 - sc) * ghost_c).epsilon(1e-12));
    CHECK(rhs_scaled[static_cast<Eigen::Index>(r)] ==
          doctest::Approx(rhs_plain[static_cast<Eigen::Index>(r)] - (1 - sc) * ghost_flux).epsilon(1e-12));
    if (r + 1 < a_plain.rows()) CHECK(a_scaled.entry(r, r + 1) == a_plain.entry(r, r + 1));
  }
  // Both cases occur: rows under the limit and rows above it (and the fluid columns).
  CHECK(limited == 20);
  CHECK(free == 40);
}

TEST_CASE("wall friction: the Coulomb hook of the wall plugin sets s_i = min(1, mu_w p' / tau_w) on a uniform shear") {
  // The real hook, loaded from the wall plugin, on the shear layer above: tau_w = eta gamma.
  Registry registry;
  PluginLoader loader(registry);
  loader.load_file(testing::builtin_plugin("wall"));
  const ShearLayer s = shear_layer();
  Setting z;
  SceneContext<2> scene;
  scene.spacing = dl;
  scene.re = z.kernel.re;
  scene.n0 = z.lc.n0;
  scene.lambda = z.lc.lambda;
  scene.phases = {{"grains", PhaseKind::granular, 1000, 0, 0, 0}, {"oil", PhaseKind::fluid, 1000, 0, 0, 0}};
  ParticleSet<2> ps;
  const std::size_t n = s.x.size();
  ps.resize(n);
  std::vector<std::uint8_t> is_phase(n);
  for (std::size_t i = 0; i < n; ++i) {
    ps.position()[i] = s.x[i];
    ps.velocity()[i] = s.u[i];
    ps.kind()[i] = static_cast<std::uint8_t>(s.wall[i] ? ParticleKind::wall : ParticleKind::phase);
    ps.phase()[i] = s.phase[i];
    is_phase[i] = s.wall[i] ? 0 : 1;
  }
  std::copy(s.normal.begin(), s.normal.end(), ps.add(fields::wall_normal<2>).span().begin());
  std::copy(s.eta.begin(), s.eta.end(), ps.add(fields::viscosity).span().begin());
  std::copy(s.p_eff.begin(), s.p_eff.end(), ps.add(fields::effective_pressure).span().begin());
  std::copy(s.mu.begin(), s.mu.end(), ps.add(FieldName<Real>("wall_friction")).span().begin());
  const auto scale = ps.add(fields::wall_coupling_scale);
  const auto scaled = ps.add(fields::wall_coupling_scaled);

  const ModelEntry& e = registry.find(ModelKind::step_hook, "coulomb_wall_friction");
  const auto hook =
      e.create<ModelKind::step_hook, 2>(e.parameters.validate(Json::object(), "boundaries[0]", "test"), scene);
  CHECK(hook->points() == std::vector<HookPoint>{HookPoint::after_viscosity});
  ModelSetup<2> setup(scene, 10.0, ps, "boundaries[0]");  // operator II by default
  hook->setup(setup);
  for (std::size_t i = 0; i < n; ++i) CHECK(scaled[i] == s.wall[i]);  // every ghost of the floor has mu_w

  z.grid.build(ps.position());
  const StepContext<2> ctx{scene, ps, z.grid, z.kernel, 0.0, 0.0, is_phase};
  hook->run(HookPoint::after_viscosity, ctx, HookState<2>{});
  int checked = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (s.wall[i]) continue;
    CAPTURE(i);
    if (s.phase[i] == 1) {
      CHECK(scale[i] < 0);  // not granular: unscaled
      continue;
    }
    if (s.x[i][1] > z.kernel.re) continue;  // no ghost within r_e: the scale is never applied
    CHECK(scale[i] == doctest::Approx(expected_scale(s, i)).epsilon(1e-12));
    ++checked;
  }
  CHECK(checked == 40);  // two rows of 20 granular particles

  // Another viscous operator is refused at set-up, naming the wall's friction.
  scene.viscous_operator = ViscousOperator::stress_divergence;
  ModelSetup<2> op(scene, 10.0, ps, "boundaries[0]");
  CHECK_THROWS_WITH_AS(hook->setup(op), doctest::Contains("boundaries[0].friction"), InputError);
}

TEST_CASE("wall friction: a ghost with no tangential jump carries no traction and is never scaled") {
  wall::CoulombSums s;
  // Same tangential velocity as the particle, only a normal jump: traction 0, scale 1.
  wall::add_coulomb_pair<2>(s, 5.0, 0.5, 1.0, Vec<2>(0, -0.01), Vec<2>(1.0, 0.2), Vec<2>(1.0, 0.0), Vec<2>(0, 1), 0.3);
  CHECK(s.traction == doctest::Approx(0.0));
  CHECK(s.limit == doctest::Approx(1.0 * 0.5 * 0.01 * 0.3));
  CHECK(wall::coulomb_scale(s, 10.0) == 1.0);
  // With a tangential jump of 2 m/s: traction 5 * 2 = 10 against the cap 10 * 0.0015 = 0.015.
  wall::add_coulomb_pair<2>(s, 5.0, 0.5, 1.0, Vec<2>(0, -0.01), Vec<2>(1.0, 0.0), Vec<2>(-1.0, 0.0), Vec<2>(0, 1), 0.3);
  CHECK(wall::coulomb_scale(s, 10.0) == doctest::Approx(10.0 * 2 * 0.0015 / 10.0));
  CHECK(wall::coulomb_scale(s, 0.0) == 0.0);  // no normal stress: no friction
}
