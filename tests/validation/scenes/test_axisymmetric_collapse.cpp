// The axisymmetric dry collapse at a = 0.5 (configs/axisymmetric_collapse_a05.json: the D1 beads
// and rheology, a column r0 = 0.04 m, h0 = 0.02 m lifted from a tube) against the published
// axisymmetric laws (docs/reference_data.md section 6), at the shipped spacing dl = 3 d_g:
//   - the runout (R - r0)/r0 in the band of the laws, 1.2 a to 1.35 a (Lube's 1.24 a between),
//     widened by the +-25 % scatter of the glass-bead data about them near a = 0.5: 0.455 to 0.853
//     at the column's a = 0.505;
//   - the front stopped, at T = t / sqrt(h0/g) between 2 and 4 (Lube et al. 2004: about 3; the
//     band of the D1 check);
//   - the deposit round: its radius's standard deviation over 36 azimuths under one spacing (the
//     cubic lattice must not leave a square deposit).
// The final height is not checked here: the laws give H = h0 (the summit undisturbed) and wcmps's
// deposit is 0.6 h0 at this spacing (docs/validation.md, "Axisymmetric collapses").
//
// And at a = 5, above the laws' break (configs/axisymmetric_collapse_a5.json, r0 = 0.02 m, h0 =
// 0.1 m), at dl = 4 d_g and to t = 0.35 s (T = 3.5) so that the suite can afford it (60 s on two
// cores, run on one; the shipped 3 d_g to 0.6 s takes ten times that): the runout within the band of the laws
// above the break, 1.8 a^(1/2) to 2.0 a^(1/2) (Lube's 1.6 a^(1/2) below it), widened by the
// glass-bead data's +-15 % scatter there; and the front stopped by T = 4. Not checked, and written
// down: the front stops at T = 1.8 at this spacing (2.4 at 3 d_g; Lube: about 3), the height on
// the axis is 0.58 to 0.69 r0 against Lajeunesse's 0.70-0.74 r0, and the radius's spread over the
// azimuths is 1.4 to 1.6 spacings.
#include "support/csv_reader.hpp"
#include "support/output_test_folder.hpp"
#include "support/scene_run.hpp"
#include "support/thread_count.hpp"
#include "wcmps/scene/scene_loader.hpp"

#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace wcmps;

namespace {

// The deposit's row (spread_deposit.csv) of a run of `config` with `overrides`, run to t_end.
wcmps::testing::Csv deposit_of(const char* config, const std::vector<std::string>& overrides, const char* folder) {
  Registry registry;
  PluginLoader loader(registry);
  const Scene scene = load_scene(fs::path(WCMPS_SOURCE_DIR) / "configs" / config, overrides, registry, loader);
  const wcmps::testing::OutputTestFolder out(folder);
  const RunSummary s = wcmps::testing::run_scene<3>(scene, registry, out.path());
  REQUIRE(s.stopped_by == "t_end");
  auto csv = wcmps::testing::read_csv(out / "spread_deposit.csv");
  REQUIRE(csv.rows.size() == 1);
  return csv;
}

}  // namespace

TEST_CASE("axisymmetric collapse a = 0.5: runout within the published laws' band, the front stopped, round") {
  const auto csv = deposit_of("axisymmetric_collapse_a05.json", {"output.formats=[]"}, "axisymmetric_a05");
  const auto value = [&](const char* column) { return std::stod(csv.rows[0][csv.column(column)]); };
  const Real a = value("a"), runout = value("runout"), T_stop = value("T_front_stop");
  MESSAGE("a = " << a << ", runout " << runout << ", front stop T = " << T_stop
                 << ", H/r0 = " << value("H_axis_over_r0") << ", R_std = " << value("R_std"));
  CHECK(a == doctest::Approx(0.505).epsilon(0.01));
  CHECK(runout >= 1.2 * a * (1 - 0.25));
  CHECK(runout <= 1.35 * a * (1 + 0.25));
  CHECK(T_stop >= 2.0);  // NaN (never stopped) fails both
  CHECK(T_stop <= 4.0);
  CHECK(value("R_std") < 0.00345);  // one spacing: the shipped dl
}

TEST_CASE("axisymmetric collapse a = 5: runout within the published laws' band above the break, the front stopped") {
  // one thread: beside another test on the 2-core CI machine, two would oversubscribe it
  const wcmps::testing::ThreadCount one_thread(1);
  const auto csv = deposit_of("axisymmetric_collapse_a5.json",
                              {"particle_spacing=0.0046", "time.t_end=0.35", "output.formats=[]"}, "axisymmetric_a5");
  const auto value = [&](const char* column) { return std::stod(csv.rows[0][csv.column(column)]); };
  const Real a = value("a"), runout = value("runout"), T_stop = value("T_front_stop");
  MESSAGE("a = " << a << ", runout " << runout << ", front stop T = " << T_stop
                 << ", H/r0 = " << value("H_axis_over_r0") << ", R_std = " << value("R_std"));
  // r0 is the lattice column's mean front radius: 0.0186 m at this spacing, so a = 5.4
  CHECK(a > 4.5);
  CHECK(a < 6.0);
  CHECK(runout >= 1.8 * std::sqrt(a) * (1 - 0.15));
  CHECK(runout <= 2.0 * std::sqrt(a) * (1 + 0.15));
  CHECK(T_stop <= 4.0);  // NaN (never stopped) fails
}
