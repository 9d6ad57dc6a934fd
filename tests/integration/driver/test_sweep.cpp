// `wcmps sweep` (docs/sweep.md): a reduced sweep of the tiny collapse, its sweep.csv (a row per
// run, a failing run's row with its reason, the figures against the finest run), resumption (what
// finished is kept; an interrupted run continues from its checkpoint to the bits of a run never
// interrupted) and the refusal of a bad sweep file before any run starts.
#include <doctest/doctest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using nlohmann::ordered_json;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_csv;
using wcmps::testing::read_json;
using wcmps::testing::run_driver;
using wcmps::testing::slurp;
using wcmps::testing::test_scene;
using wcmps::testing::write_json;

namespace {

// sweep.csv as one map per run, by the run's name.
std::map<std::string, std::map<std::string, std::string>> sweep_rows(const fs::path& out) {
  const auto csv = read_csv(out / "sweep.csv");
  std::map<std::string, std::map<std::string, std::string>> rows;
  for (const auto& row : csv.rows) {
    REQUIRE(row.size() == csv.header.size());
    auto& r = rows[row[csv.column("name")]];
    for (std::size_t c = 0; c < row.size(); ++c) r[csv.header[c]] = row[c];
  }
  return rows;
}

double number(const std::string& text) { return std::strtod(text.c_str(), nullptr); }

// The collapse to t = 0.05 s with its front recorded: base (dl = 5 mm, 144 grains), a coarser
// one (7.5 mm, 64 grains) and a sound speed 100 times too low, which stops at its second step.
ordered_json reduced_sweep() {
  return {{"description", "reduced sweep of the test suite"},
          {"scene", test_scene("tiny_collapse.json").string()},
          {"set", {{"time.t_end", 0.05}, {"output.front", {{"phase", "beads"}, {"axis", "x"}}}}},
          {"vary", {{"particle_spacing", {0.005, 0.0075}}, {"numerics.eos.sound_speed", {0.12}}}}};
}

std::vector<std::string> sweep_args(const fs::path& file, const fs::path& out) {
  return {"sweep", file.string(), "-o", out.string(), "--jobs", "2", "--threads", "1", "--quiet"};
}

wcmps::testing::DriverOptions long_run() {
  wcmps::testing::DriverOptions o;
  o.time_limit_s = 300;  // a loaded machine
  return o;
}

bool matplotlib_available() { return std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0; }

}  // namespace

TEST_CASE("sweep: a row per run with its cost, the failing run's reason, the figures against the finest run") {
  const OutputTestFolder tmp("sweep_rows");
  const fs::path file = tmp / "sweep.json", out = tmp / "out";
  write_json(file, reduced_sweep());
  const auto r = run_driver(sweep_args(file, out), long_run());
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);  // a failed run is a row, not a failed sweep
  const auto rows = sweep_rows(out);
  REQUIRE(rows.size() == 3);
  const auto& base = rows.at("000_base");
  const auto& coarse = rows.at("001_particle_spacing=0.0075");
  const auto& slow = rows.at("002_sound_speed=0.12");

  CHECK(base.at("status") == "done");
  CHECK(base.at("reason") == "t_end");
  CHECK(number(base.at("phase_particles")) == 144);
  CHECK(number(coarse.at("phase_particles")) == 64);
  CHECK(number(base.at("t_reached")) == doctest::Approx(0.05));
  for (const auto* row : {&base, &coarse}) {
    CHECK(row->at("status") == "done");
    CHECK(number(row->at("wall_seconds")) > 0);
    CHECK(number(row->at("cpu_seconds")) > 0);
    CHECK(number(row->at("peak_rss_mb")) > 1);
    CHECK(number(row->at("steps")) > 10);
    CHECK(row->at("attempts") == "1");
  }
  // The sound speed too low: exit 3 with the run's own reason, its size and extent still given.
  CHECK(slow.at("status") == "failed");
  CHECK(slow.at("exit_code") == "3");
  WCMPS_CHECK_CONTAINS(slow.at("reason"), "raise numerics.eos.sound_speed");
  CHECK(number(slow.at("phase_particles")) == 144);
  CHECK(slow.at("error") == "nan");
  CHECK(slow.at("pareto") == "0");

  // The finest run is the base (most particles); the coarse run's figures against it are those of
  // the two runs' own deposit files.
  CHECK(number(base.at("runout_vs_finest")) == 0);
  CHECK(number(base.at("surface_rmse_vs_finest")) == 0);
  const auto deposit = [&](const std::string& run) {
    const auto d = read_csv(out / "runs" / run / "deposit.csv");
    REQUIRE(d.rows.size() == 1);
    return std::pair{number(d.rows[0][d.column("runout")]), number(d.rows[0][d.column("H")])};
  };
  const auto [runout_base, h_base] = deposit("000_base");
  const auto [runout_coarse, h_coarse] = deposit("001_particle_spacing=0.0075");
  CHECK(number(coarse.at("runout")) == doctest::Approx(runout_coarse).epsilon(1e-12));
  CHECK(number(coarse.at("runout_vs_finest")) ==
        doctest::Approx((runout_coarse - runout_base) / std::abs(runout_base)).epsilon(1e-9));
  CHECK(number(coarse.at("H_vs_finest")) == doctest::Approx((h_coarse - h_base) / std::abs(h_base)).epsilon(1e-9));
  CHECK(number(coarse.at("surface_rmse_vs_finest")) > 0);
  // The front of |runout against the finest| over wall time: the finest run (error 0) is on it.
  CHECK(base.at("pareto") == "1");
  CHECK(number(coarse.at("error")) == doctest::Approx(std::abs(number(coarse.at("runout_vs_finest")))));

  const std::string summary = slurp(out / "summary.md");
  WCMPS_CHECK_CONTAINS(summary, "compared with: `000_base` (144 phase particles)");
  WCMPS_CHECK_CONTAINS(summary, "`002_sound_speed=0.12`: failed (exit 3)");
  if (matplotlib_available())
    CHECK(fs::is_regular_file(out / "pareto.png"));
  else
    WCMPS_CHECK_CONTAINS(summary, "pareto.png not made");

  SUBCASE("run again on the same folder: every run is kept, none is run again") {
    const auto log_time = fs::last_write_time(out / "runs" / "000_base" / "log.txt");
    const auto again = run_driver(sweep_args(file, out), long_run());
    CAPTURE(again.err);
    CHECK(again.exit_code == 0);
    CHECK(fs::last_write_time(out / "runs" / "000_base" / "log.txt") == log_time);
    const auto rows_again = sweep_rows(out);
    CHECK(rows_again.at("000_base").at("attempts") == "1");
    CHECK(rows_again.at("002_sound_speed=0.12").at("status") == "failed");
    CHECK(rows_again.at("000_base").at("wall_seconds") == base.at("wall_seconds"));
  }
  SUBCASE("another sweep on the same folder is refused, and nothing there changes") {
    auto other = reduced_sweep();
    other["vary"]["particle_spacing"] = {0.006};
    const fs::path other_file = tmp / "other.json";
    write_json(other_file, other);
    const std::string before = slurp(out / "sweep.csv");
    const auto refused = run_driver(sweep_args(other_file, out));
    CHECK(refused.exit_code == 2);
    WCMPS_CHECK_CONTAINS(refused.err, "holds another sweep");
    WCMPS_CHECK_CONTAINS(refused.err, "001_particle_spacing=0.006");
    CHECK(slurp(out / "sweep.csv") == before);
  }
}

TEST_CASE("sweep: an interrupted run continues from its checkpoint to the same deposit as a run never stopped") {
  const OutputTestFolder tmp("sweep_resume");
  const fs::path file = tmp / "sweep.json", out = tmp / "out";
  const ordered_json sweep = {{"scene", test_scene("tiny_collapse.json").string()},
                              {"set", {{"time.t_end", 0.6}, {"output.front", {{"phase", "beads"}}}}},
                              {"runs", {{{"name", "long"}}}}};
  write_json(file, sweep);
  // The sweep in a process of ours, stopped by SIGTERM once its run has written its diagnostics.
  const pid_t pid = wcmps::testing::start_driver(sweep_args(file, out));
  const fs::path run = out / "runs" / "000_long";
  const auto start = std::chrono::steady_clock::now();
  while (!fs::exists(run / "diagnostics.csv") && std::chrono::steady_clock::now() - start < std::chrono::seconds(120))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the stepping
  ::kill(pid, SIGTERM);
  int status = 0;
  REQUIRE(::waitpid(pid, &status, 0) == pid);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 143);
  const auto record = read_json(out / "runs" / "000_long.json");
  CHECK(record["status"] == "interrupted");
  CHECK(sweep_rows(out).at("000_long").at("status") == "interrupted");
  bool checkpoint = false;
  for (const auto& e : fs::directory_iterator(run / "checkpoints"))
    checkpoint = checkpoint || e.path().extension() == ".wcp";
  REQUIRE(checkpoint);

  const auto resumed = run_driver(sweep_args(file, out), long_run());
  CAPTURE(resumed.err);
  REQUIRE(resumed.exit_code == 0);
  const auto row = sweep_rows(out).at("000_long");
  CHECK(row.at("status") == "done");
  CHECK(row.at("attempts") == "2");
  WCMPS_CHECK_CONTAINS(slurp(out / "runs" / "000_long.console.txt") + slurp(run / "log.txt"), "restart");
  // The same run never interrupted: the same deposit, to the bit.
  const fs::path plain = tmp / "plain";
  const auto r =
      run_driver({"run", test_scene("tiny_collapse.json").string(), "-o", plain.string(), "--quiet", "--threads", "1",
                  "--set", "time.t_end=0.6", "--set", "output.front={\"phase\":\"beads\"}"},
                 long_run());
  REQUIRE(r.exit_code == 0);
  CHECK(slurp(run / "deposit.csv") == slurp(plain / "deposit.csv"));
}

TEST_CASE("sweep: a grid runs every combination, with the step limit of the sweep file") {
  const OutputTestFolder tmp("sweep_grid");
  const fs::path file = tmp / "sweep.json", out = tmp / "out";
  write_json(file, {{"scene", test_scene("tiny_collapse.json").string()},
                    {"max_steps", 3},
                    {"grid", {{"time.cfl", {0.1, 0.2}}, {"phases[0].rheology.m", {5, 50}}}}});
  const auto r = run_driver(sweep_args(file, out), long_run());
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const auto rows = sweep_rows(out);
  REQUIRE(rows.size() == 4);
  for (const char* name : {"000_cfl=0.1,m=5", "001_cfl=0.1,m=50", "002_cfl=0.2,m=5", "003_cfl=0.2,m=50"}) {
    CAPTURE(name);
    REQUIRE(rows.count(name) == 1);
    CHECK(rows.at(name).at("status") == "done");
    CHECK(rows.at(name).at("reason") == "max_steps");
    CHECK(rows.at(name).at("steps") == "3");
  }
  WCMPS_CHECK_CONTAINS(rows.at("002_cfl=0.2,m=5").at("overrides"), "time.cfl=0.2 phases[0].rheology.m=5");
}

// The order of the "started" and "finished" lines of a sweep's log: "s:NAME" and "f:NAME".
std::vector<std::string> start_and_finish_order(const fs::path& log) {
  std::vector<std::string> order;
  std::istringstream in(slurp(log));
  for (std::string line; std::getline(in, line);) {
    if (const auto at = line.find("sweep: "); at != std::string::npos) {
      const std::string rest = line.substr(at + 7);
      if (const auto end = rest.find(" started"); end != std::string::npos && rest.rfind("0", 0) == 0)
        order.push_back("s:" + rest.substr(0, end));
      if (const auto f = rest.find(" finished, "); f != std::string::npos) {
        const std::string after = rest.substr(rest.find("; ") + 2);
        order.push_back("f:" + after.substr(0, after.find(' ')));
      }
    }
  }
  return order;
}

TEST_CASE("sweep: --jobs runs side by side only what fits in the memory limit together") {
  // The tiny collapse is estimated at about 33 MiB (mostly the fixed part of the estimate): under
  // --max-memory 50M each run fits alone, two do not.
  const OutputTestFolder tmp("sweep_memory");
  const fs::path file = tmp / "sweep.json";
  write_json(file, {{"scene", test_scene("tiny_collapse.json").string()},
                    {"max_steps", 20},
                    {"runs", {{{"name", "a"}}, {{"name", "b"}, {"set", {{"time.cfl", 0.1}}}}}}});
  const auto check = run_driver({"check", test_scene("tiny_collapse.json").string()});
  REQUIRE(check.exit_code == 0);
  WCMPS_CHECK_CONTAINS(check.err, "MiB of memory");
  const double mib = number(check.err.substr(check.err.find("about ") + 6));
  REQUIRE(mib > 25.0);  // the limits below assume it: 50M holds one run, not two
  REQUIRE(mib < 50.0);

  const fs::path tight = tmp / "tight";
  auto args = sweep_args(file, tight);
  args.insert(args.end(), {"--max-memory", "50M"});
  const auto r = run_driver(args, long_run());
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const std::string log = slurp(tight / "sweep_log.txt");  // the console's lines too (on stdout)
  WCMPS_CHECK_CONTAINS(log, "--jobs 2: the 2 largest runs need about");
  WCMPS_CHECK_CONTAINS(log, "of --max-memory");
  CHECK(start_and_finish_order(tight / "sweep_log.txt") ==
        std::vector<std::string>{"s:000_a", "f:000_a", "s:001_b", "f:001_b"});
  const auto rows = sweep_rows(tight);
  REQUIRE(rows.size() == 2);
  for (const auto& entry : rows) {
    CAPTURE(entry.first);
    CHECK(entry.second.at("status") == "done");
  }

  const fs::path roomy = tmp / "roomy";
  args = sweep_args(file, roomy);
  args.insert(args.end(), {"--max-memory", "200M"});
  const auto both = run_driver(args, long_run());
  CAPTURE(both.err);
  REQUIRE(both.exit_code == 0);
  CHECK(slurp(roomy / "sweep_log.txt").find("largest runs need") == std::string::npos);
  const auto order = start_and_finish_order(roomy / "sweep_log.txt");
  REQUIRE(order.size() == 4);
  CHECK(order[0] == "s:000_a");
  CHECK(order[1] == "s:001_b");
}

TEST_CASE("sweep: a bad sweep file is refused before any run starts, naming the key's path") {
  const OutputTestFolder tmp("sweep_bad");
  const std::string scene = test_scene("tiny_collapse.json").string();
  const std::vector<std::pair<ordered_json, std::string>> cases{
      {{{"scene", scene}, {"vary", {{"phases[0].rheology.mm", {1}}}}}, "vary.phases[0].rheology.mm[0]"},
      {{{"scene", scene}, {"vary", {{"time.cfl", {0.1, -1}}}}}, "vary.time.cfl[1] (run 002_cfl=-1)"},
      {{{"scene", scene}, {"vary", {{"time.cfl", ordered_json::array()}}}},
       "vary.time.cfl: expected a non-empty array"},
      {{{"scene", scene}, {"runs", {{{"nam", "a"}}}}}, "runs[0].nam: unknown key"},
      {{{"scene", scene}, {"runs", {{{"name", "a"}}}}, {"grid", {{"time.cfl", {0.1}}}}}, "exactly one of"},
      {{{"scene", "missing.json"}, {"runs", {{{"name", "a"}}}}}, "scene: "},
      {{{"scene", scene}, {"runs", {{{"name", "a"}}}}, {"finest", "b"}}, "finest: no run is named 'b'"},
      {{{"scene", scene}, {"runs", {{{"name", "a"}}}}, {"reference", {{"runout", "x"}}}}, "reference.runout"},
      {{{"scene", scene}, {"vary", {{"time.cfl", {0.1}}}}, {"colour", 1}}, "colour: unknown key"},
      {{{"scene", scene}, {"runs", {{{"name", "a"}}}}, {"reference", {{"runnout", 1.0}}}},
       "reference.runnout: not a figure a run gives"},
      {{{"scene", scene}, {"runs", {{{"name", "a"}}}}, {"error", "runout_vs_finets"}},
       "error: 'runout_vs_finets' is not a figure of sweep.csv"},
      // Valid keys and values, refused by a plugin when the simulation is set up.
      {{{"scene", scene},
        {"runs",
         {{{"name", "a"}},
          {{"name", "b"},
           {"set",
            {{"boundaries[0].friction", 0.375},
             {"numerics.viscous_operator", "target_viscosity"},
             {"numerics.viscous_integration", "explicit"}}}}}}},
       "runs[1] (run 001_b): "},
      {{{"scene", scene},
        {"runs",
         {{{"name", "b"},
           {"set",
            {{"boundaries[0].friction", 0.375},
             {"numerics.viscous_operator", "target_viscosity"},
             {"numerics.viscous_integration", "explicit"}}}}}}},
       "a Coulomb wall needs numerics.viscous_operator"}};
  for (const auto& [doc, expected] : cases) {
    CAPTURE(doc.dump());
    const fs::path file = tmp / "bad.json", out = tmp / "out";
    write_json(file, doc);
    const auto r = run_driver(sweep_args(file, out));
    CHECK(r.exit_code == 2);
    WCMPS_CHECK_CONTAINS(r.err, "sweep file " + file.string());
    WCMPS_CHECK_CONTAINS(r.err, expected);
    CHECK_FALSE(fs::exists(out));  // nothing written
  }
}

TEST_CASE("sweep: every shipped sweep file checks, its runs listed (--check runs none)") {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(fs::path(WCMPS_SOURCE_DIR) / "configs" / "sweeps"))
    if (e.path().extension() == ".json") files.push_back(e.path());
  REQUIRE(files.size() >= 4);
  for (const fs::path& f : files) {
    CAPTURE(f.string());
    const auto r = run_driver({"sweep", f.string(), "--check"}, long_run());
    CAPTURE(r.err);
    CHECK(r.exit_code == 0);
    WCMPS_CHECK_CONTAINS(r.err, "valid");
    WCMPS_CHECK_CONTAINS(r.out, "000_");
    WCMPS_CHECK_CONTAINS(r.out, "--set");
  }
}
