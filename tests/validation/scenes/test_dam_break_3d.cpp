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
// The same slab against DualSPHysics 5.4 on the same set-up at the same spacing (docs/peers.md,
// "3-D dam break"; its front and heights, reduced by scripts/peer_dam_break.py, are
// tests/data/reference/dualsphysics_dam_break_3d_dp10mm.csv): the front, and the column's height
// at x = 0.05 m, within one spacing over the same range of T. DualSPHysics's own front moves by up to
// 0.47 dl, and its column height by 0.38 dl, when its spacing is halved. Its heights over the surge
// are not compared: its surge rides 1.3 dp above the floor (its boundary's gap; the same water
// per unit width as wcmps's, docs/peers.md).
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
constexpr Real column_gauge = 0.05;              // in the column, half way to the dam [m]

using Series = std::vector<std::pair<Real, Real>>;  // (T, value)
struct Fronts {
  Series front, column;  // the front, and the height at column_gauge
};

// The height at gauge xg of one surface profile: the top of the highest column whose centre lies
// within dl of xg (columns [k dl, (k+1) dl) from the back wall; scripts/peer_dam_break.py), 0 if none.
Real gauge_height(const fs::path& profile, Real xg, Real dl) {
  const auto csv = wcmps::testing::read_csv(profile);
  const std::size_t x = csv.column("x"), h = csv.column("h");
  Real top = 0;
  for (const auto& r : csv.rows)
    if (std::abs(std::stod(r[x]) - xg) < dl) top = std::max(top, std::stod(r[h]));
  return top;
}

// The front L(T) of a run of `config` at spacing dl to T_end, and the column's height: (T, value)
// from front.csv's t and the surface profiles.
template <int D>
Fronts front_of(const char* config, Real dl) {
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
  Fronts f;
  for (const auto& r : csv.rows) f.front.emplace_back(std::stod(r[t]) * std::sqrt(2 * g / L), std::stod(r[front]));
  const auto index = wcmps::testing::read_csv(out / "profiles" / "index.csv");
  const std::size_t file = index.column("file"), ti = index.column("t");
  for (const auto& r : index.rows)
    f.column.emplace_back(std::stod(r[ti]) * std::sqrt(2 * g / L),
                          gauge_height(out / "profiles" / r[file], column_gauge, dl));
  return f;
}

// DualSPHysics's series on the same set-up: (T, front) and (T, height at column_gauge).
Fronts peer_fronts() {
  const auto csv = wcmps::testing::read_csv(fs::path(WCMPS_SOURCE_DIR) / "tests/data/reference" /
                                            "dualsphysics_dam_break_3d_dp10mm.csv");
  const std::size_t T = csv.column("T"), front = csv.column("front"), column = csv.column("h_0.05");
  Fronts f;
  for (const auto& r : csv.rows) {
    f.front.emplace_back(std::stod(r[T]), std::stod(r[front]));
    f.column.emplace_back(std::stod(r[T]), std::stod(r[column]));
  }
  return f;
}

// The front at T, linear between the rows around it.
Real at(const Series& rows, Real T) {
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

TEST_CASE(
    "dam break 3-D: the slab's front follows the 2-D front, and DualSPHysics's front and column height, within one "
    "spacing") {
  const Real dl = 0.01;
  const Fronts slab_run = front_of<3>("dam_break_3d.json", dl);
  const auto& slab = slab_run.front;
  const auto flat = front_of<2>("dam_break.json", dl).front;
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

  const Fronts peer = peer_fronts();
  Real worst_front = 0, worst_column = 0;
  for (int k = 2; k <= 20; ++k) {
    const Real T = 0.1 * k, f = at(slab, T), fp = at(peer.front, T);
    const Real h = at(slab_run.column, T), hp = at(peer.column, T);
    CAPTURE(T);
    CAPTURE(f);
    CAPTURE(fp);
    CAPTURE(h);
    CAPTURE(hp);
    CHECK(std::abs(f - fp) <= dl);
    CHECK(std::abs(h - hp) <= dl);
    worst_front = std::max(worst_front, std::abs(f - fp));
    worst_column = std::max(worst_column, std::abs(h - hp));
  }
  MESSAGE("against DualSPHysics up to T = 2: front " << worst_front / dl << " dl, column height " << worst_column / dl
                                                     << " dl");
  // Nor that of two columns at rest: by T = 2 the column has fallen by more than a quarter.
  CHECK(at(slab_run.column, 2.0) < 0.75 * 2 * L);
}
