// The effective-pressure models of Sec. 3.2.1 (plugin libwcmps_effective_pressure.so, loaded
// through the real PluginLoader) on synthetic lattice beds against closed forms: static,
// smoothed_dynamic, submerged_static and submerged_dynamic; thread-count independence; the
// refusals of a scene that lacks what a model needs.
//
// The beds are periodic along the horizontal axes (no side walls: every column is complete) with
// 4 layers of wall ghosts below (enough to fill r_e = 3.1 dl) and, for the submerged ones, water
// above. Spiky kernel, n0 from the lattice (lattice_constants). phi_p is computed here by brute
// force from Eq. (vf).
#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "unit/effective_pressure/ep_test_support.hpp"

using wcmps::Index;
using wcmps::InputError;
using wcmps::Json;
using wcmps::ModelKind;
using wcmps::Real;
using wcmps::Vec;
using wcmps::testing::input_error_of;
using namespace wcmps::ep_test;

namespace {

constexpr Real re = re_over_dl * dl;

/// Every entry of a non-granular particle still holds the sentinel.
template <int D>
void check_untouched(const Bed<D>& bed, const std::vector<Real>& out) {
  int touched = 0, others = 0;
  for (std::size_t i = 0; i < bed.size(); ++i) {
    if (bed.granular(i)) continue;
    ++others;
    if (!(out[i] == sentinel)) ++touched;
  }
  CHECK(others > 0);
  CHECK(touched == 0);
}

/// Dry hydrostatic pressure in the bed and, linearly continued, in the ghosts below:
/// p = rho_b g (h_bed - y).
template <int D>
void set_dry_hydrostatic(Bed<D>& bed) {
  const Real rho_b = bulk_density(false);
  for (std::size_t i = 0; i < bed.size(); ++i) bed.ps->pressure()[i] = rho_b * g * (bed.h_bed - bed.y(i));
}

/// Submerged hydrostatic pressure: water p = rho_f g (H_w - y) above the bed; in the bed and the
/// ghosts p = rho_f g (H_w - h_bed) + rho_b g (h_bed - y).
template <int D>
void set_submerged_hydrostatic(Bed<D>& bed) {
  const Real rho_b = bulk_density(true);
  for (std::size_t i = 0; i < bed.size(); ++i) {
    const Real y = bed.y(i);
    bed.ps->pressure()[i] = bed.fluid(i) ? rho_f * g * (bed.h_water - y)
                                         : rho_f * g * (bed.h_water - bed.h_bed) + rho_b * g * (bed.h_bed - y);
  }
}

template <int D>
void check_static_on_lattice() {
  auto bed = lattice_bed<D>(12, 10, 0, false);
  bed->set_volume_fraction();
  set_dry_hydrostatic(*bed);  // not used by static: p' must not depend on it
  const std::vector<Real> out = evaluate<D>("static", *bed);
  const std::vector<Real> paper = evaluate<D>("static", *bed, Json{{"depth_from", "particle_centre"}});
  const Real rho_b = bulk_density(false);
  int checked = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    ++checked;
    // Eq. (h_i) on the lattice: the surface above i is the top of its own column; the material
    // ends dl/2 above that particle's centre.
    CHECK(out[i] == rho_b * g * ((bed->y_top - bed->y(i)) + dl / 2));
    CHECK(paper[i] == rho_b * g * (bed->y_top - bed->y(i)));
  }
  CHECK(checked == (D == 2 ? 120 : 1440));
  check_untouched(*bed, out);
}

}  // namespace

TEST_CASE("effective pressure: the plugin registers the four models and their required fields") {
  const auto names = registry().names(ModelKind::effective_pressure);
  CHECK(names == std::vector<std::string>{"smoothed_dynamic", "static", "submerged_dynamic", "submerged_static"});
  auto bed = lattice_bed<2>(12, 4, 2, true);
  for (const char* name : {"static", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    CHECK(make_model<2>(name, bed->scene)->fields().reads == std::vector<std::string>{"volume_fraction"});
  }
  CHECK(make_model<2>("smoothed_dynamic", bed->scene)->fields().reads.empty());
  const auto& sd = registry().find(ModelKind::effective_pressure, "smoothed_dynamic");
  REQUIRE(sd.parameters.find("normalisation") != nullptr);
  CHECK(sd.parameters.find("normalisation")->choices == std::vector<std::string>{"kernel_sum", "n0"});
  CHECK(*sd.parameters.find("normalisation")->default_value == "kernel_sum");
  CHECK_THROWS_AS(make_model<2>("smoothed_dynamic", bed->scene, Json{{"normalisation", "volume"}}), InputError);
  const auto& sub = registry().find(ModelKind::effective_pressure, "submerged_dynamic");
  REQUIRE(sub.parameters.find("normalisation") != nullptr);
  CHECK(*sub.parameters.find("normalisation")->default_value == "kernel_sum");
  for (const char* name : {"static", "submerged_static"}) {
    const auto& depth_from = *registry().find(ModelKind::effective_pressure, name).parameters.find("depth_from");
    CHECK(depth_from.choices == std::vector<std::string>{"material_top", "particle_centre"});
    CHECK(*depth_from.default_value == "material_top");
  }
}

TEST_CASE("effective pressure: static is rho_b g (y_top - y) on a dry lattice bed") {
  check_static_on_lattice<2>();
  check_static_on_lattice<3>();
}

TEST_CASE("effective pressure: static takes the surface where phi_p > 0.5") {
  // The top row made loose (phi_p = 0.5, not above 0.5): the surface drops one row; the loose row
  // sits above it, its centre dl/2 above the material's top (depth clamped at 0).
  auto bed = lattice_bed<2>(12, 10, 0, false);
  bed->set_volume_fraction();
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->y(i) == bed->y_top) bed->phi()[i] = 0.5;
  const std::vector<Real> out = evaluate<2>("static", *bed);
  const Real rho_b = bulk_density(false);
  const Real surface = bed->y_top - dl / 2;  // the top of the highest dense row
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    CHECK(out[i] == doctest::Approx(rho_b * g * std::max(Real(0), surface - bed->y(i))).epsilon(1e-12));
  }
}

TEST_CASE("effective pressure: smoothed_dynamic reproduces a constant pressure exactly") {
  // A constant field is reproduced by the kernel-sum normalisation wherever a neighbour exists,
  // the free surface included; by n0 only where the neighbourhood is complete (at least 3 rows,
  // floor(r_e / dl), below the top), and less near the surface.
  auto bed = lattice_bed<2>(12, 10, 0, false);
  const Real c = 12345.0;
  std::fill(bed->ps->pressure().begin(), bed->ps->pressure().end(), c);
  const std::vector<Real> ks = evaluate<2>("smoothed_dynamic", *bed);
  const std::vector<Real> n0 = evaluate<2>("smoothed_dynamic", *bed, Json{{"normalisation", "n0"}});
  int near_top = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    CHECK(std::abs(ks[i] - c) <= 1e-13 * c);
    if (bed->y_top - bed->y(i) > re - dl) {
      CHECK(std::abs(n0[i] - c) <= 1e-12 * c);
    } else {
      ++near_top;
      CHECK(n0[i] < c * (1 - 1e-6));  // missing neighbours above: sum W < n0 (by 1.5e-5 n0 or more)
    }
  }
  CHECK(near_top == 36);
  check_untouched(*bed, ks);
  check_untouched(*bed, n0);
}

TEST_CASE("effective pressure: smoothed_dynamic of a hydrostatic pressure in a dry bed") {
  // p = rho_b g (h_bed - y) in the bed and the ghosts. Where the neighbourhood is complete
  // vertically (>= 3 rows below the top) it is symmetric in y, so the normalised average of a
  // field linear in y is exact up to rounding. Within r_e of the free surface the neighbours lie
  // below i only: <p>_i = p(y_bar), y_bar the W-weighted mean height of the neighbours, so
  // 0 <= <p>_i - p(y_i) = rho_b g (y_i - y_bar) < rho_b g r_e.
  auto bed = lattice_bed<2>(12, 10, 0, false);
  set_dry_hydrostatic(*bed);
  const Real rho_b = bulk_density(false);
  const Real scale = rho_b * g * (bed->h_bed + 4 * dl);  // largest pressure in the set
  const std::vector<Real> ks = evaluate<2>("smoothed_dynamic", *bed);
  const std::vector<Real> n0 = evaluate<2>("smoothed_dynamic", *bed, Json{{"normalisation", "n0"}});
  int deep = 0, top_positive = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    const Real exact = rho_b * g * (bed->h_bed - bed->y(i));
    if (bed->y_top - bed->y(i) > re - dl) {
      ++deep;
      CHECK(std::abs(ks[i] - exact) <= 1e-12 * scale);
      CHECK(std::abs(n0[i] - exact) <= 1e-12 * scale);
    } else {
      CHECK(ks[i] - exact >= -1e-12 * scale);
      CHECK(ks[i] - exact < rho_b * g * re);
      if (ks[i] - exact > 1e-6 * rho_b * g * dl) ++top_positive;
      CHECK(n0[i] <= ks[i]);  // sum W <= n0 and p >= 0
    }
  }
  CHECK(deep == 84);
  CHECK(top_positive == 36);  // the bias at the free surface is real (not a vacuous bound)
}

TEST_CASE("effective pressure: smoothed_dynamic leaves out p_i itself and clamps at 0") {
  auto bed = lattice_bed<2>(12, 10, 0, false);
  set_dry_hydrostatic(*bed);
  const std::vector<Real> base = evaluate<2>("smoothed_dynamic", *bed);
  // A spike on one deep particle: its own p' is unchanged (j != i), its neighbours' are not.
  std::size_t spiked = 0;
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->y(i) == 4.5 * dl && bed->x(i)[0] == 5.5 * dl) spiked = i;
  REQUIRE(bed->granular(spiked));
  bed->ps->pressure()[spiked] = 1e12;
  const std::vector<Real> out = evaluate<2>("smoothed_dynamic", *bed);
  CHECK(out[spiked] == base[spiked]);
  int changed = 0;
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && out[i] > base[i] + 1e6) ++changed;
  CHECK(changed == 28);  // the lattice neighbours within r_e = 3.1 dl
  // Tension is clamped to 0, for both normalisations.
  std::fill(bed->ps->pressure().begin(), bed->ps->pressure().end(), -500.0);
  for (const char* norm : {"kernel_sum", "n0"}) {
    const std::vector<Real> neg = evaluate<2>("smoothed_dynamic", *bed, Json{{"normalisation", norm}});
    for (std::size_t i = 0; i < bed->size(); ++i)
      if (bed->granular(i)) CHECK(neg[i] == 0);
    check_untouched(*bed, neg);
  }
}

TEST_CASE("effective pressure: submerged_static is phi_g (rho_g - rho_f) g (h + dl/2)") {
  for (const int fluid_rows : {0, 6}) {
    CAPTURE(fluid_rows);
    auto bed = lattice_bed<2>(12, 10, fluid_rows, true);
    bed->set_volume_fraction();
    set_submerged_hydrostatic(*bed);
    const std::vector<Real> out = evaluate<2>("submerged_static", *bed);
    int below_one = 0;
    for (std::size_t i = 0; i < bed->size(); ++i) {
      if (!bed->granular(i)) continue;
      CAPTURE(bed->y(i));
      const Real phi_g = phi0 * bed->phi()[i];
      if (bed->phi()[i] < 0.99) ++below_one;
      CHECK(out[i] == doctest::Approx(phi_g * (rho_g - rho_f) * g * (bed->h_bed - bed->y(i))).epsilon(1e-13));
    }
    // phi_p < 1 near the top (free surface, or water neighbours): Delta rho follows phi_p,i.
    CHECK(below_one >= 12);
    check_untouched(*bed, out);
  }
}

TEST_CASE("effective pressure: submerged_dynamic removes the pore pressure of a hydrostatic submerged bed") {
  // p = rho_f g (H_w - h_bed) + rho_b g (h_bed - y) in the bed, rho_f g (H_w - y) in the water:
  // p' = phi_g (rho_g - rho_f) g (h_bed - y) with phi_g = phi0 phi_p,i.
  // The surface particle j (top row, y_j = h_bed - dl/2) gives p_s = p_j - rho_b g dl/2, the
  // interface pressure, exactly. Deeper than r_e - dl below the top the neighbourhood holds only
  // the bed's linear pressure (ghosts included) and is symmetric in y: exact up to rounding.
  // Within r_e of the interface the water neighbours j (above i) carry more than the bed's linear
  // law continued: p_f - p_lin = (rho_b - rho_f) g (y_j - h_bed), with 0 < y_j - h_bed < r_e - dl/2,
  // and they hold less than half the kernel weight (all lie above i), so
  //   0 <= p'_i - exact <= (Delta rho_i / rho_b) (rho_b - rho_f) g (r_e - dl/2) / 2.
  for (const int d : {2, 3}) {
    CAPTURE(d);
    auto run = [&](auto dim) {
      constexpr int D = decltype(dim)::value;
      auto bed = lattice_bed<D>(12, 10, 6, true);
      bed->set_volume_fraction();
      // Deep in the bed Eq. (vf) gives phi_p = 1; lower it in every other column of the lower
      // rows (still > 0.5, the surface stays), so that the check below sees Delta rho follow phi_p,i.
      for (std::size_t i = 0; i < bed->size(); ++i)
        if (bed->granular(i) && bed->y(i) < 5 * dl && std::fmod(bed->x(i)[0], 2 * dl) < dl) bed->phi()[i] *= 0.8;
      set_submerged_hydrostatic(*bed);
      const std::vector<Real> out = evaluate<D>("submerged_dynamic", *bed);
      const Real rho_b = bulk_density(true);
      const Real scale = rho_b * g * bed->h_water;
      int deep = 0, near = 0, biased = 0;
      for (std::size_t i = 0; i < bed->size(); ++i) {
        if (!bed->granular(i)) continue;
        CAPTURE(bed->y(i));
        const Real delta_rho = phi0 * bed->phi()[i] * (rho_g - rho_f);
        const Real exact = delta_rho * g * (bed->h_bed - bed->y(i));
        const Real err = out[i] - exact;
        if (bed->y_top - bed->y(i) > re - dl) {
          ++deep;
          CHECK(std::abs(err) <= 1e-12 * scale);
        } else {
          ++near;
          const Real bound = delta_rho / rho_b * (rho_b - rho_f) * g * (re - dl / 2) / 2;
          CHECK(err >= -1e-12 * scale);
          CHECK(err <= bound);
          if (err > 0.05 * bound) ++biased;
        }
      }
      const int columns = D == 2 ? 12 : 144;
      CHECK(deep == 7 * columns);
      CHECK(near == 3 * columns);
      CHECK(biased >= columns);  // the interface error is there (and inside the bound)
      check_untouched(*bed, out);
    };
    if (d == 2)
      run(std::integral_constant<int, 2>{});
    else
      run(std::integral_constant<int, 3>{});
  }
}

TEST_CASE("effective pressure: submerged_dynamic uses p_j of the surface particle and is 0 without one") {
  auto bed = lattice_bed<2>(12, 10, 6, true);
  // One column made loose (phi_p = 0.3 < 0.5): on the lattice nothing else is within reach of it
  // (the next columns are exactly dl away), so its particles have no surface particle: p' = 0.
  bed->set_volume_fraction();
  set_submerged_hydrostatic(*bed);
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->x(i)[0] == 3.5 * dl) bed->phi()[i] = 0.3;
  const std::vector<Real> base = evaluate<2>("submerged_dynamic", *bed);
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->x(i)[0] == 3.5 * dl) CHECK(base[i] == 0);
  // Raising the pressure of one column's top particle by q lowers p' of that column by
  // q Delta rho_i / rho_b (p_s goes up by q); the other columns only through <p>.
  std::size_t top = 0;
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->x(i)[0] == 8.5 * dl && bed->y(i) == bed->y_top) top = i;
  REQUIRE(bed->granular(top));
  const Real q = 100.0;
  bed->ps->pressure()[top] += q;
  const std::vector<Real> out = evaluate<2>("submerged_dynamic", *bed);
  const Real rho_b = bulk_density(true);
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i) || bed->x(i)[0] != 8.5 * dl || bed->y_top - bed->y(i) < re) continue;
    CAPTURE(bed->y(i));
    const Real ratio = phi0 * bed->phi()[i] * (rho_g - rho_f) / rho_b;
    CHECK(out[i] == doctest::Approx(base[i] - q * ratio).epsilon(1e-12));
  }
  // An interface pressure above <p>_i: p' would be negative, and is clamped to 0.
  bed->ps->pressure()[top] += 1e5;
  const std::vector<Real> clamped = evaluate<2>("submerged_dynamic", *bed);
  int zero = 0;
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->x(i)[0] == 8.5 * dl && bed->y_top - bed->y(i) >= re) zero += clamped[i] == 0 ? 1 : 0;
  CHECK(zero == 6);  // the rows 4 dl and more below the top
}

TEST_CASE("effective pressure: submerged_dynamic with hydrostatic pore pressure on a bed at rest") {
  // pore_pressure = hydrostatic: p'_i = phi_p,i (<p>_i - p_s - rho_f g (h_i + dl/2)). On the bed at
  // rest <p>_i - p_s = rho_b g (y_top + dl/2 - y_i) deep in the bed, so p' = phi_p,i (rho_b - rho_f)
  // g (h_bed - y_i), the same closed form as the paper's bulk ratio; near the interface the water
  // neighbours' excess (rho_b - rho_f) g (y_j - h_bed) over less than half the kernel weight gives
  //   0 <= p'_i - exact <= phi_p,i (rho_b - rho_f) g (r_e - dl/2) / 2.
  auto bed = lattice_bed<2>(12, 10, 6, true);
  bed->set_volume_fraction();
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (bed->granular(i) && bed->y(i) < 5 * dl && std::fmod(bed->x(i)[0], 2 * dl) < dl) bed->phi()[i] *= 0.8;
  set_submerged_hydrostatic(*bed);
  const std::vector<Real> out = evaluate<2>("submerged_dynamic", *bed, Json{{"pore_pressure", "hydrostatic"}});
  const std::vector<Real> paper = evaluate<2>("submerged_dynamic", *bed);
  const Real rho_b = bulk_density(true);
  const Real scale = rho_b * g * bed->h_water;
  int deep = 0, near = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    const Real exact = bed->phi()[i] * (rho_b - rho_f) * g * (bed->h_bed - bed->y(i));
    const Real err = out[i] - exact;
    if (bed->y_top - bed->y(i) > re - dl) {
      ++deep;
      CHECK(std::abs(err) <= 1e-12 * scale);
      CHECK(std::abs(out[i] - paper[i]) <= 1e-12 * scale);  // the two forms agree at rest
    } else {
      ++near;
      CHECK(err >= -1e-12 * scale);
      CHECK(err <= bed->phi()[i] * (rho_b - rho_f) * g * (re - dl / 2) / 2);
    }
  }
  CHECK(deep == 7 * 12);
  CHECK(near == 3 * 12);
  check_untouched(*bed, out);
}

TEST_CASE("effective pressure: submerged_dynamic where the grains carry no overburden: the two pore pressures") {
  // Total pressure = the water's hydrostatic pressure everywhere, p = rho_f g (H_w - y), as at a
  // grain face to the water or in a bed whose grains float: nothing is carried by the grain contacts.
  // hydrostatic: p'_i = phi_p,i (<p>_i - p_s - rho_f g (h_i + dl/2)) = 0 deep in the bed (the
  // linear law is reproduced exactly there). The paper's bulk ratio (<p>_i - p_s) Delta rho_i / rho_b
  // keeps phi_p,i phi0 (rho_g - rho_f) / rho_b * rho_f g (h_bed - y_i), a share of the water's own
  // hydrostatic pressure (p_s = p_j - rho_b g dl / 2 also carries rho_b instead of rho_f: + (rho_b -
  // rho_f) g dl / 2).
  auto bed = lattice_bed<2>(12, 10, 6, true);
  bed->set_volume_fraction();
  for (std::size_t i = 0; i < bed->size(); ++i) bed->ps->pressure()[i] = rho_f * g * (bed->h_water - bed->y(i));
  const std::vector<Real> hyd = evaluate<2>("submerged_dynamic", *bed, Json{{"pore_pressure", "hydrostatic"}});
  const std::vector<Real> paper = evaluate<2>("submerged_dynamic", *bed);
  const Real rho_b = bulk_density(true);
  const Real scale = rho_b * g * bed->h_water;
  int deep = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i) || bed->y_top - bed->y(i) <= re - dl) continue;
    CAPTURE(bed->y(i));
    ++deep;
    // p_s = p_j - rho_b g dl/2 with p_j the water law at y_top: the hydrostatic pore pressure at i is
    // p_s + rho_f g (h_bed - y_i), so <p>_i - p_pore = (rho_b - rho_f) g dl / 2.
    const Real offset = (rho_b - rho_f) * g * dl / 2;
    CHECK(std::abs(hyd[i] - bed->phi()[i] * offset) <= 1e-12 * scale);
    const Real ratio = phi0 * bed->phi()[i] * (rho_g - rho_f) / rho_b;
    const Real share = ratio * (rho_f * g * (bed->h_bed - bed->y(i)) + offset);
    CHECK(std::abs(paper[i] - share) <= 1e-12 * scale);
  }
  CHECK(deep == 7 * 12);
}

TEST_CASE("effective pressure: submerged_dynamic refuses an unknown pore_pressure") {
  auto bed = lattice_bed<2>(12, 4, 2, true);
  const std::string err = input_error_of([&] {
    (void)make_model<2>("submerged_dynamic", bed->scene, Json{{"pore_pressure", "drained"}});
  });
  CHECK(err.find("pore_pressure") != std::string::npos);
  CHECK(err.find("hydrostatic") != std::string::npos);
}

TEST_CASE("effective pressure: the models give the same bits on 1 and 2 threads") {
  // A jittered submerged bed (random volume fractions near the surface, every model path).
  auto bed = lattice_bed<2>(24, 14, 6, true);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<Real> u(-0.2 * dl, 0.2 * dl);
  for (std::size_t i = 0; i < bed->size(); ++i)
    if (!bed->ps->is_wall(i))
      for (int a = 0; a < 2; ++a) bed->ps->position()[i][a] += u(rng);
  for (std::size_t i = 0; i < bed->size(); ++i) bed->grid->wrap(bed->ps->position()[i]);
  bed->build_grid();
  bed->set_volume_fraction();
  set_submerged_hydrostatic(*bed);
  std::uniform_real_distribution<Real> noise(-50, 50);
  for (auto& p : bed->ps->pressure()) p += noise(rng);
  for (const char* name : {"static", "smoothed_dynamic", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    const auto model = make_model<2>(name, bed->scene);
    std::vector<Real> one, two;
    {
      const ThreadCount t(1);
      one = evaluate<2>(*model, *bed);
    }
    {
      const ThreadCount t(2);
      two = evaluate<2>(*model, *bed);
    }
    REQUIRE(one.size() == two.size());
    CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(Real)) == 0);
    int positive = 0;
    for (std::size_t i = 0; i < bed->size(); ++i)
      if (bed->granular(i) && one[i] > 0) ++positive;
    CHECK(positive > 200);
  }
}

TEST_CASE("effective pressure: the submerged models refuse a phase without grain_density, phi0 or pore fluid") {
  auto bed = lattice_bed<2>(12, 4, 2, true);
  for (const char* name : {"submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    auto scene = bed->scene;
    scene.phases[1].grain_density = 0;
    std::string msg = input_error_of([&] { make_model<2>(name, scene); });
    WCMPS_CHECK_CONTAINS(msg, "grain_density");
    WCMPS_CHECK_CONTAINS(msg, "\"sand\"");
    WCMPS_CHECK_CONTAINS(msg, name);
    WCMPS_CHECK_CONTAINS(msg, "effective_pressure");
    scene = bed->scene;
    scene.phases[1].phi0 = 0;
    msg = input_error_of([&] { make_model<2>(name, scene); });
    WCMPS_CHECK_CONTAINS(msg, "phi0");
    WCMPS_CHECK_CONTAINS(msg, "\"sand\"");
    scene = bed->scene;
    scene.phases[1].pore_fluid_density = 0;
    msg = input_error_of([&] { make_model<2>(name, scene); });
    WCMPS_CHECK_CONTAINS(msg, "needs a pore fluid");
    WCMPS_CHECK_CONTAINS(msg, "\"sand\"");
    CHECK_NOTHROW(make_model<2>(name, bed->scene));
  }
  // The dry models need none of them.
  auto dry = bed->scene;
  dry.phases[1].grain_density = 0;
  dry.phases[1].pore_fluid_density = 0;
  CHECK_NOTHROW(make_model<2>("static", dry));
  CHECK_NOTHROW(make_model<2>("smoothed_dynamic", dry));
}

TEST_CASE("effective pressure: the surface models take any gravity and refuse a zero one") {
  auto bed = lattice_bed<2>(12, 4, 2, true);
  for (const char* name : {"static", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    auto scene = bed->scene;
    scene.gravity = Vec<2>(2.0, -9.6);
    CHECK_NOTHROW(make_model<2>(name, scene));
    scene.gravity = Vec<2>::Zero();
    const std::string msg = input_error_of([&] { make_model<2>(name, scene); });
    WCMPS_CHECK_CONTAINS(msg, "gravity");
    WCMPS_CHECK_CONTAINS(msg, name);
  }
}

TEST_CASE("effective pressure: static on a layer periodic along an incline is rho_b g times the depth along -g") {
  // The lattice bed of 20 rows seen as a layer on a bed inclined at 25 deg: gravity tilted, the
  // domain along the slope. Along -g the material above a particle at y is (y_top + dl/2 - y) /
  // cos(theta) deep. The finder takes the highest top particle whose centre is within dl of the
  // line up from i; along the top row those lie over 2 dl / cos(theta) of slope, so the top it
  // finds is up to dl tan(theta) above the line's own crossing, never below it.
  const Real theta = 25.0 * M_PI / 180.0;
  auto bed = lattice_bed<2>(16, 20, 0, false);
  bed->scene.gravity = Vec<2>(g * std::sin(theta), -g * std::cos(theta));
  bed->set_volume_fraction();
  const std::vector<Real> out = evaluate<2>("static", *bed);
  const Real rho_b = bulk_density(false);
  int checked = 0;
  Real mean_excess = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    const Real along_g = (bed->h_bed - bed->y(i)) / std::cos(theta);
    const Real excess = out[i] / (rho_b * g) - along_g;
    CHECK(excess > -1e-12);
    CHECK(excess < dl * std::tan(theta) + 1e-12);
    mean_excess += excess;
    ++checked;
  }
  CHECK(checked == 16 * 20);
  // The vertical depth instead (no tilt), or the bed-normal one, would be off by far more: at the
  // foot (h_bed - y) (1/cos - 1) = 2.0 dl, (1/cos - cos) = 3.8 dl.
  MESSAGE("mean excess of the depth along -g over the exact one: " << mean_excess / checked / dl << " dl");
}

TEST_CASE("effective pressure: static with depth_along the bed normal is rho_b g cos(theta) times the normal depth") {
  // The same inclined layer with the depth measured along the bed's normal (depth_along = [0, 1]):
  // the normal stress of a uniform layer on a slope, rho_b g cos(theta) (y_top + dl/2 - y), exactly
  // (the lattice's columns are normal to the bed). Along -g the model gives 1 / cos^2(theta) = 1.22
  // times as much at 25 deg, which holds a mu(I) layer near mu_s (docs/validation.md section 8).
  const Real theta = 25.0 * M_PI / 180.0;
  auto bed = lattice_bed<2>(16, 20, 0, false);
  bed->scene.gravity = Vec<2>(g * std::sin(theta), -g * std::cos(theta));
  bed->set_volume_fraction();
  const std::vector<Real> out = evaluate<2>("static", *bed, Json{{"depth_along", {0.0, 1.0}}});
  const std::vector<Real> scaled = evaluate<2>("static", *bed, Json{{"depth_along", {0.0, 3.0}}});
  const Real rho_b = bulk_density(false);
  int checked = 0;
  for (std::size_t i = 0; i < bed->size(); ++i) {
    if (!bed->granular(i)) continue;
    CAPTURE(bed->y(i));
    const Real exact = rho_b * g * std::cos(theta) * (bed->y_top + dl / 2 - bed->y(i));
    CHECK(out[i] == doctest::Approx(exact).epsilon(1e-12));
    CHECK(scaled[i] == out[i]);  // a direction, whatever its length
    ++checked;
  }
  CHECK(checked == 16 * 20);
  check_untouched(*bed, out);
}

TEST_CASE("effective pressure: depth_along must be a finite direction against gravity") {
  auto bed = lattice_bed<2>(12, 4, 2, true);
  for (const char* name : {"static", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    for (const Json& along : {Json{0.0, 0.0}, Json{1.0, 0.0}, Json{0.0, -1.0}}) {
      CAPTURE(along.dump());
      const std::string msg = input_error_of([&] { make_model<2>(name, bed->scene, Json{{"depth_along", along}}); });
      WCMPS_CHECK_CONTAINS(msg, "depth_along");
      WCMPS_CHECK_CONTAINS(msg, name);
    }
    CHECK_NOTHROW(make_model<2>(name, bed->scene, Json{{"depth_along", {0.2, 1.0}}}));
  }
}

TEST_CASE("effective pressure: a model that reads volume_fraction cannot be set up without it") {
  // The contract: the core allocates and computes every field a model declares it reads before the
  // model's set-up; a field that is not there is a broken contract, found at set-up, not a NaN later.
  auto bed = lattice_bed<2>(12, 4, 2, true);
  set_submerged_hydrostatic(*bed);
  for (const char* name : {"static", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    const auto model = make_model<2>(name, bed->scene);
    CHECK_THROWS_WITH_AS(setup<2>(*model, *bed), doctest::Contains("volume_fraction"), std::logic_error);
  }
  bed->set_volume_fraction();
  for (const char* name : {"static", "submerged_static", "submerged_dynamic"}) {
    CAPTURE(name);
    const auto model = make_model<2>(name, bed->scene);
    CHECK_NOTHROW(setup<2>(*model, *bed));
  }
}
