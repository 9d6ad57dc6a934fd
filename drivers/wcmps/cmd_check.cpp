// `wcmps check SCENE.json [--set ...]`: validates the scene, prints it with every default filled
// in, exits 0 (valid) or 2 (bad input). Nothing is simulated or written.
#include "cli.hpp"

#include "logging.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <fmt/format.h>

namespace wcmps::cli {

int check_command(const Options& o) {
  setup_console_logging(o.log_level, true);
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(o.scene, o.overrides, registry, loader);
  const CheckedRunSize size = check_run_size(o, scene, registry);  // before anything is generated
  // Building the simulation checks what only the particles can tell (bodies in the domain, ...).
  Json resolved;
  std::size_t phase = 0, wall = 0;
  if (scene.dimension == 2) {
    Simulation<2> sim(scene, registry);
    resolved = sim.scene().resolved;
    phase = sim.generation().phase_particles, wall = sim.generation().wall_particles;
  } else {
    Simulation<3> sim(scene, registry);
    resolved = sim.scene().resolved;
    phase = sim.generation().phase_particles, wall = sim.generation().wall_particles;
  }
  fmt::print("{}\n", resolved.dump(2));
  fmt::print(stderr, "{}: {}\n", o.scene, size.describe());
  fmt::print(stderr, "{}: valid ({} phase particles, {} wall particles)\n", o.scene, phase, wall);
  return 0;
}

}  // namespace wcmps::cli
