#pragma once
// A granular bed of configs/submerged_bed.json (with overrides) run to its end on one thread: the
// beads' buoyant weight per unit volume phi0 (rho_g - rho_f) and the top of the material h_bed
// (the top row's centre plus dl/2), against which p' = phi_g (rho_g - rho_f) g (h_bed - y).
#include "support/physics_support.hpp"

#include <memory>
#include <string>
#include <vector>

namespace wcmps::physics_test {

struct SettledBed {
  std::unique_ptr<Simulation<2>> sim;
  Real drho = 0;   // phi0 (rho_g - rho_f) of the beads (phase 1)
  Real h_bed = 0;  // [m]
};

inline SettledBed settle_bed(const std::vector<std::string>& overrides) {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  SettledBed bed;
  bed.sim = make_simulation<2>(with_overrides(config("submerged_bed.json"), overrides), b, "submerged_bed.json");
  run_to_end(*bed.sim, [](const Simulation<2>&) {});
  const ParticleSet<2>& ps = bed.sim->particles();
  const PhaseInfo& beads = bed.sim->context().phases.at(1);
  REQUIRE(beads.granular());
  bed.drho = beads.phi0 * (beads.grain_density - beads.pore_fluid_density);
  Real top = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i) && ps.phase()[i] == 1) top = std::max(top, ps.position()[i][1]);
  bed.h_bed = top + 0.5 * bed.sim->scene().spacing;
  return bed;
}

}  // namespace wcmps::physics_test
