// The acceptance test: the shipped hydrostatic column (configs/hydrostatic.json: water,
// H = 0.2 m, 0.1 m wide, dl = 5 mm, 20 x 40 = 800 particles, r_e = 3.1 dl, c0 = 10 sqrt(2 g H)
// = 19.8 m/s, artificial viscosity alpha_av = 0.1) settles to p = rho g (H - y).
//
// The column starts on the lattice with p = 0 and gravity switched on at t = 0: it rings with
// the acoustic period 4 H / c0 = 0.04 s. The paper's scheme alone (alpha_av = 0) does not damp
// that ringing (known, documented); alpha_av = 0.1 does. Measured on this scene (samples every
// 5 ms): the pressure RMS error falls below 5 % for good at t = 0.56 s; from 0.6 s on it stays
// within 0.6 % .. 3.4 %, and the kinetic energy has reached its floor (~7e-5 J/m, residual
// particle jitter of ~3 mm/s); from 0.7 s to 1 s it stays within 0.6 % .. 2.6 % (2.0 % at 1 s).
// We therefore run to t = 0.7 s (the settled state, at 70 % of the cost of 1 s) and require the
// acceptance bounds at every 5 ms sample of the last 0.1 s (21 samples, 2.5 acoustic periods): a
// column that is still ringing, or drifting, fails at some sample even if the last one is lucky.
//
// Measures (docs/reference_data.md section 2), over the particles below the top two initial layers (the
// free surface is p = 0 by the clamp and has a truncated neighbourhood, n < n0, by construction):
//   RMS error: sqrt(mean (p_i - rho g (H - y_i))^2) / (rho g H) < 5 %,
//   density:   max |n_i / n0 - 1| < 1 %,
// with H = 0.2 m the initial column height (the free surface of the initial lattice: the top
// particle row sits at H - dl/2) and y_i the particle's current height.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "support/physics_support.hpp"

using namespace wcmps;
using namespace wcmps::physics_test;

namespace {

struct HydroMeasure {
  Real rms = 0;     // normalised by rho g H
  Real max_dn = 0;  // max |n/n0 - 1|
  Real bias = 0;    // mean (p - p_ref) / (rho g H)
};

HydroMeasure measure(const Simulation<2>& sim, const std::vector<bool>& counted, Real rho, Real g, Real H) {
  const PhaseState<2> s = phase_state(sim);
  HydroMeasure m;
  Real se = 0, sb = 0;
  int count = 0;
  for (std::size_t k = 0; k < s.id.size(); ++k) {
    if (!counted[k]) continue;
    const Real e = (s.p[k] - rho * g * (H - s.x[k][1])) / (rho * g * H);
    se += e * e;
    sb += e;
    ++count;
    m.max_dn = std::max(m.max_dn, std::abs(s.n[k] / sim.context().n0 - 1));
  }
  m.rms = std::sqrt(se / count);
  m.bias = sb / count;
  return m;
}

}  // namespace

TEST_CASE("physics: hydrostatic column settles to rho g (H - y) within 5 % RMS and 1 % density") {
  const ThreadCount one_thread(1);  // see physics_support.hpp: results are thread-independent, 1 thread is robust
  const Builtins b;
  const Json raw = config("hydrostatic.json");
  auto sim = make_simulation<2>(raw, b, "hydrostatic.json");
  const Real rho = sim->scene().phases.at(0).density;
  const Real g = sim->context().gravity.norm();
  const Real dl = sim->scene().spacing;
  // H: the initial column height, from the body of the scene (0.2 m).
  const auto& body = sim->scene().bodies.at(0);
  const Real H = body.max.at(1) - body.min.at(1);
  REQUIRE(H == doctest::Approx(0.2));
  REQUIRE(sim->hook_names() == std::vector<std::string>{"artificial_viscosity"});  // the shipped damping (see above)

  // The particles counted: all but the top two initial rows (selected by id, so a particle keeps
  // its status as it moves).
  const PhaseState<2> s0 = phase_state(*sim);
  std::vector<bool> counted(s0.id.size());
  std::size_t n_counted = 0;
  for (std::size_t k = 0; k < s0.id.size(); ++k) {
    counted[k] = s0.x[k][1] < H - 2 * dl;
    n_counted += counted[k];
  }
  REQUIRE(s0.id.size() == 800);
  REQUIRE(n_counted == 760);  // 38 of 40 rows

  const Real t_end = 0.7, window = 0.1, sample = 0.005;
  const Stopwatch sw;
  Real next = t_end - window;
  Real worst_rms = 0, worst_dn = 0, worst_rms_t = 0, mean_bias = 0, mean_rms = 0;
  int samples = 0;
  HydroMeasure last;
  while (sim->time() < t_end) {
    sim->step(t_end - sim->time());
    if (sim->time() >= next - 1e-12) {
      last = measure(*sim, counted, rho, g, H);
      if (last.rms > worst_rms) worst_rms = last.rms, worst_rms_t = sim->time();
      worst_dn = std::max(worst_dn, last.max_dn);
      mean_bias += last.bias;
      mean_rms += last.rms;
      ++samples;
      CAPTURE(sim->time());
      CHECK(last.rms < 0.05);
      CHECK(last.max_dn < 0.01);
      next += sample;
    }
  }
  CHECK(samples >= 20);
  mean_bias /= samples;
  mean_rms /= samples;
  CHECK_FALSE(sim->check_guards().has_value());
  const Diagnostics d = sim->diagnostics();
  CHECK(d.count_per_phase.at(0) == 800);
  MESSAGE("hydrostatic column at t = " << sim->time() << " s (" << sim->steps() << " steps, " << sw.seconds()
                                       << " s wall): pressure RMS error " << last.rms << " (bias " << last.bias
                                       << "), max |n/n0 - 1| " << last.max_dn << "; over t in [0.6, 0.7] s: worst RMS "
                                       << worst_rms << " at t = " << worst_rms_t << " s, mean RMS " << mean_rms
                                       << ", mean bias " << mean_bias << ", worst density error " << worst_dn
                                       << "; max speed now " << d.max_speed << " m/s, max Mach " << sim->max_mach());
}
