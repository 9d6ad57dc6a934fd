// Every shipped scene in configs/ validates against the built-in models and builds its
// simulation (the models' own cross-key checks included), so no config rots unnoticed.
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

TEST_CASE("configs: every shipped scene validates and builds") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(WCMPS_SOURCE_DIR) / "configs"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE(files.size() >= 5);
  for (const fs::path& f : files) {
    CAPTURE(f.filename().string());
    Registry registry;
    PluginLoader loader(registry);
    Scene scene;
    REQUIRE_NOTHROW(scene = load_scene(f, {}, registry, loader));
    if (scene.dimension == 2)
      CHECK_NOTHROW(Simulation<2>(scene, registry));
    else
      CHECK_NOTHROW(Simulation<3>(scene, registry));
  }
}
