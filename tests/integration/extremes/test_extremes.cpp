// The extremes suite: the solver driven to the ends of its parameters at reduced size, each case
// with its expected outcome, asserted:
//   stable:  exit 0; every figure of diagnostics.csv finite; no particle lost or outside the tank
//            (the tank is the domain); the density error (largest compression, the run's summary)
//            within guards.max_density_error; the mechanical energy KE + PE never above its start
//            by more than a tenth of the kinetic energy's peak (the flows are dissipative: a
//            scheme that makes energy fails this);
//   stopped: exit 3 with a message naming the cause (and its remedy where there is one), the
//            diagnostics written.
// Scenes: tests/data/scenes/tiny_collapse.json (a dry granular column, 144 particles) and
// tiny_tank.json (a water column, 100 particles), changed by --set; a few seconds each.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/csv_reader.hpp"
#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_csv;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;

namespace {

// Runs the driver on SCENE with the --set assignments, one thread.
struct Outcome {
  OutputTestFolder tmp{"extremes"};
  fs::path out = tmp / "out";
  DriverResult result;
  std::string log;
  Outcome(const std::string& scene, const std::vector<std::string>& sets) {
    std::vector<std::string> args{"run", test_scene(scene).string(), "-o", out.string(), "--threads", "1"};
    for (const auto& s : sets) args.insert(args.end(), {"--set", s});
    result = run_driver(args);
    if (fs::exists(out / "log.txt")) log = wcmps::testing::slurp(out / "log.txt");
  }
};

double number(const std::string& cell) { return std::stod(cell); }

// The figure after `key` in the run's summary line ("max density error 0.0138").
double summary_figure(const std::string& log, const std::string& key) {
  const auto at = log.rfind(key);
  REQUIRE(at != std::string::npos);
  return std::stod(log.substr(at + key.size()));
}

void check_stable(const Outcome& o) {
  CAPTURE(o.result.err);
  REQUIRE(o.result.exit_code == 0);
  const auto diag = read_csv(o.out / "diagnostics.csv");
  REQUIRE(diag.rows.size() >= 2);
  double e0 = 0, e_max = -1e300, ke_peak = 0;
  std::vector<std::size_t> counts;
  for (std::size_t c = 0; c < diag.header.size(); ++c)
    if (diag.header[c].rfind("count_", 0) == 0) counts.push_back(c);
  for (std::size_t r = 0; r < diag.rows.size(); ++r) {
    const auto& row = diag.rows[r];
    for (std::size_t c = 0; c < row.size(); ++c)
      if (diag.header[c] != "dt_limiter") CHECK(std::isfinite(number(row[c])));
    for (std::size_t c : counts) CHECK(row[c] == diag.rows[0][c]);  // no particle lost
    const double ke = number(row[diag.column("kinetic_energy")]), pe = number(row[diag.column("potential_energy")]);
    if (r == 0) e0 = ke + pe;
    e_max = std::max(e_max, ke + pe);
    ke_peak = std::max(ke_peak, ke);
  }
  CHECK(e_max <= e0 + 0.1 * ke_peak + 1e-12 * (std::abs(e0) + 1));
  CHECK(summary_figure(o.log, "max density error ") <= 0.1);
}

void check_stopped(const Outcome& o, const std::vector<std::string>& cause) {
  CAPTURE(o.result.err);
  CHECK(o.result.exit_code == 3);
  WCMPS_CHECK_CONTAINS(o.result.err, "wcmps: numerical failure: ");
  for (const auto& part : cause) WCMPS_CHECK_CONTAINS(o.result.err, part);
  CHECK(fs::is_regular_file(o.out / "diagnostics.csv"));
}

const std::string collapse = "tiny_collapse.json";
const std::string tank = "tiny_tank.json";

}  // namespace

TEST_CASE("extremes: the exponential regularisation's m at 0.01 and 1e4") {
  for (const char* m : {"0.01", "1e4"}) {
    CAPTURE(m);
    check_stable(Outcome(collapse, {std::string("phases[0].rheology.m=") + m}));
  }
}

TEST_CASE("extremes: the Herschel-Bulkley index beta at 0.05, 1 and 2") {
  check_stable(Outcome(collapse, {"phases[0].rheology.beta=0.05"}));
  check_stable(Outcome(collapse, {"phases[0].rheology.beta=1"}));
  check_stable(Outcome(collapse, {"phases[0].rheology.beta=2", "phases[0].rheology.eta_min=1e-3"}));
}

TEST_CASE("extremes: no yield stress (tau_y = 0), and cohesion only") {
  check_stable(Outcome(collapse, {"phases[0].rheology.friction_angle_deg=0"}));
  check_stable(Outcome(collapse, {"phases[0].rheology.friction_angle_deg=0", "phases[0].rheology.cohesion=200"}));
}

TEST_CASE("extremes: a viscosity cap of 1e8 Pa s") {
  check_stable(Outcome(collapse, {"phases[0].rheology.eta_max=1e8"}));
}

TEST_CASE("extremes: implicit viscosity at eta_max = 1e8 with a CG limit of 5 iterations stops naming the solve") {
  const Outcome o(collapse, {"phases[0].rheology.eta_max=1e8", "numerics.viscous_integration=implicit",
                             "numerics.implicit.max_iterations=5"});
  check_stopped(o, {"implicit viscous solve did not converge", "max_iterations = 5"});
}

TEST_CASE("extremes: a tall column, aspect ratio 8") { check_stable(Outcome(collapse, {"bodies[0].max=[0.02,0.16]"})); }

TEST_CASE("extremes: CFL 1.0") { check_stable(Outcome(collapse, {"time.cfl=1.0"})); }

TEST_CASE("extremes: a sound speed 100 times too low stops naming the limit and the sound speed to set") {
  check_stopped(Outcome(collapse, {"numerics.eos.sound_speed=0.12"}), {"raise numerics.eos.sound_speed"});
}

TEST_CASE("extremes: a scene of one particle") {
  check_stable(Outcome(collapse, {"bodies[0].max=[0.005,0.005]"}));
  check_stable(Outcome(tank, {"bodies[0].max=[0.01,0.01]"}));
}

TEST_CASE("extremes: bodies that overlap start no particle twice") {
  // Every body is sampled on the one lattice x_k = (k + 1/2) dl, so a second box over the first
  // would put a twin on every particle of the overlap; the generator keeps the first and counts
  // the others, and the run is the single column's.
  const Outcome o(tank, {R"(bodies=[{"phase":"water","shape":"box","min":[0,0],"max":[0.1,0.1]},)"
                         R"({"phase":"water","shape":"box","min":[0,0],"max":[0.05,0.05]}])"});
  check_stable(o);
  WCMPS_CHECK_CONTAINS(o.log, "25 lattice points belong to two bodies; the first body keeps them");
  const auto diag = read_csv(o.out / "diagnostics.csv");
  CHECK(diag.rows[0][diag.column("count_water")] == "100");
}

TEST_CASE("extremes: zero gravity (the sound speed given): nothing moves") {
  const Outcome o(tank, {"gravity=[0,0]", "numerics.eos.sound_speed=10"});
  check_stable(o);
  CHECK(summary_figure(o.log, "max Mach ") < 1e-6);
}

TEST_CASE("extremes: r_e at 2.1 and 4 spacings") {
  for (const char* re : {"2.1", "4"}) {
    CAPTURE(re);
    check_stable(Outcome(collapse, {std::string("numerics.re_over_spacing=") + re}));
    check_stable(Outcome(tank, {std::string("numerics.re_over_spacing=") + re}));
  }
}

TEST_CASE("extremes: the density ratios 2500:1 and 1:1 of two fluids") {
  for (const char* rho : {"0.4", "1000"}) {
    CAPTURE(rho);
    check_stable(Outcome(
        tank,
        {std::string(R"(phases=[{"name":"water","density":1000,"rheology":{"model":"newtonian","viscosity":0.001}},)"
                     R"({"name":"light","density":)") +
             rho + R"(,"rheology":{"model":"newtonian","viscosity":1e-5}}])",
         R"(bodies=[{"phase":"water","shape":"box","min":[0,0],"max":[0.1,0.1]},)"
         R"({"phase":"light","shape":"box","min":[0,0.1],"max":[0.1,0.15]}])"}));
  }
}

TEST_CASE("extremes: the viscous operators I, II and III at a large explicit viscosity") {
  // Operators I, II and III of the paper: target_viscosity, harmonic_mean, stress_divergence.
  for (const char* op : {"target_viscosity", "harmonic_mean", "stress_divergence"}) {
    CAPTURE(op);
    check_stable(Outcome(tank, {"phases[0].rheology.viscosity=50", "numerics.viscous_integration=explicit",
                                std::string("numerics.viscous_operator=") + op}));
  }
}

TEST_CASE("extremes: the corrected strain rate and viscous Laplacian, explicit at a large viscosity and implicit") {
  // Free surfaces, corners and a splashing tank: the corrections' fall-backs at work.
  const std::vector<std::string> corrected{"numerics.strain_rate=corrected", "numerics.viscous_laplacian=corrected"};
  check_stable(Outcome(collapse, corrected));
  std::vector<std::string> explicit_tank = corrected;
  explicit_tank.insert(explicit_tank.end(),
                       {"phases[0].rheology.viscosity=50", "numerics.viscous_integration=explicit"});
  check_stable(Outcome(tank, explicit_tank));
  std::vector<std::string> implicit_tank = corrected;
  implicit_tank.insert(implicit_tank.end(),
                       {"phases[0].rheology.viscosity=50", "numerics.viscous_integration=implicit"});
  check_stable(Outcome(tank, implicit_tank));
}

TEST_CASE("extremes: the corrected pressure gradient with particle shifting on the collapse and the tank") {
  // Not repulsive (mps::corrected_pressure_gradient): the shifting keeps the particles apart; the
  // free surfaces, corners and walls keep Eq. (p_grad).
  for (const std::string& scene : {collapse, tank})
    check_stable(Outcome(scene, {"numerics.pressure_gradient=corrected", R"(hooks=[{"model":"particle_shifting"}])"}));
}

TEST_CASE("extremes: particle shifting on the collapse and the tank: stable, every shift within its limit") {
  for (const std::string& scene : {collapse, tank}) {
    CAPTURE(scene);
    const Outcome o(scene, {R"(hooks=[{"model":"particle_shifting","max_shift":0.05}])"});
    check_stable(o);
    const auto diag = read_csv(o.out / "diagnostics.csv");
    double largest = 0;
    for (const auto& row : diag.rows) largest = std::max(largest, number(row[diag.column("shift_max_over_spacing")]));
    CHECK(largest > 0);      // it shifted
    CHECK(largest <= 0.05);  // never more than max_shift spacings in a step
  }
}
