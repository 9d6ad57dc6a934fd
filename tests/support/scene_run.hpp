#pragma once
// Runs a scene to its end into a test's output folder (OutputTestFolder), without progress lines:
// the shared set-up of the validation checks that run a shipped config and read what it wrote.
#include "wcmps/output/run_output.hpp"
#include "wcmps/simulation/run.hpp"

#include <filesystem>

namespace wcmps::testing {

template <int D = 2>
inline RunSummary run_scene(const Scene& scene, const Registry& registry, const std::filesystem::path& folder) {
  Simulation<D> sim(scene, registry);
  output::RunOutput out(folder, false, scene.output.formats);
  RunOptions options;
  options.progress = false;
  return run_simulation<D>(sim, out, options);
}

}  // namespace wcmps::testing
