// A granular bed at rest under water (configs/submerged_bed.json; VALIDATION.md section 2): once
// settled, the effective pressure of both submerged models is p' = phi_g (rho_g - rho_f) g (h_bed - y)
// within 5 % RMS (the tolerance), normalised by its value at the bed's foot.
#include "unit/physics/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

struct BedError {
  Real rms = 0;        // RMS of p' - exact over the granular particles, / exact at the foot
  Real max_speed = 0;  // of the granular particles at the end [m/s]
};

BedError settle(const std::string& model) {
  const ThreadCount one_thread(1);  // see physics_support.hpp
  Builtins b;
  auto sim = make_simulation<2>(with_overrides(config("submerged_bed.json"), {"effective_pressure.model=" + model}), b,
                                "submerged_bed.json");
  run_to_end(*sim, [](const Simulation<2>&) {});
  const ParticleSet<2>& ps = sim->particles();
  const PhaseInfo& beads = sim->context().phases.at(1);
  REQUIRE(beads.granular());
  const Real g = 9.81, drho = beads.phi0 * (beads.grain_density - beads.pore_fluid_density);
  // The bed's surface: its top row of particles plus half a spacing (the interface).
  Real top = 0;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i) && ps.phase()[i] == 1) top = std::max(top, ps.position()[i][1]);
  const Real h_bed = top + 0.5 * sim->scene().spacing;
  const auto& p_eff = ps.field<Real>("effective_pressure");
  Real sq = 0, max_speed = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.is_wall(i) || ps.phase()[i] != 1) continue;
    const Real exact = drho * g * (h_bed - ps.position()[i][1]);
    sq += std::pow(p_eff[i] - exact, 2);
    max_speed = std::max(max_speed, ps.velocity()[i].norm());
    ++n;
  }
  return {std::sqrt(sq / static_cast<Real>(n)) / (drho * g * h_bed), max_speed};
}

}  // namespace

TEST_CASE("physics: submerged bed at rest, effective pressure of submerged_dynamic and submerged_static") {
  for (const std::string model : {"submerged_dynamic", "submerged_static"}) {
    CAPTURE(model);
    const BedError e = settle(model);
    MESSAGE(model << ": RMS error of p' " << 100 * e.rms << " % of its foot value; grains' max speed " << e.max_speed << " m/s");
    CHECK(e.max_speed < 0.01);  // at rest
    CHECK(e.rms < 0.05);
  }
}
