// No command writes outside its output folder (docs/robustness.md, "What a command writes"):
// `check`, `plugins`, `run`, `run --restart` and `sweep`, each started inside a tree that holds the
// scene, a sweep file and a user's files, with its OUT inside that tree. The tree is made
// read-only (where the test is not root, a write outside OUT then fails), and its manifest (every
// entry, size, time and content; folder_manifest.hpp) outside the OUTs must be the same after each
// command (which catches a write as root too).
#include <doctest/doctest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/folder_manifest.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::folder_manifest;
using wcmps::testing::manifest_difference;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;

TEST_CASE("output folder: check, plugins, run, run --restart and sweep write nothing outside their OUT") {
  const OutputTestFolder tmp("writes_inside_out");
  const fs::path tree = tmp / "tree", outs = tree / "outs";
  fs::create_directories(outs / "run");
  fs::create_directories(outs / "sweep");
  fs::copy_file(wcmps::testing::test_scene("tiny_collapse.json"), tree / "scene.json");
  wcmps::testing::write_text_file(tree / "notes.txt", "a user's notes\n");
  wcmps::testing::write_json(
      tree / "sweep.json",
      {{"scene", "scene.json"}, {"set", {{"output.checkpoint.at_end", true}}}, {"vary", {{"time.cfl", {0.2, 0.25}}}}});
  // The tree read-only but for the OUTs (the sweep file names its scene relative to itself).
  for (const fs::path& p : {tree / "scene.json", tree / "notes.txt", tree / "sweep.json"})
    fs::permissions(p, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
  fs::permissions(tree, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read | fs::perms::group_exec |
                            fs::perms::others_read | fs::perms::others_exec);
  const auto before = folder_manifest(tree, "outs");
  DriverOptions in_tree;
  in_tree.cwd = tree;
  in_tree.time_limit_s = 300;  // a sweep of two 10-step runs: seconds unloaded

  const std::vector<std::vector<std::string>> commands{
      {"check", "scene.json"},
      {"plugins"},
      {"plugins", "herschel_bulkley"},
      {"run", "scene.json", "-o", "outs/run", "--quiet", "--max-steps", "10", "--set", "output.checkpoint.at_end=true"},
      {"run", "scene.json", "-o", "outs/run", "--quiet", "--max-steps", "20", "--restart", "latest", "--set",
       "output.checkpoint.at_end=true"},
      {"sweep", "sweep.json", "--check"},
      {"sweep", "sweep.json", "-o", "outs/sweep", "--quiet", "--jobs", "1", "--threads", "1"}};
  for (const auto& args : commands) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    CAPTURE(line);
    const DriverResult r = run_driver(args, in_tree);
    CAPTURE(r.err);
    CHECK(r.exit_code == 0);
    const auto after = folder_manifest(tree, "outs");
    INFO(manifest_difference(before, after));
    CHECK(after == before);
  }
  // And the outs hold what the runs wrote.
  CHECK(fs::exists(tree / "outs" / "run" / "checkpoints" / "checkpoint_000020.wcp"));
  CHECK(fs::exists(tree / "outs" / "sweep" / "sweep.csv"));
  fs::permissions(tree, fs::perms::owner_all, fs::perm_options::add);
}
