// The viscoplastic Poiseuille validation (configs/poiseuille_bingham.json, the paper's Sec. 4.1)
// at half the paper's resolution (d_p = 0.025, 40 particles across) so that it runs in CI: run
// through the driver's run loop to t = 2, it writes profile.csv and profile_summary.json, and the
// binned profile matches the analytic Bingham solution.
#include "support/thread_count.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/run.hpp"

#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;
using namespace wcmps;

TEST_CASE("poiseuille bingham scene: tau_y = 1 at d_p = 0.025 matches the analytic profile at t = 2") {
  // One thread: under ctest -j2 a second OpenMP thread per test oversubscribes the 2 CI cores and
  // stalls every parallel region of the CG (tests/unit/physics/physics_support.hpp).
  const wcmps::testing::ThreadCount one_thread(1);
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs/poiseuille_bingham.json",
                                 {"particle_spacing=0.025", "output.formats=[]"}, registry, loader);
  const fs::path out_dir =
      fs::temp_directory_path() / fs::path("wcmps_poiseuille_bingham_" + std::to_string(::getpid()));
  fs::remove_all(out_dir);
  {
    Simulation<2> sim(scene, registry);
    CHECK(sim.implicit_viscosity());
    output::RunOutput out(out_dir, false, scene.output.formats);
    RunOptions options;
    options.progress = false;
    const RunSummary s = run_simulation<2>(sim, out, options);
    CHECK(s.time == doctest::Approx(2.0));
    CHECK(s.max_mach < 0.1);
  }
  std::ifstream in(out_dir / "profile_summary.json");
  REQUIRE(in);
  const Json summary = Json::parse(in);
  const Real rmse = summary["rmse_u_over_u0"].get<Real>();
  const Real plug = summary["plug_half_width"].get<Real>();
  const Real y0 = summary["y0"].get<Real>();
  MESSAGE("RMSE of u/u0 = " << rmse << ", plug half-width " << plug << " (y0 = " << y0 << ")");
  CHECK(summary["bins"].get<std::size_t>() == 40);
  // The paper's 0.008 (at twice this resolution) is the bound; measured 0.0061 here, 0.0067 at
  // the paper's d_p = 0.0125 (docs/validation.md).
  CHECK(rmse < 0.008);
  // The acceptance: the plug half-width (bins sheared less than 1 % of the wall's shear
  // rate) within one particle spacing of y0 = tau_y / f_p = 0.15. Measured: 0.125, one spacing
  // narrower (the scene's r_e = 2.1 d_p; with 3.1 d_p it is two spacings narrower).
  CHECK(plug <= y0);
  CHECK(y0 - plug <= scene.spacing);
  // profile.csv: one row per bin with the numerical and analytic velocity and the yielded share.
  std::ifstream csv(out_dir / "profile.csv");
  std::string header;
  std::getline(csv, header);
  CHECK(header == "y,u,count,u_analytic,yielded_fraction");
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  CHECK(rows == 40);
  fs::remove_all(out_dir);
}
