// Granular phases in the scene (Sec. 3.2): the bulk density rho_b = phi0 rho_g + (1 - phi0) rho_f
// from the grains and the pore fluid, and the errors for keys that do not fit the phase's kind.
#include <doctest/doctest.h>

#include <filesystem>
#include <fstream>

#include "support/plugin_test_support.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/scene.hpp"

namespace fs = std::filesystem;
using wcmps::Json;
using wcmps::testing::input_error_of;

namespace {

struct Builtins {
  wcmps::Registry registry;
  wcmps::PluginLoader loader{registry};
  Builtins() { loader.load_directory(WCMPS_PLUGIN_DIR); }
};

Json two_phase_scene() {
  std::ifstream in(fs::path(WCMPS_TEST_DATA_DIR) / "scenes" / "tiny_tank.json");
  REQUIRE(in.good());
  Json s = Json::parse(in);
  s["phases"] = Json::parse(R"([
    {"name": "water", "density": 1000, "rheology": {"model": "newtonian", "viscosity": 0.001}},
    {"name": "beads", "kind": "granular", "grain_density": 2500, "phi0": 0.62, "pore_fluid": "water",
     "colour": "#c8a165", "rheology": {"model": "newtonian", "viscosity": 1.0}}])");
  return s;
}

}  // namespace

TEST_CASE("scene: a granular phase derives rho_b from the grains and the pore fluid") {
  Builtins b;
  const wcmps::Scene s = wcmps::validate_scene(two_phase_scene(), "two_phase.json", b.registry);
  REQUIRE(s.phases.size() == 2);
  const auto& g = s.phases[1];
  CHECK(g.kind == wcmps::PhaseKind::granular);
  CHECK(g.grain_density == 2500);
  CHECK(g.phi0 == 0.62);
  CHECK(g.pore_fluid_density == 1000);
  CHECK(g.density == doctest::Approx(0.62 * 2500 + 0.38 * 1000));  // 1930
  CHECK(g.colour == "#c8a165");
  CHECK(s.resolved["phases"][1]["density"].get<double>() == doctest::Approx(1930));
  // Dry: no pore fluid, rho_b = phi0 rho_g.
  Json dry = two_phase_scene();
  dry["phases"][1].erase("pore_fluid");
  CHECK(wcmps::validate_scene(dry, "dry.json", b.registry).phases[1].density == doctest::Approx(0.62 * 2500));
  // A bulk density given directly is kept.
  Json bulk = two_phase_scene();
  bulk["phases"][1] = Json::parse(R"({"name": "beads", "kind": "granular", "density": 1575,
                                      "rheology": {"model": "newtonian", "viscosity": 1.0}})");
  CHECK(wcmps::validate_scene(bulk, "bulk.json", b.registry).phases[1].density == 1575);
}

TEST_CASE("scene: granular keys that do not fit are errors naming the key") {
  Builtins b;
  auto error = [&](const std::function<void(Json&)>& edit) {
    Json s = two_phase_scene();
    edit(s);
    return input_error_of([&] { (void)wcmps::validate_scene(s, "s.json", b.registry); });
  };
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][0]["phi0"] = 0.6; }), "phases[0].phi0: only a granular phase");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][0]["pore_fluid"] = "water"; }), "phases[0].pore_fluid");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][1]["density"] = 1930; }), "not both");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][1].erase("phi0"); }), "no phi0");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][1]["pore_fluid"] = "watr"; }), "did you mean 'water'");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][1]["pore_fluid"] = "beads"; }),
                       "no fluid phase named \"beads\"");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][1]["phi0"] = 1.5; }), "phases[1].phi0");
  WCMPS_CHECK_CONTAINS(error([](Json& s) { s["phases"][0].erase("density"); }),
                       "phases[0].density: missing required key");
}

TEST_CASE("scene: a parabolic initial velocity profile shapes the body's velocity") {
  Builtins b;
  Json s = two_phase_scene();
  s["bodies"][0]["velocity"] = {2.0, 0.0};
  s["bodies"][0]["velocity_profile"] = Json::parse(R"({"axis": "y", "centre": 0.05, "half_width": 0.05})");
  const wcmps::Scene scene = wcmps::validate_scene(s, "s.json", b.registry);
  REQUIRE(scene.bodies[0].velocity_profile.has_value());
  CHECK(scene.bodies[0].velocity_profile->axis == 1);
  CHECK(scene.bodies[0].velocity_profile->half_width == 0.05);
  s["bodies"][0]["velocity_profile"]["axis"] = "z";
  WCMPS_CHECK_CONTAINS(input_error_of([&] { (void)wcmps::validate_scene(s, "s.json", b.registry); }),
                       "bodies[0].velocity_profile.axis: 'z' does not exist in 2-D");
}
