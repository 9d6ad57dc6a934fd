// Bad input through the real driver: every case exits 2 before anything is simulated, names the
// key path (or file, or --set assignment) and what was expected, and leaves no output folder.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/bad_run.hpp"
#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/plugin/plugin_api.hpp"

namespace fs = std::filesystem;
using wcmps::testing::bad_scene;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::expect_bad_run;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;
using Json = nlohmann::ordered_json;

namespace {

Json tiny() { return wcmps::testing::read_json(test_scene("tiny_tank.json")); }

}  // namespace

TEST_CASE("driver bad scene: an unknown top-level key lists the allowed keys") {
  expect_bad_run(bad_scene("unknown_top_level_key.json"), {},
                 {"unknown_top_level_key.json: solver: unknown key",
                  "the keys allowed here are: bodies, boundaries, description, dimension, domain"});
}

TEST_CASE("driver bad scene: a typo time.t_ned gets a did-you-mean t_end") {
  expect_bad_run(bad_scene("typo_t_ned.json"), {},
                 {"time.t_ned: unknown key (did you mean 't_end'?)", "the keys allowed here are: cfl, dt_max, t_end"});
}

TEST_CASE("driver bad scene: a string where a number is expected") {
  expect_bad_run(bad_scene("wrong_type_spacing.json"), {},
                 {"particle_spacing: expected a real number in (0, inf) [m], found \"0.01\""});
  expect_bad_run(bad_scene("wrong_type_viscosity.json"), {},
                 {"phases[0].rheology.viscosity: expected a real number in [0, inf) [Pa s], found \"thick\""});
}

TEST_CASE("driver bad scene: a negative particle spacing") {
  expect_bad_run(bad_scene("negative_spacing.json"), {},
                 {"particle_spacing: expected a real number in (0, inf) [m], found -0.01"});
}

TEST_CASE("driver bad scene: a missing required key") {
  expect_bad_run(bad_scene("missing_density.json"), {},
                 {"phases[0].density: missing required key", "expected a real number in (0, inf) [kg/m^3]"});
}

TEST_CASE("driver bad scene: malformed JSON names the line and the column") {
  expect_bad_run(bad_scene("malformed.json"), {}, {"malformed.json: malformed JSON", "line 5, column 10"});
}

TEST_CASE("driver bad scene: a number overflow 1e400") {
  expect_bad_run(bad_scene("number_overflow.json"), {}, {"number_overflow.json", "1e400", "overflow", "line "});
}

TEST_CASE("driver bad scene: a bad --set path") {
  const fs::path scene = test_scene("tiny_tank.json");
  expect_bad_run(scene, {"--set", "phases[3].density=1"}, {"--set phases[3].density", "'phases' has no element [3]"});
  expect_bad_run(scene, {"--set", "time..t_end=1"}, {"--set time..t_end", "is not a valid path element"});
  expect_bad_run(scene, {"--set", "time.t_end.x=1"}, {"'time.t_end' is not an object"});
  expect_bad_run(scene, {"--set", "time.t_end"}, {"--set time.t_end: expected PATH=VALUE"});
}

TEST_CASE("driver bad scene: a bad --set value") {
  const fs::path scene = test_scene("tiny_tank.json");
  expect_bad_run(scene, {"--set", "time.t_end={"}, {"--set time.t_end: value '{' is neither JSON nor a bare word"});
  // A bare word is a string: validation then names the key and the expected number.
  expect_bad_run(scene, {"--set", "time.t_end=soon"},
                 {"time.t_end: expected a real number in (0, inf) [s], found \"soon\""});
  expect_bad_run(scene, {"--set", "time.cfl=2"}, {"time.cfl: expected a real number in (0, 1] [-], found 2"});
}

TEST_CASE("driver bad scene: a --set that introduces an unknown key") {
  const fs::path scene = test_scene("tiny_tank.json");
  expect_bad_run(scene, {"--set", "numerics.kernal=spiky"}, {"numerics.kernal: unknown key (did you mean 'kernel'?)"});
  expect_bad_run(scene, {"--set", "solver.type=implicit"}, {"solver: unknown key"});
}

TEST_CASE("driver bad scene: a missing scene file") {
  const OutputTestFolder tmp("missing_scene");
  expect_bad_run(tmp / "no_such_scene.json", {}, {"no_such_scene.json: file not found"});
}

TEST_CASE("driver bad scene: an unknown rheology model lists the known models") {
  expect_bad_run(
      bad_scene("unknown_rheology.json"), {},
      {"phases[0].rheology.model: unknown rheology model 'carreau_yasuda'", "known rheology models: ", "newtonian"});
  // A near miss gets a did-you-mean.
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "phases[0].rheology.model=newtonain"},
                 {"unknown rheology model 'newtonain' (did you mean 'newtonian'?)"});
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "boundaries[0].model=walls"},
                 {"boundaries[0].model: unknown boundary model 'walls' (did you mean 'wall'?)",
                  "known boundary models: gate, periodic, wall"});
}

TEST_CASE("driver bad scene: a body naming a phase that does not exist") {
  expect_bad_run(bad_scene("unknown_body_phase.json"), {},
                 {"bodies[0].phase: no phase named \"sand\"", "phases: water"});
}

TEST_CASE("driver bad scene: an out-of-range CFL number") {
  expect_bad_run(bad_scene("cfl_out_of_range.json"), {}, {"time.cfl: expected a real number in (0, 1] [-], found 1.5"});
}

TEST_CASE("driver bad scene: a guard's warning level at or above its stop level") {
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "guards.warn_mach=0.5"},
                 {"guards.warn_mach: expected a level below guards.max_mach = 0.3, found 0.5"});
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "guards.max_density_error=0.01"},
                 {"guards.warn_density_error: expected a level below guards.max_density_error = 0.01, found 0.03"});
}

TEST_CASE("driver bad scene: a vector of the wrong length") {
  expect_bad_run(bad_scene("wrong_vector_length.json"), {},
                 {"domain.min: expected an array of 2 real numbers [m]", "(3 values)"});
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "gravity=[0,-9.81,0]"},
                 {"gravity: expected an array of 2 real numbers [m/s^2]"});
}

TEST_CASE("driver bad scene: a plugin_paths folder that does not exist") {
  expect_bad_run(bad_scene("missing_plugin_folder.json"), {},
                 {"plugin_paths[0]: folder",
                  (fs::path(WCMPS_TEST_DATA_DIR) / "bad_scenes" / "no_such_plugin_folder").string(), "does not exist"});
}

namespace {

// `wcmps run` of a scene whose model no manifest lists, so that the plugin without one in its
// search path is opened: named on stderr before it is opened, then refused (exit 2).
void expect_refused_plugin(const fs::path& scene, const std::vector<std::string>& extra,
                           const std::vector<std::string>& parts, const DriverOptions& options = {}) {
  const OutputTestFolder tmp("bad_plugin_run");
  std::vector<std::string> args{"run", scene.string(), "-o", (tmp / "out").string()};
  args.insert(args.end(), extra.begin(), extra.end());
  const DriverResult r = run_driver(args, options);
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("wcmps: opening plugin ", 0) == 0);
  WCMPS_CHECK_CONTAINS(r.err, "(no manifest)\nwcmps: error: ");
  for (const auto& p : parts) WCMPS_CHECK_CONTAINS(r.err, p);
  CHECK(tmp.entries().empty());
}

}  // namespace

TEST_CASE("driver bad scene: a plugin_paths folder holding a junk libjunk.so") {
  const OutputTestFolder tmp("junk_plugin");
  wcmps::testing::write_text_file(tmp / "plugins" / "libjunk.so", wcmps::testing::garbage_bytes());
  Json scene = tiny();
  scene["plugin_paths"] = Json::array({"plugins"});
  wcmps::testing::write_json(tmp / "scene.json", scene);
  // Opened only for a model no manifest lists (test_hostile_run_input.cpp: a built-in scene runs).
  scene["phases"][0]["rheology"] = Json{{"model", "user_constant"}};
  wcmps::testing::write_json(tmp / "user_scene.json", scene);
  expect_refused_plugin(tmp / "user_scene.json", {},
                        {"plugin ", (tmp / "plugins" / "libjunk.so").string(), "cannot be loaded"});
  // The same junk in a WCMPS_PLUGIN_PATH folder.
  expect_refused_plugin(test_scene("tiny_tank.json"), {"--set", "phases[0].rheology.model=user_constant"},
                        {"libjunk.so", "cannot be loaded"},
                        DriverOptions{{}, {{"WCMPS_PLUGIN_PATH", (tmp / "plugins").string()}}});
}

TEST_CASE("driver bad scene: a plugin for another API version in plugin_paths is refused naming both versions") {
  const OutputTestFolder tmp("bad_api_plugin");
  Json scene = tiny();
  scene["plugin_paths"] = Json::array({wcmps::testing::test_plugin_dir("bad_api_version_plugin").string()});
  scene["phases"][0]["rheology"] = Json{{"model", "user_constant"}};  // no manifest lists it: the plugin is opened
  wcmps::testing::write_json(tmp / "scene.json", scene);
  expect_refused_plugin(tmp / "scene.json", {},
                        {"libbad_api_version_plugin.so", "API version 999",
                         fmt::format("this wcmps has API version {}", WCMPS_PLUGIN_API_VERSION)});
}

TEST_CASE("driver bad scene: a typo in a model parameter and a choice") {
  expect_bad_run(bad_scene("wall_parameter_typo.json"), {},
                 {"boundaries[0].slipp: unknown key (did you mean 'slip'?)"});
  expect_bad_run(test_scene("tiny_tank.json"), {"--set", "numerics.kernel=spikey"},
                 {"numerics.kernel: expected one of: spiky, koshizuka, found \"spikey\" (did you mean 'spiky'?)"});
}

TEST_CASE("driver bad scene: a body reaching outside the domain is refused before anything is written") {
  // Found only when the particles are generated, still before the output folder is created.
  expect_bad_run(bad_scene("body_outside_domain.json"), {}, {"bodies[0]", "domain", "0.35"});
}

TEST_CASE("driver bad scene: a body outside the domain is named with its index and the domain") {
  expect_bad_run(bad_scene("body_outside_domain.json"), {}, {"bodies[0]", "expected", "domain"});
}

TEST_CASE("driver bad scene: a bad command line exits 2 with the usage") {
  const fs::path scene = test_scene("tiny_tank.json");
  expect_bad_run(scene, {"--threads", "0"}, {"--threads: expected an integer >= 1", "usage:"});
  expect_bad_run(scene, {"--max-steps", "three"},
                 {"--max-steps: expected an integer from 0 to 9223372036854775807, found 'three'"});
  expect_bad_run(scene, {"--t-end", "-1"}, {"--t-end: expected a time > 0 [s]"});
  expect_bad_run(scene, {"--frobnicate"}, {"unknown option '--frobnicate'"});
  expect_bad_run(scene, {"--log-level", "loud"},
                 {"--log-level: expected trace, debug, info, warn or error, found 'loud'"});
  const DriverResult r = run_driver({"run", scene.string()});
  CHECK(r.exit_code == 2);
  WCMPS_CHECK_CONTAINS(r.err, "run needs an output folder: -o OUT");
  const DriverResult none = run_driver({});
  CHECK(none.exit_code == 2);
  WCMPS_CHECK_CONTAINS(none.err, "no command given");
  const DriverResult unknown = run_driver({"simulate", scene.string()});
  CHECK(unknown.exit_code == 2);
  WCMPS_CHECK_CONTAINS(unknown.err, "unknown command 'simulate'");
}

TEST_CASE("driver: a non-empty output folder is refused without --overwrite and its files are untouched") {
  const OutputTestFolder tmp("nonempty_out");
  const fs::path out = tmp / "out";
  wcmps::testing::write_text_file(out / "sentinel.txt", "keep me\n");
  const DriverResult r = run_driver({"run", test_scene("tiny_tank.json").string(), "-o", out.string()});
  CHECK(r.exit_code == 2);
  WCMPS_CHECK_CONTAINS(r.err, out.string());
  WCMPS_CHECK_CONTAINS(r.err, "is not empty");
  WCMPS_CHECK_CONTAINS(r.err, "--overwrite");
  CHECK(wcmps::testing::folder_entries(out) == std::vector<std::string>{"sentinel.txt"});
  CHECK(wcmps::testing::slurp(out / "sentinel.txt") == "keep me\n");
  // An empty existing folder is fine for check_target, a file is not.
  wcmps::testing::write_text_file(tmp / "a_file", "data\n");
  const DriverResult f = run_driver({"run", test_scene("tiny_tank.json").string(), "-o", (tmp / "a_file").string()});
  CHECK(f.exit_code == 2);
  WCMPS_CHECK_CONTAINS(f.err, "exists and is not a folder");
  CHECK(wcmps::testing::slurp(tmp / "a_file") == "data\n");
  const DriverResult fo =
      run_driver({"run", test_scene("tiny_tank.json").string(), "-o", (tmp / "a_file").string(), "--overwrite"});
  CHECK(fo.exit_code == 2);
  CHECK(wcmps::testing::slurp(tmp / "a_file") == "data\n");
}

TEST_CASE("driver: a bad scene with --overwrite leaves the existing output folder untouched") {
  const OutputTestFolder tmp("overwrite_bad");
  const fs::path out = tmp / "out";
  wcmps::testing::write_text_file(out / "sentinel.txt", "keep me\n");
  // Files a run writes must survive too: nothing is removed before the scene is known to be good.
  wcmps::testing::write_text_file(out / "diagnostics.csv", "t\n0\n");
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"run", bad_scene("typo_t_ned.json").string(), "-o", out.string(), "--overwrite"},
           {"run", bad_scene("body_outside_domain.json").string(), "-o", out.string(), "--overwrite"},
           {"run", bad_scene("malformed.json").string(), "-o", out.string(), "--overwrite"},
           {"run", test_scene("tiny_tank.json").string(), "-o", out.string(), "--overwrite", "--set", "x=1"}}) {
    CAPTURE(args[1]);
    const DriverResult r = run_driver(args);
    CHECK(r.exit_code == 2);
    CHECK(wcmps::testing::folder_entries(out) == std::vector<std::string>{"diagnostics.csv", "sentinel.txt"});
    CHECK(wcmps::testing::slurp(out / "sentinel.txt") == "keep me\n");
    CHECK(wcmps::testing::slurp(out / "diagnostics.csv") == "t\n0\n");
  }
}

TEST_CASE("driver: check exits 0 on a good scene with the resolved scene on stdout, 2 on a bad one") {
  const OutputTestFolder tmp("check");
  const DriverOptions in_tmp{tmp.path(), {}};
  const DriverResult good =
      run_driver({"check", fs::path(WCMPS_SOURCE_DIR "/configs/hydrostatic.json").string()}, in_tmp);
  CHECK(good.exit_code == 0);
  CAPTURE(good.err);
  WCMPS_CHECK_CONTAINS(good.err, "hydrostatic.json: valid (");
  WCMPS_CHECK_CONTAINS(good.err, "phase particles");
  Json resolved;
  REQUIRE_NOTHROW(resolved = Json::parse(good.out));
  CHECK(resolved["dimension"] == 2);
  CHECK(resolved["time"]["cfl"].is_number());
  CHECK(resolved["numerics"]["kernel"].is_string());
  CHECK(resolved["numerics"]["eos"]["sound_speed"].is_number());  // derived and recorded
  CHECK(resolved["numerics"]["eos"]["sound_speed"].get<double>() > 0);
  CHECK(tmp.entries().empty());  // check writes nothing

  const DriverResult tiny_check = run_driver({"check", test_scene("tiny_tank.json").string()}, in_tmp);
  CHECK(tiny_check.exit_code == 0);
  WCMPS_CHECK_CONTAINS(tiny_check.err, "valid (100 phase particles, 198 wall particles)");

  for (const char* bad : {"typo_t_ned.json", "malformed.json", "unknown_rheology.json", "body_outside_domain.json"}) {
    CAPTURE(bad);
    const DriverResult r = run_driver({"check", bad_scene(bad).string()}, in_tmp);
    CHECK(r.exit_code == 2);
    WCMPS_CHECK_CONTAINS(r.err, "wcmps: error: ");
    WCMPS_CHECK_CONTAINS(r.err, bad);
    CHECK(r.out.empty());
  }
  const DriverResult set_bad =
      run_driver({"check", test_scene("tiny_tank.json").string(), "--set", "time.t_ned=1"}, in_tmp);
  CHECK(set_bad.exit_code == 2);
  WCMPS_CHECK_CONTAINS(set_bad.err, "time.t_ned: unknown key (did you mean 't_end'?)");
  CHECK(tmp.entries().empty());
}
