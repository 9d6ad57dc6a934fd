// End to end through the real driver: a tiny 2-D Newtonian tank (100 water + 198 wall
// particles, 142 steps, well under a second) and what it leaves in OUT; the run-length options;
// the informational commands; numerical failures (exit 3); user plugins on the search path.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"
#include "support/vtu_reader.hpp"
#include "wcmps/base/version.hpp"
#include "wcmps/plugin/fingerprint.hpp"
#include "wcmps/plugin/plugin_api.hpp"

namespace fs = std::filesystem;
using wcmps::testing::canonical_string;
using wcmps::testing::Csv;
using wcmps::testing::DriverOptions;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::read_csv;
using wcmps::testing::read_json;
using wcmps::testing::run_driver;
using wcmps::testing::test_scene;
using Json = nlohmann::ordered_json;

namespace {

constexpr std::size_t water_particles = 100;  // 10 x 10 at dl = 1 cm
// The tank's interior 0.2 x 0.2, open at the top, its walls every lattice point within r_e = 3.1 dl
// of a face, 3 layers: the floor (20 + 2 x 3) x 3, the two sides 3 x 20 each.
constexpr std::size_t wall_particles = 26 * 3 + 2 * 3 * 20;
constexpr double t_end = 0.02;
constexpr double output_interval = 0.005;

// One run of the tiny scene into tmp/out with the given extra arguments.
struct Run {
  OutputTestFolder tmp{"e2e"};
  fs::path out = tmp / "out";
  DriverResult result;
  std::vector<std::string> args;
  explicit Run(const std::vector<std::string>& extra, const fs::path& scene = test_scene("tiny_tank.json"),
               const DriverOptions& options = {}) {
    args = {"run", scene.string(), "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    // One thread unless the test asks: OpenMP's spinning threads crawl on a busy 2-core machine.
    if (std::find(extra.begin(), extra.end(), "--threads") == extra.end()) args.insert(args.end(), {"--threads", "1"});
    result = run_driver(args, options);
  }
};

double number(const std::string& cell) { return std::stod(cell); }

// The t column of diagnostics.csv.
std::vector<double> diagnostics_times(const Csv& csv) {
  std::vector<double> t;
  for (const auto& row : csv.rows) t.push_back(number(row[csv.column("t")]));
  return t;
}

// The tiny scene with a user plugin folder linked next to it, at tmp/scene.json.
fs::path scene_with_plugin_folder(const OutputTestFolder& tmp, const std::string& plugin_stem, const Json& rheology) {
  fs::create_directory_symlink(wcmps::testing::test_plugin_dir(plugin_stem), tmp / "my_plugins");
  Json scene = read_json(test_scene("tiny_tank.json"));
  scene["plugin_paths"] = Json::array({"my_plugins"});
  scene["phases"][0]["rheology"] = rheology;
  wcmps::testing::write_json(tmp / "scene.json", scene);
  return tmp / "scene.json";
}

}  // namespace

TEST_CASE("driver end to end: the run exits 0 and resolved_scene.json holds every default and the run record") {
  const Run run({"--threads", "1", "--quiet"});
  CAPTURE(run.result.err);
  REQUIRE(run.result.exit_code == 0);
  CHECK(run.result.err.empty());
  const Json r = read_json(run.out / "resolved_scene.json");
  // Defaults the scene file does not give.
  CHECK(r["gravity"] == Json::array({0.0, -9.81}));
  CHECK(r["time"]["cfl"] == 0.2);
  CHECK(r["time"]["dt_max"].is_null());
  CHECK(r["numerics"]["kernel"] == "spiky");
  CHECK(r["numerics"]["re_over_spacing"] == 3.1);
  CHECK(r["numerics"]["alpha"] == 0.5);
  CHECK(r["numerics"]["viscous_operator"] == "harmonic_mean");
  CHECK(r["numerics"]["sort_interval"] == 10);
  CHECK(r["numerics"]["eos"]["gamma"] == 7.0);
  CHECK(r["numerics"]["eos"]["clamp_negative_pressure"] == true);
  // Derived: c0 = 10 sqrt(2 g H), H = the water column's height (particle centres 0.005..0.095, plus dl).
  REQUIRE(r["numerics"]["eos"]["sound_speed"].is_number());
  CHECK(r["numerics"]["eos"]["sound_speed"].get<double>() ==
        doctest::Approx(10 * std::sqrt(2 * 9.81 * 0.1)).epsilon(1e-9));
  CHECK(r["numerics"]["re"].get<double>() == doctest::Approx(0.031));
  CHECK(r["numerics"]["n0"].get<double>() > 0);
  CHECK(r["output"]["interval"] == output_interval);
  CHECK(r["output"]["fields"] == Json::array({"all"}));
  CHECK(r["output"]["progress_interval_s"] == 5.0);
  CHECK(r["guards"]["max_pressure"].is_null());
  CHECK(r["guards"]["dt_min"] == 1e-12);
  CHECK(r["phases"][0]["kind"] == "fluid");
  CHECK(r["phases"][0]["rheology"]["model"] == "newtonian");
  CHECK(r["bodies"][0]["velocity"] == Json::array({0.0, 0.0}));
  CHECK(r["boundaries"][0]["slip"] == "no_slip");
  CHECK(r["boundaries"][0]["open_top"] == true);
  CHECK(r["plugin_paths"] == Json::array());

  // The run record.
  const Json& rec = r["run"];
  REQUIRE(rec.is_object());
  std::vector<std::string> argv{WCMPS_DRIVER_EXE};
  argv.insert(argv.end(), run.args.begin(), run.args.end());
  CHECK(rec["command_line"] == Json(argv));
  CHECK(rec["version"] == wcmps::version());
  CHECK(rec["git_revision"].is_string());
  CHECK(rec["threads"] == 1);
  CHECK(rec["phase_particles"] == water_particles);
  CHECK(rec["wall_particles"] == wall_particles);
  REQUIRE(rec["plugins_used"].is_array());
  std::set<std::string> names;
  for (const auto& p : rec["plugins_used"]) {
    names.insert(p["name"].get<std::string>());
    CHECK(p["version"] == "1.0.0");
    const fs::path path = p["path"].get<std::string>();
    CHECK(path.is_absolute());
    CHECK(fs::exists(path));
    CHECK(fs::equivalent(path, wcmps::testing::builtin_plugin(p["name"].get<std::string>())));
  }
  CHECK(names == std::set<std::string>{"newtonian", "wall"});  // periodic is loaded but not used
}

TEST_CASE("driver end to end: log.txt, and particles.pvd lists readable VTU files in time order") {
  const Run run({"--quiet"});
  REQUIRE(run.result.exit_code == 0);
  const std::string log = wcmps::testing::slurp(run.out / "log.txt");
  CHECK_FALSE(log.empty());
  WCMPS_CHECK_CONTAINS(log, "100 phase particles, 198 wall particles");
  WCMPS_CHECK_CONTAINS(log, "done:");
  WCMPS_CHECK_CONTAINS(log, "plugin newtonian 1.0.0 from ");

  const auto pvd = wcmps::testing::read_pvd(run.out / "particles.pvd");
  // Outputs at 0, every 5 ms (the first step at or past each multiple), and t_end: 5 in all.
  REQUIRE(pvd.size() == 5);
  CHECK(pvd.front().timestep == 0.0);
  CHECK(pvd.back().timestep == doctest::Approx(t_end).epsilon(1e-12));
  for (std::size_t i = 0; i < pvd.size(); ++i) {
    CAPTURE(i);
    CHECK(pvd[i].file == fmt::format("particles/particles_{:06d}.vtu", i));
    CHECK(fs::is_regular_file(run.out / pvd[i].file));
    if (i > 0) {
      CHECK(pvd[i].timestep > pvd[i - 1].timestep);
      CHECK(pvd[i].timestep >= output_interval * static_cast<double>(i) - 1e-12);
    }
  }
  // Nothing in particles/ that the PVD does not list.
  std::vector<std::string> listed;
  for (const auto& e : pvd) listed.push_back(fs::path(e.file).filename().string());
  CHECK(wcmps::testing::folder_entries(run.out / "particles") == listed);

  // Read the middle one back.
  const auto vtu = wcmps::testing::read_vtu(run.out / pvd[2].file);
  const std::size_t n = water_particles + wall_particles;
  CHECK(vtu.point_count == n);
  CHECK(vtu.time == pvd[2].timestep);
  CHECK(vtu.points.size() == 3 * n);
  for (const char* name : {"id", "phase", "velocity", "pressure", "number_density"}) {
    CAPTURE(name);
    REQUIRE(vtu.point_arrays.count(name) == 1);
    const auto& a = vtu.point_arrays.at(name);
    CHECK(a.values.size() == n * static_cast<std::size_t>(a.components));
  }
  CHECK(vtu.point_arrays.at("velocity").components >= 2);
  CHECK(vtu.point_arrays.at("pressure").components == 1);
  // ids are unique, the water is phase 0 and there are 100 of it.
  const auto& ids = vtu.point_arrays.at("id").integers;
  CHECK(std::set<std::int64_t>(ids.begin(), ids.end()).size() == n);
  const auto& phase = vtu.point_arrays.at("phase").integers;
  CHECK(static_cast<std::size_t>(std::count(phase.begin(), phase.end(), 0)) == water_particles);
  // The water has moved by now, and its pressure is positive somewhere (hydrostatic).
  const auto& p = vtu.point_arrays.at("pressure").values;
  CHECK(*std::max_element(p.begin(), p.end()) > 0);
  for (double v : vtu.point_arrays.at("velocity").values) CHECK(std::isfinite(v));
}

TEST_CASE("driver end to end: the CSV snapshot has the documented leading columns and phase names") {
  const Run run({"--quiet"});
  REQUIRE(run.result.exit_code == 0);
  const Csv csv = read_csv(run.out / "snapshots" / "snapshot_000000.csv");
  const std::vector<std::string> leading{"id", "phase", "x", "y", "vx", "vy", "pressure", "number_density"};
  REQUIRE(csv.header.size() >= leading.size());
  CHECK(std::vector<std::string>(csv.header.begin(), csv.header.begin() + 8) == leading);
  CHECK(csv.rows.size() == water_particles + wall_particles);
  std::size_t water = 0;
  for (const auto& row : csv.rows) {
    const std::string& ph = row[1];
    CHECK_FALSE(ph.empty());
    CHECK_FALSE(std::isdigit(static_cast<unsigned char>(ph[0])));  // a name, not an index
    if (ph == "water") ++water;
  }
  CHECK(water == water_particles);
  // At t = 0 the water is at rest.
  for (const auto& row : csv.rows)
    if (row[1] == "water") CHECK(number(row[4]) == 0.0);
  // One snapshot per output, like the VTU files.
  CHECK(wcmps::testing::folder_entries(run.out / "snapshots").size() == 5);
  CHECK(fs::is_regular_file(run.out / "snapshots" / "snapshot_000004.csv"));
}

TEST_CASE("driver end to end: diagnostics.csv counts DPC collisions only when the particle_collision hook runs") {
  const Run off({"--quiet"});
  const Run on({"--quiet", "--set", "hooks=[{\"model\":\"particle_collision\",\"distance\":1}]"});
  REQUIRE(off.result.exit_code == 0);
  REQUIRE(on.result.exit_code == 0);
  const Csv a = read_csv(off.out / "diagnostics.csv"), b = read_csv(on.out / "diagnostics.csv");
  // Without the hook the scene has no such figure: the column is not there.
  CHECK(std::find(a.header.begin(), a.header.end(), "collisions") == a.header.end());
  long previous = 0;
  for (const auto& row : b.rows) {
    const long n = std::stol(row[b.column("collisions")]);
    CHECK(n >= previous);  // a running count
    previous = n;
  }
  // The column settles under gravity onto the floor's ghosts: some pairs close in below dl.
  CHECK(previous > 0);
  const Json hooks = read_json(on.out / "resolved_scene.json")["hooks"];
  REQUIRE(hooks.size() == 1);
  CHECK(hooks[0]["model"] == "particle_collision");
  CHECK(hooks[0]["distance"] == 1.0);
  // The figure sits after the core's own (the last is max_wall_push_over_spacing), before the
  // solver's columns, as the core's own did.
  const auto at = std::find(b.header.begin(), b.header.end(), "collisions");
  REQUIRE(at != b.header.end());
  CHECK(*(at - 1) == "max_wall_push_over_spacing");
  CHECK(*(at + 1) == "cg_iterations_per_solve");
}

TEST_CASE("driver end to end: diagnostics.csv has the documented columns and one row per output") {
  const Run run({"--quiet"});
  REQUIRE(run.result.exit_code == 0);
  const Csv csv = read_csv(run.out / "diagnostics.csv");
  const std::vector<std::string> leading{
      "t", "step", "dt", "dt_limiter", "count_water", "kinetic_energy", "potential_energy", "max_speed"};
  REQUIRE(csv.header.size() > leading.size());
  CHECK(std::vector<std::string>(csv.header.begin(), csv.header.begin() + 8) == leading);
  CHECK(csv.header.back() == "wall_seconds");
  for (const char* c : {"mach", "max_density_error", "wall_crossings", "max_wall_push_over_spacing",
                        "cg_iterations_per_solve", "cg_max_residual"}) {
    CAPTURE(c);
    CHECK(std::find(csv.header.begin(), csv.header.end(), c) != csv.header.end());
  }
  const auto pvd = wcmps::testing::read_pvd(run.out / "particles.pvd");
  REQUIRE(csv.rows.size() == pvd.size());
  const auto times = diagnostics_times(csv);
  for (std::size_t i = 0; i < pvd.size(); ++i) CHECK(times[i] == pvd[i].timestep);  // exact: shortest round-trip text
  CHECK(times.back() == doctest::Approx(t_end).epsilon(1e-12));
  long previous_step = -1;
  for (const auto& row : csv.rows) {
    const long step = std::stol(row[csv.column("step")]);
    CHECK(step > previous_step);
    previous_step = step;
    CHECK(std::stoul(row[csv.column("count_water")]) == water_particles);
    CHECK(number(row[csv.column("kinetic_energy")]) >= 0);
    CHECK(number(row[csv.column("wall_seconds")]) >= 0);
  }
  CHECK(csv.rows.front()[csv.column("step")] == "0");
  CHECK(number(csv.rows.back()[csv.column("dt")]) > 0);
  CHECK(number(csv.rows.back()[csv.column("max_speed")]) > 0);  // the column has started to spread
  // Potential energy decreases as the column slumps.
  CHECK(number(csv.rows.back()[csv.column("potential_energy")]) <
        number(csv.rows.front()[csv.column("potential_energy")]));
}

TEST_CASE("driver end to end: a second run into the same folder needs --overwrite, which keeps foreign files") {
  Run run({"--quiet"});
  REQUIRE(run.result.exit_code == 0);
  const std::string first_resolved = wcmps::testing::slurp(run.out / "resolved_scene.json");
  const auto before = wcmps::testing::folder_entries(run.out);

  const DriverResult again = run_driver(run.args);
  CHECK(again.exit_code == 2);
  WCMPS_CHECK_CONTAINS(again.err, "is not empty");
  CHECK(wcmps::testing::folder_entries(run.out) == before);
  CHECK(wcmps::testing::slurp(run.out / "resolved_scene.json") == first_resolved);

  // --overwrite: the run's files are replaced, a file of the user's stays.
  wcmps::testing::write_text_file(run.out / "notes.txt", "mine\n");
  std::vector<std::string> args = run.args;
  args.insert(args.end(), {"--overwrite", "--max-steps", "2"});
  const DriverResult over = run_driver(args);
  CHECK(over.exit_code == 0);
  CHECK(wcmps::testing::slurp(run.out / "notes.txt") == "mine\n");
  const auto pvd = wcmps::testing::read_pvd(run.out / "particles.pvd");
  CHECK(pvd.size() == 2);  // t = 0 and the state after step 2: the earlier run's entries are gone
  CHECK(wcmps::testing::folder_entries(run.out / "particles").size() == 2);
  CHECK(read_csv(run.out / "diagnostics.csv").rows.size() == 2);
  CHECK(read_json(run.out / "resolved_scene.json")["run"]["command_line"].back() == "2");
}

TEST_CASE("driver end to end: --set time.t_end and --t-end shorten the run") {
  {
    const Run run({"--quiet", "--set", "time.t_end=0.006"});
    REQUIRE(run.result.exit_code == 0);
    const auto times = diagnostics_times(read_csv(run.out / "diagnostics.csv"));
    CHECK(times.back() == doctest::Approx(0.006).epsilon(1e-12));
    CHECK(read_json(run.out / "resolved_scene.json")["time"]["t_end"] == 0.006);
  }
  {
    const Run run({"--quiet", "--t-end", "0.007"});
    REQUIRE(run.result.exit_code == 0);
    const auto times = diagnostics_times(read_csv(run.out / "diagnostics.csv"));
    CHECK(times.back() == doctest::Approx(0.007).epsilon(1e-12));
    const auto pvd = wcmps::testing::read_pvd(run.out / "particles.pvd");
    CHECK(pvd.back().timestep == doctest::Approx(0.007).epsilon(1e-12));
  }
}

TEST_CASE("driver end to end: --max-steps 3 stops at step 3") {
  const Run run({"--quiet", "--max-steps", "3"});
  REQUIRE(run.result.exit_code == 0);
  const Csv csv = read_csv(run.out / "diagnostics.csv");
  REQUIRE(csv.rows.size() == 2);  // t = 0, then the final state
  CHECK(csv.rows.back()[csv.column("step")] == "3");
  CHECK(number(csv.rows.back()[csv.column("t")]) < t_end);
  CHECK(number(csv.rows.back()[csv.column("t")]) > 0);
  WCMPS_CHECK_CONTAINS(wcmps::testing::slurp(run.out / "log.txt"), "(max_steps)");
  // --max-steps 0: only the initial state.
  const Run zero({"--quiet", "--max-steps", "0"});
  REQUIRE(zero.result.exit_code == 0);
  CHECK(read_csv(zero.out / "diagnostics.csv").rows.size() == 1);
}

TEST_CASE("driver end to end: an unset output.interval is derived as t_end / 100") {
  const Run run({"--quiet", "--set", "output.interval=null", "--max-steps", "2"});
  REQUIRE(run.result.exit_code == 0);
  CHECK(read_json(run.out / "resolved_scene.json")["output"]["interval"].get<double>() == doctest::Approx(t_end / 100));
}

TEST_CASE("driver: --version prints the version, the plugin API and the OpenMP threads") {
  const DriverResult r = run_driver({"--version"});
  CHECK(r.exit_code == 0);
  WCMPS_CHECK_CONTAINS(r.out, std::string("wcmps ") + wcmps::version());
  WCMPS_CHECK_CONTAINS(r.out, "OpenMP threads");
  WCMPS_CHECK_CONTAINS(r.out, fmt::format("plugin API: {}", WCMPS_PLUGIN_API_VERSION));
  WCMPS_CHECK_CONTAINS(r.out, wcmps::host_build_fingerprint());
  const DriverResult help = run_driver({"--help"});
  CHECK(help.exit_code == 0);
  WCMPS_CHECK_CONTAINS(help.out, "usage:");
}

TEST_CASE("driver: plugins lists the models of the three kinds and plugins wall prints its parameter table") {
  const DriverResult r = run_driver({"plugins"});
  CHECK(r.exit_code == 0);
  for (const char* part : {"rheology models:", "effective_pressure models:", "boundary models:", "plugins loaded:",
                           "newtonian", "wall", "periodic"})
    WCMPS_CHECK_CONTAINS(r.out, part);
  // Every kind header comes before the models of the next one.
  CHECK(r.out.find("rheology models:") < r.out.find("newtonian"));
  CHECK(r.out.find("boundary models:") < r.out.find("  wall"));
  WCMPS_CHECK_CONTAINS(r.out, canonical_string(wcmps::testing::builtin_plugin("wall")));

  const DriverResult wall = run_driver({"plugins", "wall"});
  CHECK(wall.exit_code == 0);
  WCMPS_CHECK_CONTAINS(wall.out, "boundary model 'wall'");
  WCMPS_CHECK_CONTAINS(wall.out, "from plugin wall 1.0.0");
  for (const char* part :
       {"parameter", "default", "shape", "slip", "open_top", "layers", "(required)", "tank|box", "no_slip|free_slip"})
    WCMPS_CHECK_CONTAINS(wall.out, part);
  const DriverResult newtonian = run_driver({"plugins", "newtonian"});
  CHECK(newtonian.exit_code == 0);
  WCMPS_CHECK_CONTAINS(newtonian.out, "rheology model 'newtonian'");
  WCMPS_CHECK_CONTAINS(newtonian.out, "viscosity");
  WCMPS_CHECK_CONTAINS(newtonian.out, "Pa s");
}

TEST_CASE("driver: plugins with an unknown name exits 2 with the known models and a did-you-mean") {
  const DriverResult r = run_driver({"plugins", "nosuch"});
  CHECK(r.exit_code == 2);
  WCMPS_CHECK_CONTAINS(r.err, "no model named 'nosuch'");
  WCMPS_CHECK_CONTAINS(r.err,
                       "known models: artificial_viscosity, bingham, coulomb_wall_friction, gate, herschel_bulkley, "
                       "mu_i, newtonian, particle_collision, particle_shifting, periodic, smoothed_dynamic, static, "
                       "submerged_dynamic, "
                       "submerged_static, wall");
  const DriverResult near = run_driver({"plugins", "wal"});
  CHECK(near.exit_code == 2);
  WCMPS_CHECK_CONTAINS(near.err, "no model named 'wal' (did you mean 'wall'?)");
  const DriverResult two = run_driver({"plugins", "wall", "newtonian"});
  CHECK(two.exit_code == 2);
}

TEST_CASE(
    "driver: a pressure beyond guards.max_pressure exits 3 naming the cause and a particle and writes the failure "
    "state") {
  const Run run({"--quiet", "--set", "guards.max_pressure=1e-9"});
  CAPTURE(run.result.err);
  CHECK(run.result.exit_code == 3);
  WCMPS_CHECK_CONTAINS(run.result.err, "wcmps: numerical failure: ");
  WCMPS_CHECK_CONTAINS(run.result.err, "guards.max_pressure");
  WCMPS_CHECK_CONTAINS(run.result.err, "particle id ");
  const auto at = run.result.err.find("particle id ");
  REQUIRE(at != std::string::npos);
  CHECK(std::isdigit(static_cast<unsigned char>(run.result.err[at + 12])));
  const std::string log = wcmps::testing::slurp(run.out / "log.txt");
  WCMPS_CHECK_CONTAINS(log, "guards.max_pressure");
  WCMPS_CHECK_CONTAINS(log, "particle id ");
  // The state at failure: a VTU file, listed last in the PVD, and the diagnostics row.
  REQUIRE(fs::is_regular_file(run.out / "particles" / "particles_failure.vtu"));
  const auto vtu = wcmps::testing::read_vtu(run.out / "particles" / "particles_failure.vtu");
  CHECK(vtu.point_count == water_particles + wall_particles);
  const auto pvd = wcmps::testing::read_pvd(run.out / "particles.pvd");
  REQUIRE_FALSE(pvd.empty());
  CHECK(pvd.back().file == "particles/particles_failure.vtu");
  CHECK(vtu.time == pvd.back().timestep);
  CHECK(fs::is_regular_file(run.out / "snapshots" / "snapshot_failure.csv"));
  CHECK(diagnostics_times(read_csv(run.out / "diagnostics.csv")).back() == vtu.time);
}

TEST_CASE("driver: guards.dt_min above any time step exits 3 with a time-step collapse") {
  const Run run({"--quiet", "--set", "guards.dt_min=1"});
  CAPTURE(run.result.err);
  CHECK(run.result.exit_code == 3);
  WCMPS_CHECK_CONTAINS(run.result.err, "time-step collapse");
  WCMPS_CHECK_CONTAINS(run.result.err, "guards.dt_min");
  WCMPS_CHECK_CONTAINS(wcmps::testing::slurp(run.out / "log.txt"), "time-step collapse");
  CHECK(fs::is_regular_file(run.out / "particles" / "particles_failure.vtu"));
}

TEST_CASE("driver: a sound speed 100 times too low stops with exit 3 naming the limit and the sound speed to set") {
  // The tiny tank's derived c0 is about 14 m/s; at 0.14 m/s the column collapses at Mach >> 1.
  const Run run({"--quiet", "--set", "numerics.eos.sound_speed=0.14"});
  CAPTURE(run.result.err);
  CHECK(run.result.exit_code == 3);
  const bool mach = run.result.err.find("> guards.max_mach = 0.3") != std::string::npos;
  const bool density = run.result.err.find("> guards.max_density_error = 0.1") != std::string::npos;
  CHECK((mach || density));
  WCMPS_CHECK_CONTAINS(run.result.err, "raise numerics.eos.sound_speed (now c0 = 0.14 m/s) to at least ");
  CHECK(fs::is_regular_file(run.out / "particles" / "particles_failure.vtu"));
  // The limits are the scene's: raised far enough, the same run goes on (and warns).
  const Run lax({"--quiet", "--max-steps", "20", "--set", "numerics.eos.sound_speed=0.14", "--set",
                 "guards.max_mach=1e6", "--set", "guards.max_density_error=1e6"});
  CHECK(lax.result.exit_code == 0);
}

TEST_CASE("driver: the density warning repeats only when the error has grown by a quarter") {
  const Run run({"--set", "guards.warn_density_error=1e-7", "--set", "guards.warn_mach=1e-7"});
  REQUIRE(run.result.exit_code == 0);
  const std::string log = wcmps::testing::slurp(run.out / "log.txt");
  std::size_t warnings = 0;
  for (auto at = log.find("> guards.warn_density_error"); at != std::string::npos;
       at = log.find("> guards.warn_density_error", at + 1))
    ++warnings;
  // The run's largest density error, from the summary line.
  const auto at = log.find("max density error ");
  REQUIRE(at != std::string::npos);
  const double largest = std::stod(log.substr(at + 18));
  CAPTURE(largest);
  REQUIRE(largest > 1e-7);
  // Each warning is at least 1.25 times the one before, the first above 1e-7: at most
  // 1 + log(largest / 1e-7) / log(1.25) of them (the run has 142 steps).
  CHECK(warnings >= 1);
  CHECK(static_cast<double>(warnings) <= 1 + std::log(largest / 1e-7) / std::log(1.25));
  WCMPS_CHECK_CONTAINS(log, "> guards.warn_mach = 1e-07");
}

TEST_CASE("driver: a user plugin named by the scene's plugin_paths runs and is recorded in plugins_used") {
  const OutputTestFolder tmp("e2e_user_plugin");
  const fs::path scene =
      scene_with_plugin_folder(tmp, "user_rheology_plugin", Json{{"model", "user_constant"}, {"factor", 3}});
  // Run from another working directory: the plugin folder is relative to the scene file.
  const Run run({"--quiet", "--max-steps", "3"}, scene, DriverOptions{fs::temp_directory_path(), {}});
  CAPTURE(run.result.err);
  REQUIRE(run.result.exit_code == 0);
  const Json r = read_json(run.out / "resolved_scene.json");
  CHECK(r["phases"][0]["rheology"] ==
        Json{{"model", "user_constant"}, {"viscosity", 0.002}, {"factor", 3}, {"flavour", "plain"}});
  bool found = false;
  for (const auto& p : r["run"]["plugins_used"])
    if (p["name"] == "user_rheology") {
      found = true;
      CHECK(p["version"] == "2.3.4");
      CHECK(p["path"] == canonical_string(wcmps::testing::test_plugin("user_rheology_plugin")));
    }
  CHECK(found);
  REQUIRE(r["plugin_paths"].size() == 1);
  // The viscosity written is eta_0 * factor.
  const auto vtu = wcmps::testing::read_vtu(run.out / "particles" / "particles_000001.vtu");
  REQUIRE(vtu.point_arrays.count("viscosity") == 1);
  const auto& phase = vtu.point_arrays.at("phase").integers;
  const auto& eta = vtu.point_arrays.at("viscosity").values;
  for (std::size_t i = 0; i < vtu.point_count; ++i)
    if (phase[i] == 0) CHECK(eta[i] == doctest::Approx(0.006));
  // `wcmps plugins` does not see the scene's folder, but WCMPS_PLUGIN_PATH is searched.
  const DriverResult listed = run_driver(
      {"plugins", "user_constant"},
      DriverOptions{{}, {{"WCMPS_PLUGIN_PATH", wcmps::testing::test_plugin_dir("user_rheology_plugin").string()}}});
  CHECK(listed.exit_code == 0);
  WCMPS_CHECK_CONTAINS(listed.out, "rheology model 'user_constant'");
  WCMPS_CHECK_CONTAINS(listed.out, "factor");
  WCMPS_CHECK_CONTAINS(listed.out, "plain|fancy");
}

TEST_CASE("driver: a model in a plugin_paths folder shadows the built-in model of the same name") {
  const OutputTestFolder tmp("e2e_shadow");
  // The shadowing plugin with its manifest, as wcmps_add_plugin builds one: a copy, so that the
  // test plugin's own folder keeps none.
  const fs::path copy = tmp / "my_plugins" / "libshadow_rheology_plugin.so";
  fs::create_directories(copy.parent_path());
  fs::copy_file(wcmps::testing::test_plugin("shadow_rheology_plugin"), copy);
  REQUIRE(run_driver({"plugins", "--write-manifest", copy.string(), "--quiet"}).exit_code == 0);
  Json scene = read_json(test_scene("tiny_tank.json"));
  scene["plugin_paths"] = Json::array({"my_plugins"});
  scene["phases"][0]["rheology"] = Json{{"model", "newtonian"}, {"viscosity", 0.001}};
  wcmps::testing::write_json(tmp / "scene.json", scene);
  auto used = [](const fs::path& out) {
    const Json r = read_json(out / "resolved_scene.json");
    std::set<std::string> names;
    for (const auto& p : r["run"]["plugins_used"]) names.insert(p["name"].get<std::string>());
    return names;
  };
  const Run run({"--quiet", "--max-steps", "1"}, tmp / "scene.json");
  CAPTURE(run.result.err);
  REQUIRE(run.result.exit_code == 0);
  CHECK(used(run.out) == std::set<std::string>{"shadow_rheology", "wall"});
  // Without a manifest the plugin is opened only for names no manifest lists, so the built-in
  // newtonian is used and the plugin's file is not opened.
  const OutputTestFolder bare("e2e_shadow_bare");
  const fs::path bare_scene =
      scene_with_plugin_folder(bare, "shadow_rheology_plugin", Json{{"model", "newtonian"}, {"viscosity", 0.001}});
  const Run plain({"--quiet", "--max-steps", "1"}, bare_scene);
  CAPTURE(plain.result.err);
  REQUIRE(plain.result.exit_code == 0);
  CHECK(used(plain.out) == std::set<std::string>{"newtonian", "wall"});
  WCMPS_CHECK_NOT_CONTAINS(plain.result.err, "libshadow_rheology_plugin.so");
}

TEST_CASE("driver: an output folder that cannot be created exits 4 with an I/O failure") {
  // /dev/null is not a folder, whoever runs the test (root included).
  const DriverResult r = run_driver({"run", test_scene("tiny_tank.json").string(), "-o", "/dev/null/out", "--quiet"});
  CHECK(r.exit_code == 4);
  WCMPS_CHECK_CONTAINS(r.err, "wcmps: I/O failure: ");
  WCMPS_CHECK_CONTAINS(r.err, "/dev/null/out");
}

TEST_CASE("driver end to end: a granular scene writes the granular fields to VTU and CSV") {
  // The submerged bed: bingham with Drucker-Prager, submerged_dynamic, water and beads.
  const Run run({"--quiet", "--max-steps", "2", "--set", "output.interval=1e-9"},
                fs::path(WCMPS_SOURCE_DIR) / "configs" / "submerged_bed.json");
  REQUIRE(run.result.exit_code == 0);
  const std::vector<std::string> fields{"viscosity",    "strain_rate",     "effective_pressure",
                                        "yield_stress", "volume_fraction", "yielded"};
  const Csv csv = read_csv(run.out / "snapshots" / "snapshot_000002.csv");
  const auto vtu = wcmps::testing::read_vtu(run.out / "particles" / "particles_000002.vtu");
  for (const auto& f : fields) {
    CAPTURE(f);
    CHECK(std::find(csv.header.begin(), csv.header.end(), f) != csv.header.end());
    CHECK(vtu.point_arrays.count(f) == 1);
  }
  CHECK(vtu.point_arrays.at("yielded").type == "UInt8");
  // Deep in the bed at rest: grains nearly fully packed, unyielded, with a positive p' and tau_y.
  std::size_t deep = 0;
  for (const auto& row : csv.rows) {
    if (row[csv.column("phase")] != "beads" || number(row[csv.column("y")]) > 0.05) continue;
    ++deep;
    CHECK(number(row[csv.column("volume_fraction")]) > 0.9);
    CHECK(number(row[csv.column("yield_stress")]) >= 0.0);
    CHECK(number(row[csv.column("yielded")]) == 0.0);
  }
  CHECK(deep == 200);  // 20 columns x 10 rows below y = 0.05 m
  // The water is fluid: volume fraction 0 away from the bed, never yielded-flag-bearing NaNs.
  for (const auto& row : csv.rows)
    if (row[csv.column("phase")] == "water" && number(row[csv.column("y")]) > 0.13)
      CHECK(number(row[csv.column("volume_fraction")]) == 0.0);
}
