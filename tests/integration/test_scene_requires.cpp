// Only what a scene requires: a scene opens the plugins of the models it names and no other, and
// the simulation allocates the fields and scratch its models, hooks and output use and no other.
// Checked on the shipped scenes, through load_scene and the set-up stage as `wcmps run` does it.
#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "support/plugin_test_support.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/scene/scene_loader.hpp"
#include "wcmps/simulation/simulation.hpp"

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

struct Loaded {
  Registry registry;
  PluginLoader loader{registry};
  Scene scene;
  std::vector<std::string> opened;  // plugins opened, by name
  std::set<std::string> arrays;     // the simulation's per-particle arrays
};

std::unique_ptr<Loaded> load(const std::string& config, const std::vector<std::string>& overrides = {}) {
  const testing::ScopedEnv env("WCMPS_PLUGIN_PATH", std::nullopt);
  auto l = std::make_unique<Loaded>();
  l->scene = load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs" / config, overrides, l->registry, l->loader);
  const Simulation<2> sim(l->scene, l->registry);
  for (const auto& p : l->loader.loaded()) l->opened.push_back(p.name);
  for (const auto& a : sim.memory_use()) l->arrays.insert(a.name);
  return l;
}

// The fields and scratch that only a granular scene (or an output asking for them) needs.
const std::vector<std::string> granular_arrays{
    "strain_rate",   "effective_pressure",  "yield_stress",         "volume_fraction",        "yielded",
    "wall_friction", "wall_coupling_scale", "wall_coupling_scaled", "scratch: strain tensor", "scratch: granular mask"};

}  // namespace

TEST_CASE(
    "only what a scene requires: the Newtonian dam break opens no granular plugin and allocates no granular field") {
  const auto l = load("dam_break.json");
  CHECK(l->opened == std::vector<std::string>{"newtonian", "wall"});
  for (const auto& a : granular_arrays) {
    CAPTURE(a);
    CHECK(l->arrays.count(a) == 0);
  }
  CHECK(l->arrays.count("scratch: stress tensor") == 0);  // operator III's scratch: not its operator
  // What it does hold: the core fields, the viscosity, the wall normals, the step's scratch.
  for (const char* a : {"position", "velocity", "pressure", "number_density", "viscosity", "wall_normal",
                        "scratch: viscous force", "scratch: pressure gradient"}) {
    CAPTURE(a);
    CHECK(l->arrays.count(a) == 1);
  }
  // Naming a field in the output computes it, even in a Newtonian scene.
  const auto named = load("dam_break.json", {"output.fields=[\"strain_rate\"]"});
  CHECK(named->arrays.count("strain_rate") == 1);
  CHECK(named->arrays.count("scratch: strain tensor") == 1);
  CHECK(named->arrays.count("viscosity") == 1);  // the time step needs it, written or not
}

TEST_CASE("only what a scene requires: the corrected viscous Laplacian's tensors only where a scene asks for them") {
  CHECK(load("poiseuille_bingham.json")->arrays.count("scratch: laplacian correction") == 0);
  CHECK(load("poiseuille_bingham.json", {"numerics.viscous_laplacian=corrected"})
            ->arrays.count("scratch: laplacian correction") == 1);
}

TEST_CASE("only what a scene requires: the dry collapse opens its four plugins and computes no volume fraction") {
  const auto l = load("dry_collapse_d1.json");
  // Its rheology, its boundaries (the wall with its Coulomb hook, the gate), its effective pressure.
  CHECK(l->opened == std::vector<std::string>{"viscoplastic", "wall", "gate", "effective_pressure"});
  // smoothed_dynamic reads no volume fraction, so the core's volume-fraction pass never runs.
  CHECK(l->arrays.count("volume_fraction") == 0);
  CHECK(l->arrays.count("scratch: granular mask") == 0);
  for (const char* a : {"strain_rate", "effective_pressure", "yield_stress", "yielded", "wall_friction",
                        "wall_coupling_scale", "wall_coupling_scaled", "gate_origin_1"}) {
    CAPTURE(a);
    CHECK(l->arrays.count(a) == 1);
  }
  // Without the output of the granular fields, neither the yield stress nor the yielded flag.
  const auto lean = load("dry_collapse_d1.json", {"output.fields=[\"viscosity\"]"});
  CHECK(lean->arrays.count("yield_stress") == 0);
  CHECK(lean->arrays.count("yielded") == 0);
  CHECK(lean->arrays.count("strain_rate") == 1);  // the rheology reads it
}

TEST_CASE(
    "only what a scene requires: the submerged collapse computes the volume fraction its effective pressure reads") {
  const auto l = load("submerged_collapse_s1.json");
  CHECK(l->opened == std::vector<std::string>{"newtonian", "viscoplastic", "wall", "gate", "particle_collision",
                                              "effective_pressure"});
  CHECK(l->arrays.count("volume_fraction") == 1);
  CHECK(l->arrays.count("scratch: granular mask") == 1);
}
