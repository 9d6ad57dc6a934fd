// The viscoplastic Poiseuille family at reduced size (docs/validation.md section 8, "The viscoplastic
// Poiseuille family"; scripts/poiseuille_family.py gives the full-size table): three of its cases,
// started at the analytic steady profile (velocity_profile {shape: reference}) at d_p = 0.05
// (20 particles across) and run to t = 5, with the corrected strain rate and the corrected viscous
// Laplacian. Checked at every output: RMSE(u/u0) <= 0.01 (the issue's band, not loosened), the
// largest density error |n*/n0 - 1| <= 0.02 and the profile symmetric to 0.005 u0. And case 2 with
// the paper's operators leaves the band (full size 0.0186 at t = 10): the corrections are what
// bring it in.
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

struct Case {
  int number;  // in scripts/poiseuille_family.py
  double tau_y, eta_0, beta, force;
  std::string bound;  // the law's eta_min or eta_max, as the family sets it
};

struct Figures {
  double max_rmse = 0, max_density_error = 0, asymmetry = 0;
};

Figures run_case(const Case& c, bool corrected) {
  Registry registry;
  PluginLoader loader(registry);
  const std::string op = corrected ? "corrected" : "paper";
  const Scene scene = load_scene(
      fs::path(WCMPS_SOURCE_DIR) / "configs/poiseuille_bingham.json",
      {"particle_spacing=0.05", "domain.max=[0.35,0.6]", "bodies[0].max=[0.35,0.5]", "boundaries[1].max=[0.35,-0.5]",
       "boundaries[2].max=[0.35,0.6]", "gravity=[" + std::to_string(c.force) + ",0.0]", "time.t_end=5",
       "numerics.eos.sound_speed=20", "bodies[0].velocity=[2.0,0.0]",
       R"(bodies[0].velocity_profile={"shape":"reference"})", "numerics.strain_rate=" + op,
       "numerics.viscous_laplacian=" + op,
       "phases[0].rheology={\"model\":\"herschel_bulkley\",\"eta_0\":" + std::to_string(c.eta_0) +
           ",\"beta\":" + std::to_string(c.beta) + ",\"cohesion\":" + std::to_string(c.tau_y) +
           ",\"regularisation\":\"exponential\",\"m\":200," + c.bound + "}",
       "output.profile.reference.force=" + std::to_string(c.force),
       "output.profile.reference.yield_stress=" + std::to_string(c.tau_y),
       "output.profile.reference.eta_0=" + std::to_string(c.eta_0),
       "output.profile.reference.beta=" + std::to_string(c.beta), "output.formats=[]", "output.interval=0.25"},
      registry, loader);
  const wcmps::testing::OutputTestFolder out("poiseuille_family_" + std::to_string(c.number) + "_" + op);
  REQUIRE(wcmps::testing::run_scene(scene, registry, out.path()).time == doctest::Approx(5.0));
  Figures f;
  const auto error = wcmps::testing::read_csv(out / "profile_error.csv");
  REQUIRE(error.rows.size() >= 20);
  for (const auto& row : error.rows) f.max_rmse = std::max(f.max_rmse, std::stod(row[error.column("rmse_u_over_u0")]));
  const auto diagnostics = wcmps::testing::read_csv(out / "diagnostics.csv");
  for (const auto& row : diagnostics.rows)
    if (std::stod(row[diagnostics.column("t")]) >= 0.5)
      f.max_density_error = std::max(f.max_density_error, std::stod(row[diagnostics.column("max_density_error")]));
  // |u(y) - u(-y)| / u0 over every output's profile.
  const auto history = wcmps::testing::read_csv(out / "profile_history.csv");
  std::map<std::string, std::vector<std::pair<double, double>>> by_time;
  for (const auto& row : history.rows)
    by_time[row[history.column("t")]].emplace_back(std::stod(row[history.column("y")]),
                                                   std::stod(row[history.column("u")]));
  REQUIRE(by_time.size() >= 20);
  for (auto& [t, bins] : by_time) {
    std::sort(bins.begin(), bins.end());
    for (std::size_t k = 0; k < bins.size(); ++k)
      f.asymmetry = std::max(f.asymmetry, std::abs(bins[k].second - bins[bins.size() - 1 - k].second) / 2.0);
  }
  return f;
}

}  // namespace

TEST_CASE("poiseuille family: three cases from their steady state stay within RMSE 0.01 to t = 5") {
  const wcmps::testing::ThreadCount one_thread(1);  // see test_poiseuille_bingham.cpp
  const Case cases[] = {{2, 0.0, 0.05, 1.5, 1.21716, "\"eta_min\":0.001"},
                        {8, 0.5, 0.25, 1.5, 8.36622, "\"eta_max\":1000"},
                        {13, 0.5, 0.25, 1.0, 5.82843, "\"eta_max\":1000"}};
  for (const Case& c : cases) {
    const Figures f = run_case(c, true);
    MESSAGE("case " << c.number << ": max RMSE " << f.max_rmse << ", max density error " << f.max_density_error
                    << ", asymmetry " << f.asymmetry << " u0");
    CHECK(f.max_rmse <= 0.01);
    CHECK(f.max_density_error <= 0.02);
    CHECK(f.asymmetry <= 0.005);
  }
  const Figures paper = run_case(cases[0], false);
  MESSAGE("case 2 with the paper's operators: max RMSE " << paper.max_rmse);
  CHECK(paper.max_rmse > 0.01);
}
