// The dam-break scene (configs/dam_break.json) at a coarser spacing: it runs to
// T = t sqrt(2 g / L) = 3 without a fault and writes front.csv, whose front starts at the column's
// edge and advances along the floor.
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace wcmps;

TEST_CASE("dam break scene runs to T = 3 and writes front.csv") {
  const wcmps::testing::ThreadCount one_thread(1);  // see tests/unit/physics/physics_support.hpp
  Registry registry;
  PluginLoader loader(registry);
  // dl = L/20 instead of L/40: four times fewer particles, same geometry and physics.
  const Scene scene =
      load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs/dam_break.json", {"particle_spacing=0.005"}, registry, loader);
  const wcmps::testing::OutputTestFolder out_dir("dam_break");
  const RunSummary s = wcmps::testing::run_scene(scene, registry, out_dir.path());
  const Real L = 0.1, g = 9.81;
  CHECK(s.time * std::sqrt(2 * g / L) == doctest::Approx(3.0).epsilon(1e-3));
  CHECK(s.stopped_by == "t_end");
  std::ifstream in(out_dir / "front.csv");
  REQUIRE(in);
  std::string header;
  std::getline(in, header);
  CHECK(header == "t,T,front,runout,height,bulk_particles,kinetic_energy");
  std::vector<std::pair<Real, Real>> rows;  // t, front L measured from the back wall
  for (std::string line; std::getline(in, line);) {
    std::stringstream ss(line);
    std::string t, T, x;
    std::getline(ss, t, ',');
    std::getline(ss, T, ',');
    std::getline(ss, x, ',');
    rows.emplace_back(std::stod(t), std::stod(x));
  }
  REQUIRE(rows.size() >= 20);
  // At t = 0 the front is the column's face: L = l0 = 0.1 m (last lattice column + dl/2).
  CHECK(rows.front().second == doctest::Approx(0.1).epsilon(1e-9));
  // The surge moves right: by T = 3 it has travelled well beyond the column (Martin & Moyce's
  // experiments give about 3 L at T = 3; a bound of 2 L only checks that the flow happened).
  CHECK(rows.back().second > 2 * 0.1);
  // And never beyond the tank's right wall at x = 0.5.
  for (const auto& [t, x] : rows) CHECK(x <= 0.5 + 1e-12);
  // The surface profiles at every output, listed in profiles/index.csv, and the deposit.
  CHECK(fs::is_regular_file(out_dir / "profiles" / "index.csv"));
  CHECK(fs::is_regular_file(out_dir / "profiles" / "surface_000000.csv"));
  CHECK(fs::is_regular_file(out_dir / "deposit.csv"));
}
