// The ghosts' pressure and velocity from the flow (models/ghost_extrapolation): the hydrostatic
// extrapolation of a fluid at rest is exact, a ghost with no phase neighbour gets p = 0 and the
// wall's velocity, and the skip of ghosts far from the flow (StepContext::cells_near_flow) changes no
// ghost's value by a single bit.
#include <doctest/doctest.h>

#include <cstring>
#include <vector>

#include "wcmps/models/ghost_extrapolation.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/particles/particle_set.hpp"

using namespace wcmps;

TEST_CASE("ghost extrapolation: hydrostatic at rest, and the far-ghost skip is bit for bit the full walk") {
  const Real dl = 0.01, re = 3.1 * dl, rho = 1000, g = 9.81;
  // A water block 0.1 x 0.1 x 0.1 at rest on a floor of 4 layers of ghosts 0.3 x 0.3 (most far from it).
  std::vector<Vec<3>> phase, ghost;
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      for (int k = 0; k < 10; ++k) phase.emplace_back((i + 0.5) * dl, (j + 0.5) * dl, (k + 0.5) * dl);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      for (int k = 1; k <= 4; ++k) ghost.emplace_back((i + 0.5) * dl, (j + 0.5) * dl, -(k - 0.5) * dl);
  ParticleSet<3> ps;
  ps.resize(phase.size() + ghost.size());
  std::vector<std::uint8_t> is_phase(ps.size(), 0);
  std::vector<Index> ghosts;
  std::vector<Vec<3>> normal(ps.size(), Vec<3>::Zero());
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const bool p = i < phase.size();
    ps.position()[i] = p ? phase[i] : ghost[i - phase.size()];
    ps.kind()[i] = static_cast<std::uint8_t>(p ? ParticleKind::phase : ParticleKind::wall);
    ps.density()[i] = rho;
    ps.velocity()[i] = Vec<3>::Zero();
    ps.pressure()[i] = p ? rho * g * (0.1 - ps.position()[i][2]) : -1;  // hydrostatic below the surface
    is_phase[i] = p;
    if (!p) ghosts.push_back(static_cast<Index>(i)), normal[i] = Vec<3>::UnitZ();
  }
  mps::CellGrid<3> grid(Vec<3>(-0.05, -0.05, -0.05), Vec<3>(0.35, 0.35, 0.2), re);
  grid.build(ps.position());
  SceneContext<3> scene;
  scene.spacing = dl;
  scene.re = re;
  scene.gravity = Vec<3>(0, 0, -g);
  const mps::Kernel kernel{mps::KernelType::spiky, re};
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(grid.num_cells()), 0);
  for (std::size_t i = 0; i < phase.size(); ++i)
    cells[static_cast<std::size_t>(grid.cell_of(static_cast<Index>(i)))] = 1;
  std::vector<std::uint8_t> near, scratch;
  grid.dilate(cells, near, scratch);

  auto run = [&](bool skip) {
    std::vector<Vec<3>> x(ps.position().begin(), ps.position().end()), u(ps.size(), Vec<3>::Constant(7));
    std::vector<Real> p(ps.size(), 7);
    StepContext<3> ctx{scene, ps, grid, kernel, 0.0, 1e-4, is_phase};
    if (skip) ctx.cells_near_flow = near;
    extrapolate_ghosts<3>(ctx, GhostAccess<3>{ghosts, x, u, p, normal}, WallSlip::no_slip, Vec<3>::Zero(), true);
    return std::pair{p, u};
  };
  const auto [p_full, u_full] = run(false);
  const auto [p_skip, u_skip] = run(true);
  std::size_t far = 0;
  for (const Index gi : ghosts) {
    const auto i = static_cast<std::size_t>(gi);
    CHECK(std::memcmp(&p_full[i], &p_skip[i], sizeof(Real)) == 0);
    CHECK(std::memcmp(u_full[i].data(), u_skip[i].data(), sizeof(Vec<3>)) == 0);
    const Vec<3>& x = ps.position()[i];
    if (x[0] > 0.1 + re || x[1] > 0.1 + re) {  // no water within r_e
      ++far;
      CHECK(p_skip[i] == 0);
      CHECK(u_skip[i].isZero(0));
    } else if (x[0] < 0.1 && x[1] < 0.1 && x[2] > dl / 2 - re) {  // under the block, water within r_e
      // Every neighbour's p_j + rho g (z_j - z_g) is rho g (0.1 - z_g): the hydrostatic pressure
      // continued below the floor, exact up to round-off whatever the weights.
      CHECK(p_skip[i] == doctest::Approx(rho * g * (0.1 - x[2])).epsilon(1e-12));
    }
  }
  CHECK(far > ghosts.size() / 2);  // the skip had work to save
}
