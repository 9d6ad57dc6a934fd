// Mistakes across two keys of a scene, through the real driver: `wcmps check` and `wcmps run` both
// exit 2 before anything is simulated or written, with a message that starts with the scene file's
// name and names both keys, what is wrong and what would be right. Each scene is tests/data/
// scenes/tiny_tank.json (or a shipped config) with one mistake; the corrected scene is accepted.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "support/bad_run.hpp"
#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::expect_bad_run;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;
using Json = nlohmann::ordered_json;

namespace {

// Writes `scene` to NAME in a fresh folder; `wcmps check` and `wcmps run` both refuse it (exit 2),
// with a message that starts with the scene file's name and names every part.
void expect_refused(const std::string& name, const Json& scene, const std::vector<std::string>& parts) {
  const OutputTestFolder tmp("cross_key");
  const fs::path file = tmp / name;
  wcmps::testing::write_json(file, scene);
  const std::string prefix = "wcmps: error: " + file.string() + ": ";
  const DriverResult c = run_driver({"check", file.string()}, DriverOptions{tmp.path(), {}});
  CAPTURE(c.err);
  CHECK(c.exit_code == 2);
  CHECK(c.err.rfind(prefix, 0) == 0);
  for (const auto& p : parts) WCMPS_CHECK_CONTAINS(c.err, p);
  CHECK(c.out.empty());  // no resolved scene: it is not valid
  const DriverResult r = expect_bad_run(file, {}, parts);
  CHECK(r.err.rfind(prefix, 0) == 0);
  CHECK(tmp.entries() == std::vector<std::string>{name});  // check wrote nothing either
}

// `wcmps check` accepts `scene` (exit 0).
void expect_valid(const Json& scene) {
  const OutputTestFolder tmp("cross_key_ok");
  const fs::path file = tmp / "scene.json";
  wcmps::testing::write_json(file, scene);
  const DriverResult c = run_driver({"check", file.string()}, DriverOptions{tmp.path(), {}});
  CAPTURE(c.err);
  CHECK(c.exit_code == 0);
  WCMPS_CHECK_CONTAINS(c.err, "valid (");
}

Json tiny() { return wcmps::testing::read_json(test_scene("tiny_tank.json")); }
Json config(const std::string& name) {
  return wcmps::testing::read_json(fs::path(WCMPS_SOURCE_DIR) / "configs" / name);
}

// tiny_tank's tank (interior [0, 0.2]^2, dl = 0.01: 4 ghost layers below y = 0) with a gate
// beside the water column whose lower face is at y = gate_bottom.
Json tank_with_gate(double gate_bottom, bool gate_first = false) {
  Json s = tiny();
  const Json gate = {{"model", "gate"},
                     {"shape", "box"},
                     {"min", {0.1, gate_bottom}},
                     {"max", {0.11, 0.15}},
                     {"velocity", {0.0, 0.1}}};
  if (gate_first)
    s["boundaries"].insert(s["boundaries"].begin(), gate);
  else
    s["boundaries"].push_back(gate);
  return s;
}

}  // namespace

TEST_CASE("cross-key refusal: a gate whose box reaches into a tank floor's ghost layers") {
  // README: the gate "must not overlap another boundary's ghosts"; standing on the floor is fine.
  expect_refused("gate_in_floor.json", tank_with_gate(-0.02),
                 {"boundaries[1].min: the gate's box [min, max] = [(0.1, -0.02), (0.11, 0.15)] reaches into the "
                  "ghost particles of boundaries[0] (wall)",
                  "a gate must not overlap another boundary's ghosts",
                  "expected boundaries[1].min[1] >= 0 (where the ghosts of boundaries[0] end)"});
  // Less than a spacing deep: the box reaches into the top layer's cells, though no ghost centre lies in it.
  expect_refused("gate_in_floor.json", tank_with_gate(-0.003),
                 {"boundaries[1].min", "boundaries[0] (wall)", "expected boundaries[1].min[1] >= 0"});
  // Listed before the wall (which would lose the shared lattice points to it): the same rule.
  expect_refused(
      "gate_first.json", tank_with_gate(-0.02, true),
      {"boundaries[0].min", "ghost particles of boundaries[1] (wall)", "expected boundaries[0].min[1] >= 0"});
  expect_valid(tank_with_gate(0.0));
}

TEST_CASE("cross-key refusal: a periodic axis along which a tank wall has faces") {
  Json s = tiny();  // domain x in [-0.05, 0.25]: 30 spacings, a valid period
  s["boundaries"].push_back({{"model", "periodic"}, {"axis", "x"}});
  expect_refused(
      "periodic_tank.json", s,
      {"boundaries[0] (wall, shape \"tank\"): has faces on the x axis, +x (", "which boundaries[1].axis makes periodic",
       "expected a wall with no face on x: a box spanning the period, boundaries[0].min[0] = "
       "domain.min[0] = -0.05 and boundaries[0].max[0] = domain.max[0] = 0.25"});
  // A box wall that does not span the period has faces on the axis too.
  Json channel = config("poiseuille_newtonian.json");
  channel["boundaries"][1]["max"][0] = 0.2;
  expect_refused("short_floor.json", channel,
                 {"boundaries[1] (wall, shape \"box\"): has faces on the x axis", "boundaries[0].axis"});
  // The shipped channel: floor and roof span the period, faces on y only.
  expect_valid(config("poiseuille_newtonian.json"));
}

TEST_CASE("cross-key refusal: the same periodic axis given twice") {
  Json s = config("poiseuille_newtonian.json");
  s["boundaries"].push_back({{"model", "periodic"}, {"axis", "x"}});
  expect_refused("periodic_twice.json", s,
                 {"boundaries[3].axis: axis x is already periodic by boundaries[0].axis",
                  "expected each axis made periodic by one boundary only: remove boundaries[3]"});
}

TEST_CASE("cross-key refusal: eta_max below eta_0 in every rheology that has both") {
  Json s = tiny();
  SUBCASE("herschel_bulkley, beta = 1") {
    // (For beta != 1 eta_0 is in Pa s^beta and the cap in Pa s: no comparison is made.)
    s["phases"][0]["rheology"] = {{"model", "herschel_bulkley"},
                                  {"eta_0", 10.0},
                                  {"beta", 1.0},
                                  {"m", 50.0},
                                  {"eta_max", 1.0},
                                  {"cohesion", 1.0}};
    expect_refused("hb_low_cap.json", s,
                   {"phases[0].rheology.eta_max: expected a cap above the plastic viscosity eta_0 = 10 Pa s "
                    "(phases[0].rheology.eta_0), found 1",
                    "expected phases[0].rheology.eta_max > 10 Pa s, or a smaller phases[0].rheology.eta_0"});
  }
  SUBCASE("bingham") {
    s["phases"][0]["rheology"] = {{"model", "bingham"}, {"eta_0", 0.25}, {"m", 50.0}, {"eta_max", 0.1}};
    expect_refused("bingham_low_cap.json", s,
                   {"phases[0].rheology.eta_max: expected a cap above the plastic viscosity eta_0 = 0.25 Pa s "
                    "(phases[0].rheology.eta_0), found 0.1",
                    "expected phases[0].rheology.eta_max > 0.25 Pa s"});
  }
  SUBCASE("mu_i") {
    s["phases"][0]["rheology"] = {{"model", "mu_i"}, {"mu_s", 0.38},           {"mu_2", 0.64},
                                  {"I0", 0.279},     {"grain_diameter", 5e-4}, {"grain_density", 2450.0},
                                  {"m", 50.0},       {"eta_max", 1e-4}};
    expect_refused("mu_i_low_cap.json", s,
                   {"phases[0].rheology.eta_max: expected a cap above the base viscosity eta_0 = 0.001 Pa s "
                    "(phases[0].rheology.eta_0), found 0.0001",
                    "expected phases[0].rheology.eta_max > 0.001 Pa s"});
  }
}

TEST_CASE("cross-key refusal: an empty phase name") {
  Json s = tiny();
  s["phases"][0]["name"] = "";
  s["bodies"][0]["phase"] = "";
  expect_refused("empty_phase_name.json", s,
                 {"phases[0].name: expected a non-empty phase name, found \"\"",
                  "bodies[0].phase (and pore_fluid, output.profile.phase, output.front.phase) name a phase by it",
                  "give the phase a name, e.g. \"water\""});
}

TEST_CASE("cross-key refusal: a self-intersecting polygon body") {
  Json s = tiny();
  s["bodies"][0] = {{"phase", "water"}, {"shape", "polygon"}};
  SUBCASE("two edges cross (a bow tie)") {
    s["bodies"][0]["vertices"] = {{0.0, 0.0}, {0.1, 0.1}, {0.1, 0.0}, {0.0, 0.1}};
    expect_refused("bow_tie.json", s,
                   {"bodies[0].vertices: the polygon crosses itself: its edge bodies[0].vertices[0] -> "
                    "bodies[0].vertices[1] and its edge bodies[0].vertices[2] -> bodies[0].vertices[3] meet at "
                    "(0.05, 0.05)",
                    "expected a simple polygon",
                    "listing bodies[0].vertices[1] to bodies[0].vertices[2] in reverse order removes this crossing"});
    // That order is the square.
    s["bodies"][0]["vertices"] = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.1}, {0.0, 0.1}};
    expect_valid(s);
  }
  SUBCASE("a vertex on a non-adjacent edge") {
    s["bodies"][0]["vertices"] = {{0.0, 0.0}, {0.1, 0.0}, {0.1, 0.1}, {0.05, 0.0}, {0.0, 0.1}};
    expect_refused("touching.json", s,
                   {"the polygon touches itself: its edge bodies[0].vertices[0] -> bodies[0].vertices[1] and its "
                    "edge bodies[0].vertices[2] -> bodies[0].vertices[3] meet at (0.05, 0)",
                    "move bodies[0].vertices[3] off the edge bodies[0].vertices[0] -> bodies[0].vertices[1]"});
  }
  SUBCASE("a simple polygon of 2000 vertices is accepted (every pair of edges tested)") {
    Json v = Json::array();
    const double pi = std::acos(-1.0);
    for (int k = 0; k < 2000; ++k)
      v.push_back({0.05 + 0.05 * std::cos(2 * pi * k / 2000), 0.05 + 0.05 * std::sin(2 * pi * k / 2000)});
    s["bodies"][0]["vertices"] = v;
    expect_valid(s);
  }
}
