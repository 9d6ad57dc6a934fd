// numerics.implicit.picard_iterations: extra implicit solves with the viscosity re-evaluated from
// the predicted velocity. For a Newtonian fluid the viscosity does not depend on the velocity, so
// they change nothing beyond the solver tolerance; for a Bingham plastic they do.
#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

// Largest |u_picard - u_lagged| / u_max after `steps` steps of the coarse Bingham Poiseuille.
Real picard_change(const std::vector<std::string>& sets, Index steps) {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  std::vector<std::vector<Vec<2>>> u;
  for (const char* picard : {"0", "1"}) {
    std::vector<std::string> s = sets;
    s.push_back(std::string("numerics.implicit.picard_iterations=") + picard);
    s.push_back("particle_spacing=0.025");
    auto sim = make_simulation<2>(with_overrides(config("poiseuille_bingham.json"), s), b, "picard.json");
    for (Index k = 0; k < steps; ++k) {
      sim->step(1.0);
      REQUIRE(sim->last_solve().converged);
    }
    u.push_back(phase_state<2>(*sim).u);
  }
  Real diff = 0, umax = 0;
  for (std::size_t i = 0; i < u[0].size(); ++i) {
    diff = std::max(diff, (u[1][i] - u[0][i]).norm());
    umax = std::max(umax, u[0][i].norm());
  }
  return diff / umax;
}

}  // namespace

TEST_CASE("implicit viscosity: Picard solves change a Bingham result and leave a Newtonian one") {
  // Start-up from the Newtonian profile: the viscosity field changes fastest in the first steps.
  const Real bingham = picard_change({}, 20);
  const Real newtonian = picard_change({"phases[0].rheology.cohesion=0"}, 20);
  MESSAGE("relative change by one Picard solve: Bingham " << bingham << ", Newtonian (tau_y = 0) " << newtonian);
  // Newtonian: only the CG tolerance (1e-8 relative residual) separates the two.
  CHECK(newtonian < 1e-6);
  // Bingham: the re-evaluated viscosity moves the solution by far more than the tolerance allows
  // (measured 2.4e-4; 1e-6 is the Newtonian bound above).
  CHECK(bingham > 1e-5);
}
