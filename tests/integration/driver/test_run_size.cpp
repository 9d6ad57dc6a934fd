// Estimate before allocating (docs/robustness.md): the driver sizes a run from the scene before it
// generates anything, refuses one that cannot fit (exit 2, naming particle_spacing, the count, the
// estimate and the limit), and the estimate bounds what a run really takes.
#include <doctest/doctest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/driver_test_support.hpp"
#include "support/output_test_folder.hpp"
#include "support/plugin_test_support.hpp"

namespace fs = std::filesystem;
using wcmps::testing::DriverResult;
using wcmps::testing::OutputTestFolder;
using wcmps::testing::run_driver;
using Json = nlohmann::ordered_json;

namespace {

std::string config(const std::string& name) { return (fs::path(WCMPS_SOURCE_DIR) / "configs" / name).string(); }

// Runs a few steps of `scene` at `spacing`; returns the estimate (bytes) and the peak RSS (bytes).
std::pair<double, double> estimate_and_peak(const std::string& scene, const std::string& spacing,
                                            const std::string& integration) {
  const OutputTestFolder tmp("run_size");
  const fs::path out = tmp / "out";
  wcmps::testing::DriverOptions options;
  options.time_limit_s = 300;
  const DriverResult r =
      run_driver({"run", scene, "-o", out.string(), "--quiet", "--threads", "2", "--max-steps", "3", "--set",
                  "particle_spacing=" + spacing, "--set", "numerics.viscous_integration=" + integration},
                 options);
  CAPTURE(r.err);
  REQUIRE(r.exit_code == 0);
  const Json run = wcmps::testing::read_json(out / "resolved_scene.json").at("run");
  const double estimate = run.at("estimate").at("bytes").get<double>();
  const double phase = run.at("phase_particles").get<double>();
  CHECK(run.at("estimate").at("phase_particles").get<double>() == doctest::Approx(phase).epsilon(0.01));
  CHECK(run.at("estimate").at("wall_particles_at_most").get<double>() >= run.at("wall_particles").get<double>());
  return {estimate, 1024.0 * static_cast<double>(r.peak_rss_kib)};
}

}  // namespace

TEST_CASE("run size: the estimate bounds the peak memory of a run, within a factor of 4") {
  // A fluid scene with explicit and with implicit viscosity, and a granular one, at about 10^5 particles.
  struct Case {
    std::string scene, spacing, integration;
  };
  for (const auto& c : std::vector<Case>{{config("dam_break.json"), "0.0005", "auto"},
                                         {config("dam_break.json"), "0.0005", "implicit"},
                                         {config("dry_collapse_d1.json"), "0.0004", "auto"}}) {
    CAPTURE(c.scene);
    CAPTURE(c.integration);
    const auto [estimate, peak] = estimate_and_peak(c.scene, c.spacing, c.integration);
    CAPTURE(estimate);
    CAPTURE(peak);
    MESSAGE(c.scene << " (" << c.integration << "): estimate / peak RSS = " << estimate / peak);
    CHECK(peak <= estimate);
    CHECK(estimate <= 4 * peak);
  }
}

TEST_CASE("run size: a scene that cannot fit is refused before anything is generated") {
  const OutputTestFolder tmp("run_size_refused");
  const fs::path out = tmp / "out";
  auto refused = [&](const std::vector<std::string>& extra, const std::vector<std::string>& parts) {
    std::vector<std::string> args{"run", config("dam_break.json"), "-o", out.string()};
    args.insert(args.end(), extra.begin(), extra.end());
    const DriverResult r = run_driver(args);
    CAPTURE(r.err);
    CHECK(r.exit_code == 2);
    for (const auto& p : parts) WCMPS_CHECK_CONTAINS(r.err, p);
    CHECK(r.peak_rss_kib < 200 * 1024);  // nothing was allocated for the particles
    CHECK_FALSE(fs::exists(out));
  };
  // 1e8 particles: more than the machine has (once 10 GB were allocated before bad_alloc).
  refused({"--set", "particle_spacing=1e-5"},
          {"particle_spacing 1e-05 m: 2e+08 particles", "more than the", "this process may use"});
  // The limit given on the command line replaces the machine's.
  refused({"--set", "particle_spacing=0.0005", "--max-memory", "10M"},
          {"particle_spacing 0.0005 m: 8.82e+04 particles (8e+04 in the bodies",
           "more than the 10 MiB this process "
           "may use (--max-memory)"});
  // The neighbour grid's and the lattice's own limits, whatever the memory.
  refused({"--set", "particle_spacing=3.16e-6", "--max-memory", "1000T"},
          {"particle_spacing 3.16e-06 m: the neighbour grid would have 2.36e+09 cells"});
  refused({"--set", "particle_spacing=1e-8", "--max-memory", "1000T"},
          {"particle_spacing 1e-08 m: the domain is 5.4e+07 spacings long on one axis, more than the 1048576"});
  refused({"--max-memory", "10Q"}, {"--max-memory: expected a size such as 8G"});
}

TEST_CASE("run size: check prints the estimate") {
  const DriverResult r = run_driver({"check", config("dam_break.json")});
  CHECK(r.exit_code == 0);
  WCMPS_CHECK_CONTAINS(r.err, "estimated before generating: 3200 phase particles, at most 1657 wall particles");
}
