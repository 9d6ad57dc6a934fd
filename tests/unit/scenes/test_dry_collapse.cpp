// The dry collapse D1 (configs/dry_collapse_d1.json, the paper's Sec. 4.3 reference model) at
// d_p = 1.5 d_g = 1.725 mm, the middle one of the paper's particle sizes (its Sec. "Scalability":
// 1.0, 1.5 and 2.0 d_g give the same profiles), so that it runs in CI (about 2 minutes on one
// core). Run through the driver's run loop to t = 5 tau_c, it writes front.csv and deposit.csv,
// whose figures are checked against VALIDATION.md section 3 with the tolerances of issue 6's
// acceptance (the same as at d_p = d_g; docs/validation.md section 5 gives both resolutions).
#include "support/thread_count.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/run.hpp"

#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

// The rows of a CSV file with a header, by column name (an empty cell is NaN).
std::vector<std::map<std::string, Real>> read_table(const fs::path& path) {
  std::ifstream in(path);
  REQUIRE_MESSAGE(in, path.string() << " is missing");
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  std::vector<std::map<std::string, Real>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, Real> row;
    std::stringstream ss(line);
    for (const std::string& name : header) {
      std::string cell;
      std::getline(ss, cell, ',');
      row[name] = cell.empty() || cell == "nan" ? std::nan("") : std::stod(cell);
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

TEST_CASE("dry collapse D1 at d_p = 1.5 d_g: runout, truncated height, front stop time and area against the references") {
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
    CHECK(s.max_mach < 0.1);  // the paper's weak-compressibility condition (measured 0.052)
  }
  const auto deposit = read_table(out_dir / "deposit.csv");
  REQUIRE(deposit.size() == 1);
  const auto& d = deposit.front();
  MESSAGE("runout " << d.at("runout") << ", H/h0 " << d.at("H") / h0 << ", front stop T " << d.at("T_front_stop")
                    << ", kinetic-energy stop T " << d.at("T_stop") << ", area ratio " << d.at("area_ratio"));
  // VALIDATION.md section 3: the band of the planar runout laws at a = 0.6 is 0.6 (about a) to
  // 1.08 (1.8 a). Measured 0.72 (Lube's 1.2 a = 0.715).
  CHECK(d.at("runout") >= 0.6);
  CHECK(d.at("runout") <= 1.08);
  // A truncated deposit (a <~ 0.7): the final height within 5 % of h0 (issue 6). Measured 0.983.
  CHECK(d.at("H") >= 0.95 * h0);
  CHECK(d.at("H") <= 1.05 * h0);
  // The flow stops within 2 to 4 tau_c (Lajeunesse: 2.5 to 3), timed by the front as in the
  // experiments; the kinetic-energy stop is only reported (it stays above 1 % of the peak, the
  // upper slope creeps: docs/validation.md section 5). Measured 3.06 (front.csv every 0.01 s).
  CHECK(d.at("T_front_stop") >= 2.0);
  CHECK(d.at("T_front_stop") <= 4.0);
  // The deposit's area within 10 % of the column's (VALIDATION.md section 3). Measured 0.986.
  CHECK(d.at("area_ratio") >= 0.9);
  CHECK(d.at("area_ratio") <= 1.1);
  // front.csv: one row per output, every 0.01 s from 0 to 0.4 s.
  CHECK(read_table(out_dir / "front.csv").size() == 41);
  fs::remove_all(out_dir);
}
