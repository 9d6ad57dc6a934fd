// The off-paper Herschel-Bulkley Poiseuille flow that breaks down without particle shifting
// (docs/validation.md section 8): eta_0 = 0.25, tau_y = 1, beta = 0.5 (u0 = 5.08), m = 200,
// c0 = 50, at d_p = 0.05 (20 particles across; the channel 0.35 long so that it spans 3 r_e),
// from the Newtonian start to t = 10, five times the paper's end, with the particle_shifting hook.
// The exact flow is symmetric about the centre line and steady: what is checked is that the run
// stays so, the property the unshifted run loses (measured at this resolution: without shifting
// the profile's asymmetry reaches 0.11 u0 and the RMSE grows from 0.097 at t = 5 to 0.20; with
// it 0.0041 u0, and the RMSE falls to 0.048 at t = 10).
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

TEST_CASE("poiseuille herschel-bulkley beta 0.5 with particle shifting stays symmetric and does not drift to t = 10") {
  const wcmps::testing::ThreadCount one_thread(1);  // see test_poiseuille_bingham.cpp
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(
      fs::path(WCMPS_SOURCE_DIR) / "configs/poiseuille_bingham.json",
      {"particle_spacing=0.05", "domain.max=[0.35,0.6]", "bodies[0].max=[0.35,0.5]", "boundaries[1].max=[0.35,-0.5]",
       "boundaries[2].max=[0.35,0.6]", "time.t_end=10", "numerics.eos.sound_speed=50",
       R"(phases[0].rheology={"model":"herschel_bulkley","eta_0":0.25,"beta":0.5,"cohesion":1.0,)"
       R"("regularisation":"exponential","m":200,"eta_max":1000})",
       "output.profile.reference.beta=0.5", R"(hooks=[{"model":"particle_shifting"}])", "output.formats=[]",
       "output.interval=0.25"},
      registry, loader);
  const wcmps::testing::OutputTestFolder out_dir("poiseuille_shifting");
  REQUIRE(wcmps::testing::run_scene(scene, registry, out_dir.path()).time == doctest::Approx(10.0));
  std::ifstream in(out_dir / "profile_summary.json");
  REQUIRE(in);
  const Json summary = Json::parse(in);
  const Real u0 = summary["u0"].get<Real>();
  CHECK(u0 == doctest::Approx(5.0823).epsilon(1e-4));

  // Symmetric at every output: |u(y) - u(-y)| <= 0.02 u0 (twice the family's RMSE tolerance).
  const wcmps::testing::Csv history = wcmps::testing::read_csv(out_dir / "profile_history.csv");
  std::map<double, std::vector<double>> profiles;  // t -> u per bin, in y order
  for (const auto& row : history.rows)
    profiles[std::stod(row[history.column("t")])].push_back(std::stod(row[history.column("u")]));
  REQUIRE(profiles.size() >= 40);
  double asymmetry = 0;
  for (const auto& [t, u] : profiles) {
    REQUIRE(u.size() == 20);
    for (std::size_t k = 0; k < u.size(); ++k) asymmetry = std::max(asymmetry, std::abs(u[k] - u[u.size() - 1 - k]));
  }
  MESSAGE("largest asymmetry " << asymmetry / u0 << " u0; RMSE at the end " << summary["rmse_u_over_u0"].get<Real>()
                               << ", largest over the last half " << summary["max_rmse_last_half"].get<Real>());
  CHECK(asymmetry <= 0.02 * u0);

  // No drift: over the last half the error never exceeds its value at mid-run (a flow that
  // approaches its steady state only gets closer).
  const wcmps::testing::Csv errors = wcmps::testing::read_csv(out_dir / "profile_error.csv");
  double at_half = -1;
  for (const auto& row : errors.rows)
    if (at_half < 0 && std::stod(row[errors.column("t")]) >= 5.0 - 1e-9)
      at_half = std::stod(row[errors.column("rmse_u_over_u0")]);
  REQUIRE(at_half > 0);
  CHECK(summary["max_rmse_last_half"].get<Real>() <= at_half * (1 + 1e-12));
}
