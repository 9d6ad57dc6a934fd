// The 3-D dam break (configs/dam_break_3d.json) is a 0.1 m slab of the 2-D one between free-slip
// side walls: in the continuum the two flows are the same, so the 3-D front must follow the 2-D
// front at the same spacing. Tolerance: one spacing, the front's own resolution (the foremost
// particle's centre plus dl/2); the 2-D front itself moves by up to 0.67 dl when its spacing is
// halved (scripts/front_compare.py). From T = t sqrt(2 g / L) = 0.2 to 2.0 every 0.1: later, at
// this spacing, the surge's tip is a jet a few particles thick and the 2-D front falls back by 3 to
// 5 spacings for a while, at a time that moves with the output interval, so a pointwise comparison
// there would compare the tracker's jumps, not the flows (the range was cut to 2.0 when runs to 2.5
// and 2.9 showed this; docs/validation.md). dl = 10 mm (L/10) so that the suite can afford it; the shipped scene is at 5 mm.
// docs/validation.md, "3-D dam break".
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

constexpr Real L = 0.1, g = 9.81, T_end = 2.05;  // a little past the last T compared

// The front L(T) of a run of `config` at spacing dl to T_end: (T, front) from front.csv's t.
template <int D>
std::vector<std::pair<Real, Real>> front_of(const char* config, Real dl) {
  Registry registry;
  PluginLoader loader(registry);
  const Real t_end = T_end / std::sqrt(2 * g / L);
  const Scene scene = load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs" / config,
                                 {fmt::format("particle_spacing={}", dl), fmt::format("time.t_end={}", t_end),
                                  "output.interval=0.004", "output.formats=[]"},
                                 registry, loader);
  const wcmps::testing::OutputTestFolder out("dam_break_3d");
  const RunSummary s = wcmps::testing::run_scene<D>(scene, registry, out.path());
  REQUIRE(s.stopped_by == "t_end");
  const auto csv = wcmps::testing::read_csv(out / "front.csv");
  const std::size_t t = csv.column("t"), front = csv.column("front");
  std::vector<std::pair<Real, Real>> rows;
  for (const auto& r : csv.rows) rows.emplace_back(std::stod(r[t]) * std::sqrt(2 * g / L), std::stod(r[front]));
  return rows;
}

// The front at T, linear between the rows around it.
Real at(const std::vector<std::pair<Real, Real>>& rows, Real T) {
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].first >= T) {
      const auto [T0, f0] = rows[k - 1];
      const auto [T1, f1] = rows[k];
      return f0 + (f1 - f0) * (T - T0) / (T1 - T0);
    }
  FAIL("no front at T = " << T);
  return 0;
}

}  // namespace

TEST_CASE("dam break 3-D: the slab's front follows the 2-D front within one spacing") {
  const Real dl = 0.01;
  const auto slab = front_of<3>("dam_break_3d.json", dl);
  const auto flat = front_of<2>("dam_break.json", dl);
  Real worst = 0;
  for (int k = 2; k <= 20; ++k) {
    const Real T = 0.1 * k, f3 = at(slab, T), f2 = at(flat, T);
    CAPTURE(T);
    CAPTURE(f3);
    CAPTURE(f2);
    CHECK(std::abs(f3 - f2) <= dl);
    worst = std::max(worst, std::abs(f3 - f2));
  }
  MESSAGE("largest |front 3-D - front 2-D| up to T = 2: " << worst / dl << " dl");
  // And the agreement is not that of two fronts at rest: by T = 2 the surge has run past 2.4 L.
  CHECK(at(slab, 2.0) > 2.4 * L);
}
