// Checkpoint and exact restart (docs/robustness.md, "Checkpoints"): 2N steps in one run equal N
// steps, a restart and N more, bit for bit, on 1 and 2 threads, for a Newtonian, a granular
// (implicit viscosity), a two-phase and a 3-D scene; a corrupt or mismatched checkpoint is refused, and
// `latest` falls back to the newest one that reads whole.
#include <doctest/doctest.h>
#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/csv_reader.hpp"
#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;

namespace {

std::string config(const std::string& name) { return (fs::path(WCMPS_SOURCE_DIR) / "configs" / name).string(); }

struct Case {
  std::string name, scene;
  std::vector<std::string> sets;
  int steps;  // N
};

std::vector<Case> cases() {
  return {{"Newtonian dam break", config("dam_break.json"), {"particle_spacing=0.01"}, 15},
          {"granular collapse, implicit viscosity", test_scene("tiny_collapse.json").string(), {}, 15},
          {"two-phase submerged collapse", config("submerged_collapse_s1.json"), {"particle_spacing=0.004"}, 8},
          // 3-D, r_e = 3.1 dl: the grid's narrower cells and clipped walk (numerics.cells_per_re 2).
          {"3-D dam break", config("dam_break_3d.json"), {"particle_spacing=0.01"}, 10}};
}

std::vector<std::string> run_args(const Case& c, const fs::path& out, int max_steps, int threads) {
  std::vector<std::string> a{"run",
                             c.scene,
                             "-o",
                             out.string(),
                             "--quiet",
                             "--threads",
                             std::to_string(threads),
                             "--max-steps",
                             std::to_string(max_steps),
                             "--set",
                             "output.formats=[\"csv\"]"};
  for (const auto& s : c.sets) a.insert(a.end(), {"--set", s});
  return a;
}

// The last CSV snapshot of a run: every particle's state, each double in its shortest exact text.
std::string last_snapshot(const fs::path& out) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(out / "snapshots")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  REQUIRE_FALSE(files.empty());
  return slurp(files.back());
}

}  // namespace

TEST_CASE("restart: N steps, a checkpoint, a restart and N more equal 2N steps bit for bit") {
  for (const Case& c : cases()) {
    for (const int threads : {1, 2}) {
      CAPTURE(c.name);
      CAPTURE(threads);
      const OutputTestFolder tmp("restart_exact");
      const fs::path whole = tmp / "whole", split = tmp / "split";
      const DriverResult a = run_driver(run_args(c, whole, 2 * c.steps, threads));
      REQUIRE(a.exit_code == 0);
      std::vector<std::string> first = run_args(c, split, c.steps, threads);
      first.insert(first.end(), {"--set", "output.checkpoint.at_end=true"});
      const DriverResult b = run_driver(first);
      CAPTURE(b.err);
      REQUIRE(b.exit_code == 0);
      REQUIRE(fs::exists(split / "checkpoints" / fmt::format("checkpoint_{:06d}.wcp", c.steps)));
      std::vector<std::string> second = run_args(c, split, 2 * c.steps, threads);
      second.insert(second.end(), {"--restart", "latest"});
      const DriverResult r = run_driver(second);
      CAPTURE(r.err);
      REQUIRE(r.exit_code == 0);
      CHECK(last_snapshot(whole) == last_snapshot(split));
      // The diagnostics of the last step agree too (time, step, dt and its limiter, counts, energies).
      const auto da = wcmps::testing::read_csv(whole / "diagnostics.csv"),
                 db = wcmps::testing::read_csv(split / "diagnostics.csv");
      for (const char* col : {"t", "step", "dt", "dt_limiter", "max_speed", "max_density_error"})
        CHECK(da.rows.back()[da.column(col)] == db.rows.back()[db.column(col)]);
      WCMPS_CHECK_CONTAINS(slurp(split / "log.txt"), "restarted from");
      WCMPS_CHECK_CONTAINS(slurp(split / "resolved_scene.json"), "restarted_from");
    }
  }
}

TEST_CASE("restart: a corrupt, truncated or foreign checkpoint is refused, and latest falls back") {
  const OutputTestFolder tmp("restart_refused");
  const fs::path out = tmp / "out";
  const Case c = cases()[1];
  auto first = run_args(c, out, 10, 1);
  first.insert(first.end(), {"--set", "output.checkpoint.at_end=true", "--set", "output.checkpoint.keep=3"});
  REQUIRE(run_driver(first).exit_code == 0);
  auto more = run_args(c, out, 20, 1);
  more.insert(more.end(),
              {"--restart", "latest", "--set", "output.checkpoint.at_end=true", "--set", "output.checkpoint.keep=3"});
  REQUIRE(run_driver(more).exit_code == 0);
  const fs::path older = out / "checkpoints" / "checkpoint_000010.wcp",
                 newer = out / "checkpoints" / "checkpoint_000020.wcp";
  REQUIRE(fs::exists(older));
  REQUIRE(fs::exists(newer));
  const std::string good = slurp(newer);

  auto restart = [&](const std::string& which, const std::vector<std::string>& extra = {}) {
    auto a = run_args(c, out, 30, 1);
    a.insert(a.end(), {"--restart", which});
    a.insert(a.end(), extra.begin(), extra.end());
    return run_driver(a);
  };
  auto refused = [&](const DriverResult& r, const std::string& part) {
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    WCMPS_CHECK_CONTAINS(r.err, part);
  };
  const std::string diagnostics = slurp(out / "diagnostics.csv");
  // A flipped byte: the checksum.
  std::string bad = good;
  bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x5a);
  wcmps::testing::write_text_file(newer, bad);
  refused(restart(newer.string()), "the checksum does not match");
  // Truncated, and not a checkpoint at all.
  wcmps::testing::write_text_file(newer, good.substr(0, good.size() / 3));
  refused(restart(newer.string()), "checkpoint_000020.wcp");
  wcmps::testing::write_text_file(tmp / "notes.wcp", "hello");
  refused(restart((tmp / "notes.wcp").string()), "not a wcmps checkpoint (no WCMPSCKP magic number)");
  CHECK(slurp(out / "diagnostics.csv") == diagnostics);  // nothing of the run was touched
  // latest: the truncated newest is skipped for the one before it.
  const DriverResult fallback = restart("latest");
  CAPTURE(fallback.err);
  CHECK(fallback.exit_code == 0);
  WCMPS_CHECK_CONTAINS(fallback.out, "skipping checkpoint");
  WCMPS_CHECK_CONTAINS(slurp(out / "log.txt"), "restarted from " + older.string());
  // Another scene: the first key that differs is named with both values.
  refused(restart("latest", {"--set", "phases[0].rheology.eta_0=2.0"}),
          "written for another scene: phases[0].rheology.eta_0 is 1.5 there, 2.0 here");
  // A longer end time is no other scene.
  const DriverResult longer = restart("latest", {"--set", "time.t_end=0.1"});
  CAPTURE(longer.err);
  CHECK(longer.exit_code == 0);
  // No checkpoint, no folder.
  refused(run_driver({"run", c.scene, "-o", (tmp / "none").string(), "--restart", "latest"}),
          "--restart: output folder");
}
