// The strain-rate operator's bias on a shear-thinning Poiseuille flow (docs/validation.md section 8,
// "The strain-rate operator on a sheared lattice"): the family's case 3 (scripts/poiseuille_family.py),
// tau_y = 0, eta_0 = 0.25, beta = 0.3, the force 1.91142 that makes u0 = 2, c0 = 20, at d_p = 0.05 to
// t = 10. The paper's Eq. (srt) reads low on the sliding rows and this law, eta ~ ||E'||^-0.7,
// turns that into a slow flow (measured: centre line 1.858, 7.1 % low); the corrected operator is
// within 1.1 % (2.021). Checked: corrected within 3 % of u0, the paper's more than 4 % below it.
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

// The centre-line velocity at t = 10 of the case with the given operator.
double centre_velocity(const std::string& strain_rate) {
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(
      fs::path(WCMPS_SOURCE_DIR) / "configs/poiseuille_bingham.json",
      {"particle_spacing=0.05", "domain.max=[0.35,0.6]", "bodies[0].max=[0.35,0.5]", "boundaries[1].max=[0.35,-0.5]",
       "boundaries[2].max=[0.35,0.6]", "gravity=[1.91142,0.0]", "time.t_end=10", "numerics.eos.sound_speed=20",
       "bodies[0].velocity=[2.0,0.0]", "numerics.strain_rate=" + strain_rate,
       R"(phases[0].rheology={"model":"herschel_bulkley","eta_0":0.25,"beta":0.3,"cohesion":0.0,)"
       R"("regularisation":"exponential","m":200,"eta_max":1000})",
       "output.profile.reference.force=1.91142", "output.profile.reference.yield_stress=0",
       "output.profile.reference.beta=0.3", "output.formats=[]", "output.interval=0.5"},
      registry, loader);
  const wcmps::testing::OutputTestFolder out_dir("poiseuille_" + strain_rate);
  REQUIRE(wcmps::testing::run_scene(scene, registry, out_dir.path()).time == doctest::Approx(10.0));
  const wcmps::testing::Csv profile = wcmps::testing::read_csv(out_dir / "profile.csv");
  double centre = 0, nearest = 1e9;
  for (const auto& row : profile.rows) {
    const double y = std::stod(row[profile.column("y")]);
    if (std::abs(y) < nearest) {
      nearest = std::abs(y);
      centre = std::stod(row[profile.column("u")]);
    }
  }
  REQUIRE(nearest < 0.05);
  return centre;
}

}  // namespace

TEST_CASE("poiseuille beta = 0.3: the corrected strain rate removes the paper operator's slow bias") {
  const wcmps::testing::ThreadCount one_thread(1);  // see test_poiseuille_bingham.cpp
  const double u0 = 2.0;                            // the force was chosen for it (scripts/poiseuille_family.py)
  const double corrected = centre_velocity("corrected");
  const double paper = centre_velocity("paper");
  MESSAGE("centre line at t = 10: corrected " << corrected / u0 << " u0, paper " << paper / u0 << " u0");
  CHECK(std::abs(corrected - u0) <= 0.03 * u0);
  CHECK(paper < 0.96 * u0);
}
