// The run stage, the checkpoint and the output folder against hostile ground (docs/robustness.md,
// "Checkpoints", "One run per output folder", "Links in the output folder", "Resource limits"):
// each case is a reproduction of a fault found in a review, with the outcome it now gets.
#include <doctest/doctest.h>
#include <fmt/format.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/folder_manifest.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "wcmps/output/checkpoint_file.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::folder_manifest;
using wcmps::testing::manifest_difference;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;

namespace {

std::string config(const std::string& name) { return (fs::path(WCMPS_SOURCE_DIR) / "configs" / name).string(); }

// The tiny granular collapse (144 grains, implicit viscosity, CSV snapshots) for `steps` steps,
// with a checkpoint at the end.
std::vector<std::string> collapse(const fs::path& out, int steps, std::vector<std::string> extra = {}) {
  std::vector<std::string> a{"run",
                             test_scene("tiny_collapse.json").string(),
                             "-o",
                             out.string(),
                             "--quiet",
                             "--max-steps",
                             std::to_string(steps),
                             "--set",
                             "output.checkpoint.at_end=true",
                             "--set",
                             "output.interval=0.0005"};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

void refused(const DriverResult& r, const std::string& part) {
  CAPTURE(r.err);
  CHECK(r.exit_code == 2);
  WCMPS_CHECK_CONTAINS(r.err, "wcmps: error: ");
  WCMPS_CHECK_CONTAINS(r.err, part);
}

std::size_t count_files(const fs::path& dir, const std::string& part) {
  std::size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().filename().string().find(part) != std::string::npos) ++n;
  return n;
}

// Rewrites one section of a checkpoint with a valid checksum (a file a user may be handed).
void rewrite_section(const fs::path& file, const std::string& name, const std::function<void(std::string&)>& edit) {
  auto sections = wcmps::output::read_checkpoint_file(file);
  bool found = false;
  for (auto& s : sections)
    if (s.name == name) edit(s.bytes), found = true;
  REQUIRE_MESSAGE(found, "no section " << name);
  wcmps::output::write_checkpoint_file(file, sections);
}

}  // namespace

TEST_CASE("hostile run: an output interval that vanishes next to t ends, writing an output every step") {
  const OutputTestFolder tmp("hostile_interval");
  for (const std::string set : {"output.interval=1e-14", "output.interval=1e-12", "output.checkpoint.interval=1e-30",
                                "output.checkpoint.interval=5e-324"}) {
    CAPTURE(set);
    const fs::path out = tmp / ("out_" + std::to_string(std::hash<std::string>{}(set)));
    DriverOptions o;
    o.time_limit_s = 60;  // three steps of the hydrostatic column: well under a second unloaded
    const DriverResult r =
        run_driver({"run", config("hydrostatic.json"), "-o", out.string(), "--max-steps", "3", "--set", set}, o);
    CAPTURE(r.err);
    REQUIRE(r.exit_code == 0);
    if (set.starts_with("output.interval")) {
      WCMPS_CHECK_CONTAINS(r.out, "an output every step");
      CHECK(count_files(out / "particles", "particles_0") == 4);  // the initial state and one per step
    } else {
      CHECK(count_files(out / "checkpoints", "checkpoint_") == 2);  // one per step, the newest two kept
    }
  }
}

TEST_CASE("hostile run: a step hook named twice, or named again after the boundary that adds it, is refused") {
  const OutputTestFolder tmp("hostile_hooks");
  for (const auto& [hook, entry] :
       {std::pair{"particle_collision", "{\"model\":\"particle_collision\"}"},
        std::pair{"particle_shifting", "{\"model\":\"particle_shifting\"}"},
        std::pair{"artificial_viscosity", "{\"model\":\"artificial_viscosity\",\"alpha\":0.1}"}}) {
    const fs::path out = tmp / hook;
    const std::string twice = fmt::format("hooks=[{0},{0}]", entry);
    refused(run_driver({"run", config("hydrostatic.json"), "-o", out.string(), "--max-steps", "2", "--set", twice}),
            fmt::format("hooks[1].model: step hook \"{}\" is already in this run (hooks[0])", hook));
    CHECK_FALSE(fs::exists(out));
    // check says so too: it builds the run's models.
    refused(run_driver({"check", config("hydrostatic.json"), "--set", twice}), "is already in this run");
  }
  refused(run_driver({"check", test_scene("tiny_collapse.json").string(), "--set", "boundaries[0].friction=0.375",
                      "--set", "hooks=[{\"model\":\"coulomb_wall_friction\"}]"}),
          "hooks[0].model: step hook \"coulomb_wall_friction\" is already in this run (boundaries[0] asks for it)");
}

TEST_CASE("hostile run: a refused restart leaves every file of the output folder as it was") {
  const OutputTestFolder tmp("hostile_refused_restart");
  const fs::path out = tmp / "out";
  REQUIRE(run_driver(collapse(out, 6)).exit_code == 0);
  const fs::path cp = out / "checkpoints" / "checkpoint_000006.wcp";
  REQUIRE(fs::exists(cp));
  const std::string good = slurp(cp);
  const auto before = folder_manifest(out);
  auto restart = [&](const std::string& which, std::vector<std::string> extra = {}) {
    auto a = collapse(out, 12, std::move(extra));
    a.insert(a.end(), {"--restart", which});
    return run_driver(a);
  };
  auto unchanged = [&]() {
    const auto after = folder_manifest(out);
    INFO(manifest_difference(before, after));
    CHECK(after == before);
  };
  // The checksum, a truncation, another scene, a missing file, a folder, a foreign file.
  std::string flipped = good;
  flipped[flipped.size() / 2] = static_cast<char>(flipped[flipped.size() / 2] ^ 0x20);
  wcmps::testing::write_text_file(tmp / "flipped.wcp", flipped);
  refused(restart((tmp / "flipped.wcp").string()), "the checksum does not match");
  unchanged();
  wcmps::testing::write_text_file(tmp / "short.wcp", good.substr(0, good.size() / 2));
  refused(restart((tmp / "short.wcp").string()), "short.wcp");
  unchanged();
  refused(restart(cp.string(), {"--set", "phases[0].rheology.eta_0=2.0"}), "written for another scene");
  unchanged();
  refused(restart((tmp / "none.wcp").string()), "none.wcp: not found");
  unchanged();
  refused(restart(tmp.path().string()), "not a regular file");
  unchanged();
  // A valid checksum over content that does not fit: a phase index out of range.
  fs::copy_file(cp, tmp / "phase.wcp");
  rewrite_section(tmp / "phase.wcp", "field:phase", [](std::string& b) { b[0] = b[1] = b[2] = b[3] = '\xff'; });
  refused(restart((tmp / "phase.wcp").string()), "section 'field:phase': particle 0");
  unchanged();
  // The checkpoint of this folder's run, restarted into an empty folder: its outputs are not there.
  const fs::path empty = tmp / "empty";
  fs::create_directories(empty);
  auto into_empty = collapse(empty, 12);
  into_empty.insert(into_empty.end(), {"--restart", cp.string()});
  refused(run_driver(into_empty), "of the checkpoint's run is not in");
  CHECK(fs::is_empty(empty));
  // And the good checkpoint still continues the run.
  const DriverResult ok = restart("latest");
  CAPTURE(ok.err);
  CHECK(ok.exit_code == 0);
}

TEST_CASE("hostile run: a checkpoint's table named outside OUT, a 20 GB checkpoint, latest falls back") {
  const OutputTestFolder tmp("hostile_checkpoint");
  const fs::path out = tmp / "run" / "out";
  REQUIRE(run_driver(collapse(out, 4)).exit_code == 0);
  REQUIRE(run_driver(collapse(out, 8, {"--restart", "latest"})).exit_code == 0);
  const fs::path older = out / "checkpoints" / "checkpoint_000004.wcp",
                 newer = out / "checkpoints" / "checkpoint_000008.wcp";
  REQUIRE(fs::exists(older));
  REQUIRE(fs::exists(newer));
  auto restart = [&](const std::string& which) {
    auto a = collapse(out, 10);
    a.insert(a.end(), {"--restart", which});
    return run_driver(a);
  };
  // Table names that point outside OUT (absolute, ../..): refused, nothing written there.
  for (const std::string& name :
       {(tmp / "escaped.csv").string(), std::string("../../escaped.csv"), std::string("particles/../../escaped.csv")}) {
    CAPTURE(name);
    fs::copy_file(newer, tmp / "table.wcp", fs::copy_options::overwrite_existing);
    rewrite_section(tmp / "table.wcp", "run", [&](std::string& b) {
      auto run = nlohmann::json::parse(b);
      run["output"]["tables"][name] = run["output"]["tables"]["diagnostics.csv"];
      b = run.dump();
    });
    refused(restart((tmp / "table.wcp").string()), "is not a table a run writes");
    CHECK_FALSE(fs::exists(tmp / "escaped.csv"));
  }
  // A 20 GB sparse file: refused by its size at once, as a path; skipped for the older one as latest.
  const fs::path huge = out / "checkpoints" / "checkpoint_000009.wcp";
  {
    std::ofstream f(huge, std::ios::binary);
    f << "WCMPSCKP";
  }
  fs::resize_file(huge, std::uintmax_t{20} << 30);
  DriverOptions quick;
  quick.time_limit_s = 30;  // the whole file was still being read after 20 s; the size check reads none
  auto a = collapse(out, 10);
  a.insert(a.end(), {"--restart", huge.string()});
  const DriverResult as_path = run_driver(a, quick);
  refused(as_path, "more than the");
  CHECK(as_path.peak_rss_kib < 512 * 1024);
  fs::remove(newer);  // latest: the huge one is the newest, the one before it is older
  auto b = collapse(out, 10);
  b.insert(b.end(), {"--restart", "latest"});
  const DriverResult latest = run_driver(b, quick);
  CAPTURE(latest.err);
  CHECK(latest.exit_code == 0);
  WCMPS_CHECK_CONTAINS(latest.out, "skipping checkpoint");
  WCMPS_CHECK_CONTAINS(slurp(out / "log.txt"), "restarted from " + older.string());
  CHECK(latest.peak_rss_kib < 512 * 1024);
}

TEST_CASE("hostile run: a run file or subfolder of OUT that is a symbolic link is refused, its target untouched") {
  const OutputTestFolder tmp("hostile_links");
  const fs::path out = tmp / "out";
  REQUIRE(run_driver(collapse(out, 2)).exit_code == 0);
  wcmps::testing::write_text_file(tmp / "victim.txt", "the victim's text\n");
  fs::create_directories(tmp / "elsewhere");
  // log.txt -> ../victim.txt: --overwrite and --restart both refuse, naming the link.
  fs::remove(out / "log.txt");
  fs::create_symlink("../victim.txt", out / "log.txt");
  refused(run_driver(collapse(out, 2, {"--overwrite"})), (out / "log.txt").string());
  auto restart = collapse(out, 4);
  restart.insert(restart.end(), {"--restart", "latest"});
  refused(run_driver(restart), "symbolic link");
  CHECK(slurp(tmp / "victim.txt") == "the victim's text\n");
  fs::remove(out / "log.txt");
  // snapshots -> a folder elsewhere: the snapshots would have gone there.
  fs::rename(out / "snapshots", tmp / "old_snapshots");
  fs::create_directory_symlink(tmp / "elsewhere", out / "snapshots");
  refused(run_driver(collapse(out, 2, {"--overwrite"})), (out / "snapshots").string());
  CHECK(fs::is_empty(tmp / "elsewhere"));
  // The lock file as a link: refused as bad input, the link's target untouched.
  fs::remove(out / "snapshots");
  fs::rename(tmp / "old_snapshots", out / "snapshots");
  fs::remove(out / "run.lock");
  fs::create_symlink("../victim.txt", out / "run.lock");
  refused(run_driver(collapse(out, 2, {"--overwrite"})), "its lock file");
  CHECK(slurp(tmp / "victim.txt") == "the victim's text\n");
  fs::remove(out / "run.lock");
  // A link beside the run's files that is not one of them is the user's: the run goes on.
  fs::create_symlink("../victim.txt", out / "my_notes.txt");
  const DriverResult ok = run_driver(collapse(out, 2, {"--overwrite"}));
  CAPTURE(ok.err);
  CHECK(ok.exit_code == 0);
  CHECK(slurp(tmp / "victim.txt") == "the victim's text\n");
}

TEST_CASE("hostile run: a second run on an output folder that a run is writing is refused, naming the process") {
  const OutputTestFolder tmp("hostile_lock");
  const fs::path out = tmp / "out";
  REQUIRE(run_driver(collapse(out, 2)).exit_code == 0);
  // The first run continues from its checkpoint for many steps, in the background.
  auto longer = collapse(out, 1000000, {"--set", "time.t_end=100"});
  longer.insert(longer.end(), {"--restart", "latest"});
  const pid_t first = wcmps::testing::start_driver(longer);
  // It holds the lock once it has written its log's first line.
  const auto start = std::chrono::steady_clock::now();
  while (slurp(out / "log.txt").find("restarted from") == std::string::npos &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string log = slurp(out / "log.txt");
  refused(run_driver(collapse(out, 2, {"--overwrite"})), fmt::format("a run is writing it (process {}", first));
  auto again = collapse(out, 4);
  again.insert(again.end(), {"--restart", "latest"});
  refused(run_driver(again), "a run is writing it");
  ::kill(first, SIGTERM);
  int status = 0;
  ::waitpid(first, &status, 0);
  CHECK(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 128 + SIGTERM);
  // Both refusals left the first run's log whole: its own lines only, the last its stop.
  const std::string final_log = slurp(out / "log.txt");
  CHECK(final_log.rfind(log, 0) == 0);
  CHECK(final_log.find("a run is writing it") == std::string::npos);
  WCMPS_CHECK_CONTAINS(final_log, "stopped by SIGTERM");
  // Once it has ended, the folder is free again.
  const DriverResult after = run_driver(collapse(out, 2, {"--overwrite"}));
  CAPTURE(after.err);
  CHECK(after.exit_code == 0);
}

TEST_CASE("hostile run: past the file-size limit the run exits 4 with the cause, leaving no temporary file") {
  const OutputTestFolder tmp("hostile_fsize");
  const fs::path out = tmp / "out";
  DriverOptions o;
  o.file_size_limit = 100 * 1024;  // `ulimit -f 100`: the dam break's first VTU is larger
  const DriverResult r =
      run_driver({"run", config("dam_break.json"), "-o", out.string(), "--max-steps", "3", "--quiet"}, o);
  CAPTURE(r.err);
  CHECK(r.exit_code == 4);
  WCMPS_CHECK_CONTAINS(r.err, "wcmps: I/O failure: ");
  WCMPS_CHECK_CONTAINS(r.err, "File too large");
  WCMPS_CHECK_CONTAINS(slurp(out / "log.txt"), "File too large");
  CHECK(count_files(out, ".tmp.") == 0);
}

TEST_CASE("hostile run: a restart removes the temporary files a killed run left") {
  const OutputTestFolder tmp("hostile_stale_tmp");
  const fs::path out = tmp / "out";
  REQUIRE(run_driver(collapse(out, 2)).exit_code == 0);
  // What a SIGKILL during a write leaves: NAME.tmp.PID.N beside the files being written.
  for (const char* stale : {"diagnostics.csv.tmp.4242.0", "snapshots/snapshot_000009.csv.tmp.4242.1",
                            "checkpoints/checkpoint_000009.wcp.tmp.4242.2"})
    wcmps::testing::write_text_file(out / stale, "half a file");
  wcmps::testing::write_text_file(out / "my_data.tmp.txt", "a user's file");
  auto restart = collapse(out, 4);
  restart.insert(restart.end(), {"--restart", "latest"});
  const DriverResult r = run_driver(restart);
  CAPTURE(r.err);
  CHECK(r.exit_code == 0);
  CHECK(count_files(out, ".tmp.4242.") == 0);
  CHECK(fs::exists(out / "my_data.tmp.txt"));
}

TEST_CASE("hostile run: a second sweep on an output folder that a sweep is writing is refused") {
  const OutputTestFolder tmp("hostile_sweep_lock");
  const fs::path file = tmp / "sweep.json", out = tmp / "out";
  wcmps::testing::write_json(file, {{"scene", test_scene("tiny_collapse.json").string()},
                                    {"set", {{"time.t_end", 1000.0}}},
                                    {"runs", {{{"name", "long"}}}}});
  const pid_t first = wcmps::testing::start_driver({"sweep", file.string(), "-o", out.string(), "--quiet"});
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(out / "runs" / "000_long" / "diagnostics.csv") &&
         std::chrono::steady_clock::now() - start < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string plan = slurp(out / "sweep_plan.json");
  refused(run_driver({"sweep", file.string(), "-o", out.string(), "--quiet"}),
          fmt::format("a run is writing it (process {}", first));
  CHECK(slurp(out / "sweep_plan.json") == plan);
  ::kill(first, SIGTERM);
  int status = 0;
  ::waitpid(first, &status, 0);
  CHECK(WIFEXITED(status));
}
