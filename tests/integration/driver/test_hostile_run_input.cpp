// Hostile or nonsensical run input through the real driver (issue «Reliability», items 7, 9 and
// 10; docs/robustness.md): a plugin folder holding a library that crashes when opened, physically
// meaningless scenes that once ran, and command-line or path errors that were reported as
// something else. Each bad input exits 2 with "wcmps: error: " naming the key or file and what
// was expected, and writes nothing.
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

// The test plugin whose constructor aborts (tests/plugins/boom.cpp), and its folder.
const fs::path boom_dir = wcmps::testing::test_plugin_dir("boom");
const fs::path boom = wcmps::testing::test_plugin("boom");

DriverOptions with_env(const std::string& plugin_path, const fs::path& cwd = {}) {
  DriverOptions o;
  o.cwd = cwd;
  o.env = {{"WCMPS_PLUGIN_PATH", plugin_path}};
  return o;
}

}  // namespace

// Item 7: a plugin folder is indexed, not opened.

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
