// --overwrite removes only the files a run writes (docs/robustness.md, "Overwriting an output
// folder"): a user's files in the folder and in every one of its subfolders stay, byte for byte.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/output/run_files.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;
using wcmps::testing::write_text_file;

TEST_CASE("overwrite: the earlier run's files go, a user's files in every output subfolder stay") {
  const OutputTestFolder tmp("overwrite_user_files");
  const fs::path out = tmp / "out";
  // tiny_collapse with a front recorder: particles/, snapshots/ and profiles/ are all written.
  const std::vector<std::string> run{
      "run",    test_scene("tiny_collapse.json").string(), "-o",    out.string(),
      "--set",  "output.formats=[\"vtu\",\"csv\"]",        "--set", "output.front={\"phase\":\"beads\"}",
      "--quiet"};
  REQUIRE(run_driver(run).exit_code == 0);
  REQUIRE(fs::exists(out / "profiles" / "index.csv"));
  REQUIRE(fs::exists(out / "snapshots" / "snapshot_000004.csv"));

  const std::vector<std::string> user_files{"notes.txt", "particles/my_render.png", "profiles/my_fit.py",
                                            "snapshots/mine.csv",
                                            // Near misses of the run's own names: not written by a run, so not removed.
                                            "particles/particles_12.vtu", "snapshots/snapshot_000001.csv.bak",
                                            "resolved_scene.json.tmp.x.1", "report/report.md", "checkpoints/README"};
  for (const auto& f : user_files) write_text_file(out / f, "mine: " + f + "\n");
  // What an earlier, longer run left: a later output of the series and a killed run's temporary file.
  write_text_file(out / "particles" / "particles_000099.vtu", "stale");
  write_text_file(out / "diagnostics.csv.tmp.4242.7", "stale");

  std::vector<std::string> again = run;
  again.insert(again.end(), {"--overwrite", "--max-steps", "2"});
  const DriverResult r = run_driver(again);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  for (const auto& f : user_files) {
    CAPTURE(f);
    CHECK(slurp(out / f) == "mine: " + f + "\n");
  }
  CHECK_FALSE(fs::exists(out / "particles" / "particles_000099.vtu"));
  CHECK_FALSE(fs::exists(out / "diagnostics.csv.tmp.4242.7"));
  CHECK_FALSE(fs::exists(out / "snapshots" / "snapshot_000004.csv"));  // the longer run's; this one wrote 2
  CHECK(fs::exists(out / "snapshots" / "snapshot_000001.csv"));
}

TEST_CASE("overwrite: which names are a run's files") {
  using wcmps::output::is_run_file;
  for (const char* f : {"resolved_scene.json",
                        "log.txt",
                        "particles.pvd",
                        "diagnostics.csv",
                        "front.csv",
                        "deposit.csv",
                        "profile.csv",
                        "profile_history.csv",
                        "profile_error.csv",
                        "profile_summary.json",
                        "particles/particles_000000.vtu",
                        "particles/particles_1234567.vtu",
                        "particles/particles_failure.vtu",
                        "snapshots/snapshot_000003.csv",
                        "snapshots/snapshot_failure.csv",
                        "profiles/surface_000010.csv",
                        "profiles/index.csv",
                        "checkpoints/checkpoint_000002.wcp",
                        "front.csv.tmp.123.0",
                        "particles/particles_000001.vtu.tmp.99.12"}) {
    CAPTURE(f);
    CHECK(is_run_file(f));
  }
  for (const char* f :
       {"notes.txt", "particles/my_render.png", "particles/particles_12.vtu", "particles/particles_00000a.vtu",
        "snapshots/snapshot_000001.csv.bak", "profiles/my_fit.py", "report/report.md", "front.csv.tmp.x.1",
        "front.csv.tmp.1", "a/b/c.csv", "particles/deeper/particles_000001.vtu", "index.csv", "snapshots/index.csv"}) {
    CAPTURE(f);
    CHECK_FALSE(is_run_file(f));
  }
}
