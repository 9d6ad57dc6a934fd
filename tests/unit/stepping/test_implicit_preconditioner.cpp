// numerics.implicit.preconditioner through a scene: block Gauss-Seidel (implicit_block_sgs.cpp)
// and Jacobi solve the same systems of a real flow (D1 at d_p = 2 d_g, the gate lifting) to the
// same tolerance, so after 60 steps the velocities agree to within it, and block Gauss-Seidel
// needs far fewer iterations (measured: about half).
#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

TEST_CASE(
    "implicit preconditioner: block Gauss-Seidel and Jacobi reach the same D1 flow, the first in fewer iterations") {
  const ThreadCount one_thread(1);
  Builtins b;
  std::vector<std::vector<Vec<2>>> u;
  std::vector<Index> iterations;
  for (const char* pc : {"block_sgs", "jacobi"}) {
    auto sim = make_simulation<2>(
        with_overrides(config("dry_collapse_d1.json"),
                       {"particle_spacing=0.0023", std::string("numerics.implicit.preconditioner=") + pc}),
        b, "dry_collapse_d1.json");
    Index total = 0;
    for (int k = 0; k < 60; ++k) {
      sim->step(1.0);
      REQUIRE(sim->last_solve().converged);
      CHECK(sim->last_solve().relative_residual <= 1e-8);  // the true residual, whichever preconditioner
      total += sim->last_solve().iterations;
    }
    iterations.push_back(total);
    u.push_back(phase_state<2>(*sim).u);
  }
  MESSAGE("CG iterations over 60 steps: block_sgs " << iterations[0] << ", jacobi " << iterations[1]);
  CHECK(iterations[0] < 0.75 * static_cast<double>(iterations[1]));
  Real diff = 0, umax = 0;
  for (std::size_t i = 0; i < u[0].size(); ++i) {
    diff = std::max(diff, (u[0][i] - u[1][i]).norm());
    umax = std::max(umax, u[1][i].norm());
  }
  REQUIRE(umax > 0);
  CHECK(diff / umax < 1e-5);  // two solves to 1e-8 of ||rhs|| per step, 60 steps from the same start
}
