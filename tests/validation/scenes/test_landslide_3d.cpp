// The 3-D landslide (configs/landslide_3d.json: D1's beads and rheology released on a 35 deg slope
// of a height map, into a flat run-out), at dl = 10 mm so that the suite can afford it (460 grains,
// about 80 s on one thread; the shipped 5 mm is a command in docs/validation.md, "3-D landslide"):
//   - the terrain holds its grains: none lost, and no grain is put back out of the terrain by more
//     than a tenth of a spacing (a grain resting on the wall's face is put back by a small fraction
//     of a spacing each step; one that had gone through the face would be found deeper);
//   - the slide comes to rest: the kinetic energy at t_end under 1 % of its peak;
//   - it runs out onto the flat (its front past the bend's foot at x = 0.25 m) and stops before the
//     end wall at x = 0.8 m;
//   - the energy line: the centre of mass drops by at least mu_s = sin(22 deg) times its horizontal
//     travel. A Coulomb block at rest has dropped exactly mu times its travel; a granular mass with
//     the same friction dissipates more (it also shears inside), so it can travel no further. A
//     wall that lifted grains or a scheme that made energy would let the mass run beyond that line.
// Measured and not checked (docs/validation.md): the mass's travel angle is far above sin(22 deg),
// and a share of the grains stays on the 35 deg slope, steeper than the rheology's friction angle.
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

// The grains' centre of mass (equal masses), their largest x and their share with x below `x_slope`.
struct Mass {
  std::array<Real, 3> centre{0, 0, 0};
  Real front = -1e300;
  Real share_below = 0;
  std::size_t count = 0;
};

Mass mass_of(const fs::path& snapshot, Real x_slope) {
  const auto csv = wcmps::testing::read_csv(snapshot);
  const std::size_t phase = csv.column("phase"), cx = csv.column("x"), cy = csv.column("y"), cz = csv.column("z");
  Mass m;
  std::size_t below = 0;
  for (const auto& row : csv.rows) {
    if (row[phase] != "beads") continue;
    const Real x = std::stod(row[cx]);
    m.centre[0] += x;
    m.centre[1] += std::stod(row[cy]);
    m.centre[2] += std::stod(row[cz]);
    m.front = std::max(m.front, x);
    if (x < x_slope) ++below;
    ++m.count;
  }
  REQUIRE(m.count > 0);
  for (Real& c : m.centre) c /= static_cast<Real>(m.count);
  m.share_below = static_cast<Real>(below) / static_cast<Real>(m.count);
  return m;
}

}  // namespace

TEST_CASE("3-D landslide: the terrain holds the grains, the slide stops on the flat, within the energy line") {
  // one thread: beside another test on the 2-core CI machine, two would oversubscribe it
  const wcmps::testing::ThreadCount one_thread(1);
  Registry registry;
  PluginLoader loader(registry);
  const Real t_end = 0.8;
  const Scene scene =
      load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs" / "landslide_3d.json",
                 {"particle_spacing=0.01", "output.formats=[\"csv\"]", "output.interval=0.05"}, registry, loader);
  REQUIRE(scene.time.t_end == t_end);
  const wcmps::testing::OutputTestFolder out("landslide_3d");
  const RunSummary s = wcmps::testing::run_scene<3>(scene, registry, out.path());
  REQUIRE(s.stopped_by == "t_end");

  const auto diag = wcmps::testing::read_csv(out / "diagnostics.csv");
  REQUIRE(diag.rows.size() >= 2);
  const std::size_t count = diag.column("count_beads"), ke = diag.column("kinetic_energy"),
                    push = diag.column("max_wall_push_over_spacing");
  Real ke_peak = 0;
  for (const auto& row : diag.rows) {
    CHECK(row[count] == diag.rows.front()[count]);
    ke_peak = std::max(ke_peak, std::stod(row[ke]));
  }
  const Real push_max = std::stod(diag.rows.back()[push]), ke_end = std::stod(diag.rows.back()[ke]);

  const Mass start = mass_of(out / "snapshots" / "snapshot_000000.csv", 0.15);
  const Mass end = mass_of(out / "snapshots" / fmt::format("snapshot_{:06d}.csv", diag.rows.size() - 1), 0.15);
  const Real drop = start.centre[2] - end.centre[2];
  const Real travel = std::hypot(end.centre[0] - start.centre[0], end.centre[1] - start.centre[1]);
  const Real mu_s = std::sin(22.0 * std::numbers::pi / 180.0);  // the rheology's friction_law "sin"
  MESSAGE("grains " << end.count << ", largest push-back " << push_max << " dl, kinetic energy at t_end "
                    << ke_end / ke_peak << " of its peak, front at x = " << end.front << " m, centre of mass down "
                    << drop << " m over " << travel << " m (tan alpha " << drop / travel << ", mu_s " << mu_s
                    << "), share left on the slope " << end.share_below);

  CHECK(end.count == start.count);
  CHECK(push_max < 0.1);
  CHECK(ke_end < 0.01 * ke_peak);
  CHECK(end.front > 0.25);
  CHECK(end.front < 0.8);
  CHECK(travel > 0);
  CHECK(drop >= mu_s * travel);
}
