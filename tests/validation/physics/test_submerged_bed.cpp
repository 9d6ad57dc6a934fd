// A granular bed at rest under water (configs/submerged_bed.json; docs/reference_data.md section 2): once
// settled, the effective pressure of both submerged models is p' = phi_g (rho_g - rho_f) g (h_bed - y)
// within 5 % RMS (the tolerance), normalised by its value at the bed's foot; and how the
// hydrostatic pore pressure of submerged_dynamic departs from it.
#include "validation/physics/submerged_bed_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

struct BedError {
  Real rms = 0;              // RMS of p' - exact over the granular particles, / exact at the foot
  Real max_speed = 0;        // of the granular particles at the end [m/s]
  Real rho_b_over_drho = 0;  // rho_b / (phi0 (rho_g - rho_f)) of the beads
};

BedError settle(const std::vector<std::string>& overrides) {
  const SettledBed bed = settle_bed(overrides);
  const ParticleSet<2>& ps = bed.sim->particles();
  const PhaseInfo& beads = bed.sim->context().phases.at(1);
  const Real g = 9.81, drho = bed.drho, h_bed = bed.h_bed;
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
  return {std::sqrt(sq / static_cast<Real>(n)) / (drho * g * h_bed), max_speed, beads.density / drho};
}

}  // namespace

TEST_CASE("physics: submerged bed at rest, effective pressure of submerged_dynamic and submerged_static") {
  BedError paper;  // submerged_dynamic with the paper's Eq. (ep)
  for (const std::string model : {"submerged_dynamic", "submerged_static"}) {
    CAPTURE(model);
    const BedError e = settle({"effective_pressure.model=" + model});
    MESSAGE(model << ": RMS error of p' " << 100 * e.rms << " % of its foot value; grains' max speed " << e.max_speed
                  << " m/s");
    CHECK(e.max_speed < 0.01);  // at rest
    CHECK(e.rms < 0.05);
    if (model == "submerged_dynamic") paper = e;
  }

  // submerged_dynamic with pore_pressure = hydrostatic. The two ways of removing the pore pressure
  // map an error dp of the total (EOS) pressure differently: the paper's bulk ratio gives
  // dp Delta rho / rho_b, the hydrostatic form dp itself. Relative to the foot value
  // Delta rho g h_bed, the hydrostatic form's error is the bulk ratio's times rho_b / Delta rho
  // (2.08 for these beads). On this bed (dl = 5 mm) the total pressure of the bottom row is about
  // 200 Pa (7 %) below the overburden, so the hydrostatic form does NOT meet the 5 % above
  // (docs/validation.md section 2 gives the figure). What is checked: the bed is at rest, and the
  // hydrostatic form's error is the bulk ratio's amplified by rho_b / Delta rho within 15 % (the
  // beds settle under slightly different yield stresses): it adds no error of its own.
  const BedError hyd =
      settle({"effective_pressure.model=submerged_dynamic", "effective_pressure.pore_pressure=hydrostatic"});
  MESSAGE("submerged_dynamic, hydrostatic pore pressure: RMS error of p' " << 100 * hyd.rms
                                                                           << " % of its foot value; "
                                                                              "grains' max speed "
                                                                           << hyd.max_speed << " m/s");
  CHECK(hyd.rho_b_over_drho == doctest::Approx(1930.0 / 930.0));
  CHECK(hyd.max_speed < 0.01);
  CHECK(hyd.rms / paper.rms > 0.85 * hyd.rho_b_over_drho);
  CHECK(hyd.rms / paper.rms < 1.15 * hyd.rho_b_over_drho);
}
