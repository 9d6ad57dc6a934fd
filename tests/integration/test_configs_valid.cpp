// Every shipped scene in configs/ validates against the built-in models and builds its
// simulation (the models' own cross-key checks included), so no config rots unnoticed. And the
// run's size estimate (docs/robustness.md, "Estimate before allocating"), made before anything is
// generated, bounds the ghosts each scene's boundaries then lay: on the shipped scenes and on the
// test scenes of every wall shape (tests/data/scenes/geometry/).
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/run_size.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

std::vector<fs::path> scenes_in(const fs::path& folder) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(folder))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Builds each scene; the estimate's wall particles must be at least the ghosts laid. Returns the
// largest ratio of the two. That ratio is held under 4 (the tests below): an estimate far above the
// real count would refuse a scene that fits, as the limit is memory.
double check_ghost_estimates(const std::vector<fs::path>& files) {
  double worst = 0;
  for (const fs::path& f : files) {
    CAPTURE(f.filename().string());
    Registry registry;
    PluginLoader loader(registry);
    Scene scene;
    REQUIRE_NOTHROW(scene = load_scene(f, {}, registry, loader));
    RunSize size;
    REQUIRE_NOTHROW(size = estimate_run_size(scene, registry));
    CHECK(size.unestimated.empty());  // every built-in boundary reckons its ghosts
    std::size_t ghosts = 0;
    if (scene.dimension == 2) {
      Simulation<2> sim(scene, registry);
      ghosts = sim.generation().wall_particles;
    } else {
      Simulation<3> sim(scene, registry);
      ghosts = sim.generation().wall_particles;
    }
    CAPTURE(ghosts);
    CAPTURE(size.wall_particles);
    CHECK(size.wall_particles >= static_cast<double>(ghosts));
    if (ghosts > 0) worst = std::max(worst, size.wall_particles / static_cast<double>(ghosts));
    MESSAGE(f.filename().string() << ": " << ghosts << " ghosts, estimated at most " << size.wall_particles);
  }
  return worst;
}

}  // namespace

TEST_CASE("configs: every shipped scene validates and builds, and its size estimate bounds its ghosts") {
  const auto files = scenes_in(fs::path(WCMPS_SOURCE_DIR) / "configs");
  REQUIRE(files.size() >= 5);
  const double worst = check_ghost_estimates(files);
  MESSAGE("largest estimate over ghosts laid: " << worst);
  CHECK(worst < 4);
}

TEST_CASE("configs: the size estimate bounds the ghosts of every wall shape's test scene") {
  const auto files = scenes_in(fs::path(WCMPS_SOURCE_DIR) / "tests/data/scenes/geometry");
  REQUIRE(files.size() >= 3);  // a terrain from a height map, a round tank, a block on a slope
  const double worst = check_ghost_estimates(files);
  MESSAGE("largest estimate over ghosts laid: " << worst);
  CHECK(worst < 4);
}
