// Hostile or nonsensical run input through the real driver (docs/robustness.md, "A plugin
// folder is indexed, not opened", "Nonsense a single key cannot show"): a plugin folder holding a
// library that crashes when opened, physically meaningless scenes that once ran, and command-line
// or path errors that were reported as something else. Each bad input exits 2 with
// "wcmps: error: " naming the key or file and what was expected, and writes nothing.
#include <doctest/doctest.h>
#include <signal.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::canonical_string;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using Json = nlohmann::ordered_json;

namespace {

fs::path shipped(const std::string& name) { return fs::path(WCMPS_SOURCE_DIR) / "configs" / name; }

// A scene of built-in models only, quick to run: hydrostatic water in a tank.
const std::string builtin_scene = shipped("hydrostatic.json").string();
// The shipped submerged scene: water, beads with water as pore fluid, a wall with friction faces, a gate.
const std::string submerged = shipped("submerged_collapse_s1.json").string();

// The test plugin whose constructor aborts (tests/plugins/boom.cpp), and its folder.
const fs::path boom_dir = wcmps::testing::test_plugin_dir("boom");
const fs::path boom = wcmps::testing::test_plugin("boom");

DriverOptions with_env(const std::string& plugin_path, const fs::path& cwd = {}) {
  DriverOptions o;
  o.cwd = cwd;
  o.env = {{"WCMPS_PLUGIN_PATH", plugin_path}};
  return o;
}

// The bad-input contract: exit 2, stderr starting "wcmps: error: " and naming every part.
void expect_refused(const DriverResult& r, const std::vector<std::string>& parts) {
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  CHECK(r.err.rfind("wcmps: error: ", 0) == 0);
  CHECK(r.err.size() < 5000);
  for (const auto& p : parts) WCMPS_CHECK_CONTAINS(r.err, p);
}

// `wcmps check args...` refused.
void expect_check_refused(const std::vector<std::string>& args, const std::vector<std::string>& parts) {
  std::vector<std::string> all{"check"};
  all.insert(all.end(), args.begin(), args.end());
  expect_refused(run_driver(all), parts);
}

// `wcmps run args... -o OUT` refused, with OUT not created.
void expect_run_refused(const std::vector<std::string>& args, const std::vector<std::string>& parts,
                        const DriverOptions& options = {}) {
  const OutputTestFolder tmp("hostile_run");
  std::vector<std::string> all{"run"};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"-o", (tmp / "out").string(), "--threads", "1"});
  expect_refused(run_driver(all, options), parts);
  CHECK(tmp.entries().empty());
}

}  // namespace

// A plugin folder is indexed, not opened.

TEST_CASE("hostile run input: a crashing plugin without a manifest is not opened for a scene of built-in models") {
  REQUIRE(fs::is_regular_file(boom));
  REQUIRE_FALSE(fs::exists(boom_dir / "libboom.manifest.json"));  // the build writes none for test plugins
  const std::string in_scene = "plugin_paths=[\"" + boom_dir.string() + "\"]";
  SUBCASE("check") {
    const DriverResult env = run_driver({"check", builtin_scene}, with_env(boom_dir.string()));
    CAPTURE(env.err);
    CHECK(env.exit_code == 0);
    WCMPS_CHECK_NOT_CONTAINS(env.err, "libboom");
    const DriverResult set = run_driver({"check", builtin_scene, "--set", in_scene});
    CAPTURE(set.err);
    CHECK(set.exit_code == 0);
  }
  SUBCASE("run, two steps") {
    const OutputTestFolder tmp("hostile_boom_run");
    const DriverResult env = run_driver(
        {"run", builtin_scene, "-o", (tmp / "env").string(), "--max-steps", "2", "--threads", "1", "--quiet"},
        with_env(boom_dir.string()));
    CAPTURE(env.err);
    CHECK(env.exit_code == 0);
    WCMPS_CHECK_NOT_CONTAINS(env.err, "libboom");
    const DriverResult set = run_driver({"run", builtin_scene, "-o", (tmp / "set").string(), "--max-steps", "2",
                                         "--threads", "1", "--quiet", "--set", in_scene});
    CAPTURE(set.err);
    CHECK(set.exit_code == 0);
    CHECK(fs::exists(tmp / "set" / "resolved_scene.json"));
  }
  SUBCASE("plugins NAME of a built-in model") {
    const DriverResult r = run_driver({"plugins", "newtonian"}, with_env(boom_dir.string()));
    CAPTURE(r.err);
    CHECK(r.exit_code == 0);
    WCMPS_CHECK_CONTAINS(r.out, "rheology model 'newtonian'");
  }
}

TEST_CASE("hostile run input: a model no manifest lists opens the plugin without one, named before it crashes") {
  const OutputTestFolder tmp("hostile_boom_crash");  // the working directory: any core file lands here
  const std::string named = "wcmps: opening plugin " + canonical_string(boom) + " (no manifest)";
  const std::vector<std::string> unknown_model{"check", builtin_scene, "--set",
                                               "phases[0].rheology.model=user_constant"};
  const DriverResult env = run_driver(unknown_model, with_env(boom_dir.string(), tmp.path()));
  CHECK(env.exit_code == 128 + SIGABRT);
  WCMPS_CHECK_CONTAINS(env.err, named);
  std::vector<std::string> in_scene = unknown_model;
  in_scene.insert(in_scene.end(), {"--set", "plugin_paths=[\"" + boom_dir.string() + "\"]"});
  const DriverResult set = run_driver(in_scene, DriverOptions{tmp.path(), {}});
  CHECK(set.exit_code == 128 + SIGABRT);
  WCMPS_CHECK_CONTAINS(set.err, named);
  // The full list opens every plugin: the last line before the crash names the file.
  const DriverResult listed = run_driver({"plugins"}, with_env(boom_dir.string(), tmp.path()));
  CHECK(listed.exit_code == 128 + SIGABRT);
  WCMPS_CHECK_CONTAINS(listed.err, named);
}

// Nonsense that ran.

TEST_CASE("hostile run input: grains lighter than their pore fluid are refused, naming both densities") {
  expect_check_refused({submerged, "--set", "phases[1].grain_density=500"},
                       {"phases[1].grain_density: 500 kg/m^3 is less than the density of its pore fluid \"water\" "
                        "(phases[0].density = 1000 kg/m^3)"});
  // A bulk density given instead of grain_density and phi0.
  const OutputTestFolder tmp("hostile_light_grains");
  Json scene = wcmps::testing::read_json(submerged);
  scene["phases"][1].erase("grain_density");
  scene["phases"][1].erase("phi0");
  scene["phases"][1]["density"] = 900.0;
  wcmps::testing::write_json(tmp / "bulk.json", scene);
  expect_check_refused(
      {(tmp / "bulk.json").string()},
      {"phases[1].density: 900 kg/m^3 is less than the density of its pore fluid \"water\" (phases[0].density"});
  // As dense as the water (neutrally buoyant): accepted.
  const DriverResult equal = run_driver({"check", submerged, "--set", "phases[1].grain_density=1000"});
  CAPTURE(equal.err);
  CHECK(equal.exit_code == 0);
}

TEST_CASE("hostile run input: a gate moving down through the floor is refused, naming the key") {
  expect_check_refused(
      {submerged, "--set", "boundaries[1].path=[[0, 0, 0], [0.12, 0, -0.12]]"},
      {"boundaries[1].path[1]: moves the plate down through the floor (y = 0 m, domain.min): its "
       "lower face reaches y = -0.12 m; expected a motion that keeps the plate at or above the floor"});
  // Stopped by remove_after before it gets there: the offset at that time counts.
  expect_check_refused({submerged, "--set", "boundaries[1].path=[[0, 0, 0], [0.12, 0, -0.12]]", "--set",
                        "boundaries[1].remove_after=0.06"},
                       {"boundaries[1].path[1]: moves the plate down", " m by remove_after = 0.06 s"});
  const OutputTestFolder tmp("hostile_gate");
  Json scene = wcmps::testing::read_json(submerged);
  Json& gate = scene["boundaries"][1];
  gate.erase("path");
  gate["velocity"] = Json::array({0.0, -1.0});
  wcmps::testing::write_json(tmp / "down.json", scene);
  expect_check_refused({(tmp / "down.json").string()},
                       {"boundaries[1].velocity: moves the plate down through the floor", "by remove_after = 0.12 s"});
  // On the floor and moving down with no end: through it at once.
  gate.erase("remove_after");
  wcmps::testing::write_json(tmp / "sinking.json", scene);
  expect_check_refused({(tmp / "sinking.json").string()},
                       {"boundaries[1].velocity: moves the plate down through the floor (y = 0 m, domain.min): its "
                        "lower face is at y = 0 m when it starts down at start_time = 0 s"});
  // A plate above the floor moving down with no end: it reaches the floor only at some time the
  // run may not reach, so a warning with that time, not a refusal.
  gate["min"] = Json::array({0.098, 0.2});
  gate["max"] = Json::array({0.1044, 0.25});
  gate["velocity"] = Json::array({0.0, -0.1});
  wcmps::testing::write_json(tmp / "lowered.json", scene);
  const DriverResult warned = run_driver({"check", (tmp / "lowered.json").string()});
  CAPTURE(warned.err);
  CHECK(warned.exit_code == 0);
  WCMPS_CHECK_CONTAINS(warned.out,
                       "boundaries[1].velocity: the plate moves down at 0.1 m/s and reaches the floor "
                       "(y = 0 m) at t = 2 s");
  // Up, as shipped: neither.
  const DriverResult up = run_driver({"check", submerged});
  CHECK(up.exit_code == 0);
  WCMPS_CHECK_NOT_CONTAINS(up.out, "moves down");
}

TEST_CASE("hostile run input: a wall face named twice in friction_faces is refused, naming the face") {
  expect_check_refused(
      {submerged, "--set", "boundaries[0].friction_faces=[\"+x\", \"-x\", \"+x\"]"},
      {"boundaries[0].friction_faces[2]: face \"+x\" is named twice; expected each face at most once"});
}

// Messages that said something else.

TEST_CASE("hostile run input: --threads and --jobs past any integer say the number is out of range") {
  expect_run_refused({builtin_scene, "--threads", "99999999999"},
                     {"--threads 99999999999: the number is out of range; expected an integer from 1 to"});
  const OutputTestFolder tmp("hostile_jobs");
  wcmps::testing::write_json(tmp / "sweep.json", Json{{"scene", builtin_scene}, {"vary", {{"time.cfl", {0.1, 0.2}}}}});
  const DriverResult r = run_driver(
      {"sweep", (tmp / "sweep.json").string(), "-o", (tmp / "out").string(), "--jobs", "99999999999999999999"});
  expect_refused(r, {"--jobs 99999999999999999999: the number is out of range; expected an integer from 1 to"});
  CHECK_FALSE(fs::exists(tmp / "out"));
  // Not a number at all: what is accepted, not "a number".
  expect_run_refused({builtin_scene, "--threads", "1.5"}, {"--threads: expected an integer from 1 to", "found '1.5'"});
}

TEST_CASE("hostile run input: a sweep whose scene is a folder or a device says so") {
  const OutputTestFolder tmp("hostile_sweep_scene");
  fs::create_directories(tmp / "scenes");
  auto refused = [&](const std::string& scene, const std::string& part) {
    wcmps::testing::write_json(tmp / "sweep.json", Json{{"scene", scene}, {"vary", {{"time.cfl", {0.1, 0.2}}}}});
    const DriverResult r = run_driver({"sweep", (tmp / "sweep.json").string(), "-o", (tmp / "out").string()});
    expect_refused(r, {"sweep.json: scene: ", part});
    WCMPS_CHECK_NOT_CONTAINS(r.err, "no such file");
    CHECK_FALSE(fs::exists(tmp / "out"));
  };
  refused("scenes", (tmp / "scenes").string() + ": is a folder; expected the base scene's file (JSON)");
  refused("/dev/zero", "/dev/zero: is not a regular file (a FIFO, a device or a socket)");
  // The scene itself, given to run: the same words (json_text.cpp).
  expect_run_refused({(tmp / "scenes").string()}, {": is a folder; expected a scene file (JSON)"});
  expect_run_refused({"/dev/zero"}, {"/dev/zero: is not a regular file"});
}

TEST_CASE("hostile run input: a WCMPS_PLUGIN_PATH entry that is a file says it is not a folder") {
  const OutputTestFolder tmp("hostile_env_path");
  wcmps::testing::write_json(tmp / "hostname", Json::object());
  const std::string file = (tmp / "hostname").string();
  const std::string part = "WCMPS_PLUGIN_PATH: " + file + " exists and is not a folder";
  expect_run_refused({builtin_scene}, {part}, with_env(file));
  expect_refused(run_driver({"check", builtin_scene}, with_env(file)), {part});
  expect_refused(run_driver({"plugins"}, with_env(file)), {part});
  // A folder that does not exist is still skipped, with a warning that says so.
  const DriverResult missing = run_driver({"check", builtin_scene}, with_env((tmp / "nowhere").string()));
  CHECK(missing.exit_code == 0);
}
