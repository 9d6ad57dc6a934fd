// The dry collapse D1 (configs/dry_collapse_d1.json, the paper's Sec. 4.3 reference model) at
// d_p = 1.5 d_g = 1.725 mm, the middle one of the paper's particle sizes (its Sec. "Scalability":
// 1.0, 1.5 and 2.0 d_g give the same profiles), so that it runs in CI (about 2 minutes on one
// core). Run through the driver's run loop to t = 5 tau_c, it writes front.csv and deposit.csv,
// whose figures are checked against docs/reference_data.md section 3 with the project's acceptance
// tolerances (the same as at d_p = d_g; docs/validation.md section 5 gives both resolutions).
#include "support/csv_reader.hpp"
#include "support/thread_count.hpp"
#include "wcmps/measure/surface_profile.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/run.hpp"

#include <doctest/doctest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

// One number of a CSV row by column name ("nan" for a stop that was not reached).
Real cell(const wcmps::testing::Csv& csv, std::size_t row, const std::string& name) {
  return std::stod(csv.rows.at(row).at(csv.column(name)));
}

}  // namespace

TEST_CASE(
    "dry collapse D1 at d_p = 1.5 d_g: runout, truncated height, front stop time and area against the references") {
  // One thread: under ctest -j2 a second OpenMP thread per test oversubscribes the 2 CI cores.
  const wcmps::testing::ThreadCount one_thread(1);
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs/dry_collapse_d1.json",
                                 {"particle_spacing=0.001725", "output.formats=[]"}, registry, loader);
  const fs::path out_dir = fs::temp_directory_path() / fs::path("wcmps_dry_collapse_" + std::to_string(::getpid()));
  fs::remove_all(out_dir);
  Real h0 = 0;
  {
    Simulation<2> sim(scene, registry);
    REQUIRE(sim.scene().output.front);
    h0 = *sim.scene().output.front->h0;  // derived from the body: 35 rows of 1.725 mm
    CHECK(h0 == doctest::Approx(0.060375));
    output::RunOutput out(out_dir, false, scene.output.formats);
    RunOptions options;
    options.progress = false;
    const RunSummary s = run_simulation<2>(sim, out, options);
    CHECK(s.time == doctest::Approx(0.4));
    CHECK(s.max_mach < 0.1);  // the paper's weak-compressibility condition (measured 0.066)
  }
  const wcmps::testing::Csv deposit = wcmps::testing::read_csv(out_dir / "deposit.csv");
  REQUIRE(deposit.rows.size() == 1);
  const auto d = [&](const std::string& name) { return cell(deposit, 0, name); };
  MESSAGE("runout " << d("runout") << ", H/h0 " << d("H") / h0 << ", front stop T " << d("T_front_stop")
                    << ", kinetic-energy stop T " << d("T_stop") << ", area ratio " << d("area_ratio"));
  // docs/reference_data.md section 3: the band of the planar runout laws at a = 0.6 is 0.6 (about a) to
  // 1.08 (1.8 a). Measured 0.81 (Lube's 1.2 a = 0.715).
  CHECK(d("runout") >= 0.6);
  CHECK(d("runout") <= 1.08);
  // A truncated deposit (a <~ 0.7): the final height within 5 % of h0 (the acceptance tolerance). Measured 0.975.
  CHECK(d("H") >= 0.95 * h0);
  CHECK(d("H") <= 1.05 * h0);
  // The flow stops within 2 to 4 tau_c (Lajeunesse: 2.5 to 3), timed by the front as in the
  // experiments; the kinetic-energy stop is only reported (it stays above 1 % of the peak, the
  // upper slope creeps: docs/validation.md section 5). Measured 2.93 (front.csv every 0.01 s).
  CHECK(d("T_front_stop") >= 2.0);
  CHECK(d("T_front_stop") <= 4.0);
  // The deposit's area within 10 % of the column's (docs/reference_data.md section 3). Measured 0.991.
  CHECK(d("area_ratio") >= 0.9);
  CHECK(d("area_ratio") <= 1.1);
  // front.csv: one row per output, every 0.01 s from 0 to 0.4 s.
  CHECK(wcmps::testing::read_csv(out_dir / "front.csv").rows.size() == 41);
  // The last surface profile: h_smooth is the 5-column median of h (surface_profile.hpp), and its
  // teeth (a column above or below both neighbours) are no deeper than h's.
  const wcmps::testing::Csv last = wcmps::testing::read_csv(out_dir / "profiles" / "surface_000040.csv");
  std::vector<SurfacePoint> raw;
  for (std::size_t k = 0; k < last.rows.size(); ++k) raw.push_back({cell(last, k, "x"), cell(last, k, "h")});
  const std::vector<SurfacePoint> smooth = smoothed_surface(raw, surface_smoothing_half_window, 0.001725);
  REQUIRE(smooth.size() == raw.size());
  auto deepest_tooth = [](const auto& h) {
    Real worst = 0;
    for (std::size_t k = 1; k + 1 < h.size(); ++k)
      worst = std::max(worst, std::min(std::abs(h[k] - h[k - 1]), std::abs(h[k] - h[k + 1])) *
                                  ((h[k] - h[k - 1]) * (h[k] - h[k + 1]) > 0 ? 1 : 0));
    return worst;
  };
  std::vector<Real> h_raw, h_smooth;
  for (std::size_t k = 0; k < raw.size(); ++k) {
    CHECK(cell(last, k, "h_smooth") == doctest::Approx(smooth[k].h).epsilon(1e-12));
    h_raw.push_back(raw[k].h);
    h_smooth.push_back(cell(last, k, "h_smooth"));
  }
  MESSAGE("deepest one-column tooth of the last profile: h " << deepest_tooth(h_raw) / 0.001725 << " dl, h_smooth "
                                                             << deepest_tooth(h_smooth) / 0.001725 << " dl");
  CHECK(deepest_tooth(h_smooth) <= deepest_tooth(h_raw));
  fs::remove_all(out_dir);
}
