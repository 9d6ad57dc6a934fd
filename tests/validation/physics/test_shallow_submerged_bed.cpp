// A shallow granular bed at rest under water, another geometry than configs/submerged_bed.json:
// 3 cm of glass beads under 3 cm of water in a 5 cm wide tank at dl = 2.5 mm (12 rows of beads),
// the beads and the water of the shipped bed. Once settled the effective pressure is
// p' = phi_g (rho_g - rho_f) g (h_bed - y), h_bed the top of the material (the top row's centre
// plus dl/2). The criterion: p' within 5 % pointwise over the bed's lower three quarters
// (depth >= h_bed / 4). submerged_static (depth from the material's top) meets it; the paper's
// depth from the top particle's centre is low by phi_g (rho_g - rho_f) g dl / 2 everywhere, which
// the unit tests check exactly on a lattice. submerged_dynamic takes the EOS pressure, whose
// particle-to-particle scatter at rest and deficit at the floor are larger than 5 % on so shallow
// a bed (docs/validation.md, "Beyond the paper's parameters", gives the figures): it is checked to
// settle and its error is reported, not held to 5 %.
#include "validation/physics/submerged_bed_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

struct ShallowBed {
  Real max_error = 0;  // max |p' - exact| / exact over depth >= h_bed / 4
  Real rms_error = 0;  // RMS of the same
  Real max_speed = 0;  // of the beads at the end [m/s]
  std::size_t points = 0;
};

ShallowBed settle(const std::vector<std::string>& model) {
  std::vector<std::string> sets{"particle_spacing=0.0025",  "domain.max=[0.05,0.1]",     "bodies[0].max=[0.05,0.03]",
                                "bodies[1].min=[0.0,0.03]", "bodies[1].max=[0.05,0.06]", "boundaries[0].max=[0.05,0.1]",
                                "output.formats=[]"};
  sets.insert(sets.end(), model.begin(), model.end());
  const SettledBed bed = settle_bed(sets);
  const ParticleSet<2>& ps = bed.sim->particles();
  const Real g = 9.81, drho = bed.drho, h_bed = bed.h_bed;
  const auto& p_eff = ps.field<Real>("effective_pressure");
  ShallowBed r;
  Real sq = 0;
  for (std::size_t i = 0; i < ps.size(); ++i) {
    if (ps.is_wall(i) || ps.phase()[i] != 1) continue;
    r.max_speed = std::max(r.max_speed, ps.velocity()[i].norm());
    const Real depth = h_bed - ps.position()[i][1];
    if (depth < 0.25 * h_bed) continue;
    const Real e = (p_eff[i] - drho * g * depth) / (drho * g * depth);
    r.max_error = std::max(r.max_error, std::abs(e));
    sq += e * e;
    ++r.points;
  }
  r.rms_error = std::sqrt(sq / static_cast<Real>(std::max<std::size_t>(r.points, 1)));
  return r;
}

}  // namespace

TEST_CASE("physics: a shallow submerged bed at rest, p' pointwise over its lower three quarters") {
  const ShallowBed s = settle({"effective_pressure.model=submerged_static"});
  MESSAGE("submerged_static: max |error| " << 100 * s.max_error << " %, RMS " << 100 * s.rms_error << " % over "
                                           << s.points << " particles; beads' max speed " << s.max_speed << " m/s");
  CHECK(s.points >= 9 * 20);  // 9 of the 12 rows, 20 columns
  CHECK(s.max_speed < 0.01);  // at rest
  CHECK(s.max_error < 0.05);  // the tolerance

  for (const char* form : {"bulk_ratio", "hydrostatic"}) {
    CAPTURE(form);
    const ShallowBed d =
        settle({"effective_pressure.model=submerged_dynamic", std::string("effective_pressure.pore_pressure=") + form});
    MESSAGE("submerged_dynamic (" << form << "): max |error| " << 100 * d.max_error << " %, RMS " << 100 * d.rms_error
                                  << " %; beads' max speed " << d.max_speed << " m/s");
    CHECK(d.max_speed < 0.01);
  }
}
