#pragma once
// Helpers of the effective-pressure tests: synthetic particle sets (a granular lattice bed, with
// or without fluid above, wall ghosts below, periodic along the horizontal axes), the volume
// fraction of Eq. (vf) computed here by brute force, the effective-pressure plugin loaded through
// the real PluginLoader / Registry, and a brute-force O(N^2) granular-surface search.
#include <doctest/doctest.h>

#include <omp.h>
#include "support/thread_count.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "support/plugin_test_support.hpp"
#include "wcmps/models/effective_pressure_model.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/particles/particle_set.hpp"
#include "wcmps/plugin/loader.hpp"
#include "wcmps/plugin/registry.hpp"

namespace wcmps::ep_test {

// Material and discretisation of every bed (SI units): sand in water.
inline constexpr Real dl = 0.01;         // particle spacing [m]
inline constexpr Real re_over_dl = 3.1;  // r_e / dl
inline constexpr Real g = 9.81;          // |gravity| [m/s^2]
inline constexpr Real rho_f = 1000;      // water [kg/m^3]
inline constexpr Real rho_g = 2650;      // grains [kg/m^3]
inline constexpr Real phi0 = 0.6;        // grain volume fraction
inline constexpr Real sentinel = -7.25;  // what the output holds before a model runs
inline constexpr int fluid_phase = 0;
inline constexpr int granular_phase = 1;

/// rho_b = phi0 rho_g + (1 - phi0) rho_f (dry: phi0 rho_g), Sec. 3.2.
inline Real bulk_density(bool submerged) { return phi0 * rho_g + (submerged ? (1 - phi0) * rho_f : 0.0); }

using wcmps::testing::ThreadCount;

/// The two phases: water (fluid) and sand (granular; submerged: pores filled with the water).
inline std::vector<PhaseInfo> phases(bool submerged) {
  PhaseInfo water{"water", PhaseKind::fluid, rho_f, 0, 0, 0};
  PhaseInfo sand{"sand", PhaseKind::granular, bulk_density(submerged), rho_g, phi0, submerged ? rho_f : 0.0};
  return {water, sand};
}

/// The vertical axis of the beds: the last one (gravity = -g e_{D-1}).
template <int D>
constexpr int up_axis = D - 1;

template <int D>
SceneContext<D> scene_context(bool submerged, Vec<D> lower, Vec<D> upper, std::array<bool, D> periodic) {
  SceneContext<D> s;
  s.spacing = dl;
  s.re = re_over_dl * dl;
  const mps::LatticeConstants c = mps::lattice_constants<D>(mps::Kernel{mps::KernelType::spiky, s.re}, dl);
  s.n0 = c.n0;
  s.lambda = c.lambda;
  s.gravity = Vec<D>::Zero();
  s.gravity[up_axis<D>] = -g;
  s.domain_min = lower;
  s.domain_max = upper;
  s.phases = phases(submerged);
  s.periodic = periodic;
  return s;
}

/// A particle set with its scene, kernel and grid: what a model's StepContext holds.
template <int D>
struct Bed {
  SceneContext<D> scene;
  std::unique_ptr<ParticleSet<D>> ps = std::make_unique<ParticleSet<D>>();
  mps::Kernel kernel;
  std::unique_ptr<mps::CellGrid<D>> grid;
  Real y_top = 0;    // height of the top granular row
  Real h_bed = 0;    // the bed surface: y_top + dl / 2
  Real h_water = 0;  // the water surface (submerged beds): top fluid row + dl / 2

  std::size_t size() const { return ps->size(); }
  const Vec<D>& x(std::size_t i) const { return ps->position()[i]; }
  Real y(std::size_t i) const { return ps->position()[i][up_axis<D>]; }
  bool granular(std::size_t i) const { return !ps->is_wall(i) && ps->phase()[i] == granular_phase; }
  bool fluid(std::size_t i) const { return !ps->is_wall(i) && ps->phase()[i] == fluid_phase; }
  StepContext<D> context() const { return StepContext<D>{scene, *ps, *grid, kernel, 0.0, 0.0}; }

  /// Appends one particle.
  void add(const Vec<D>& x, ParticleKind kind, std::int32_t phase) {
    const std::size_t k = ps->size();
    ps->resize(k + 1);
    ps->position()[k] = x;
    ps->kind()[k] = static_cast<std::uint8_t>(kind);
    ps->phase()[k] = phase;
    ps->id()[k] = static_cast<Index>(k);
    ps->density()[k] = kind == ParticleKind::wall ? 0.0 : scene.phases[static_cast<std::size_t>(phase)].density;
  }
  /// Builds the grid at the current positions (cell size r_e).
  void build_grid() {
    grid = std::make_unique<mps::CellGrid<D>>(scene.domain_min, scene.domain_max, scene.re, scene.periodic);
    grid->build(ps->position());
  }
  /// Eq. (vf) by brute force, into the field "volume_fraction" (walls: 0):
  /// phi_p,i = (n_i / n0) sum_{j granular} W_ij / sum_{j not wall} W_ij, clamped to [0, 1].
  void set_volume_fraction() {
    std::vector<Real>& phi = ps->template add_field<Real>("volume_fraction");
    for (std::size_t i = 0; i < size(); ++i) {
      phi[i] = 0;
      if (ps->is_wall(i)) continue;
      Real n = 0, wg = 0, wm = 0;
      for (std::size_t j = 0; j < size(); ++j) {
        if (j == i) continue;
        const Real w = kernel(grid->displacement(x(i), x(j)).norm());
        n += w;
        if (ps->is_wall(j)) continue;
        wm += w;
        if (granular(j)) wg += w;
      }
      const Real ratio = wm > 0 ? wg / wm : (granular(i) ? 1.0 : 0.0);
      phi[i] = std::clamp(n / scene.n0 * ratio, Real(0), Real(1));
    }
  }
  std::vector<Real>& phi() { return ps->template field<Real>("volume_fraction"); }
};

/// A lattice bed, periodic along the horizontal axes (`columns` lattice columns per axis, at
/// (k + 1/2) dl), `granular_rows` rows of sand from y = dl/2 up, `fluid_rows` rows of water
/// above it, and `wall_layers` layers of wall ghosts below y = 0 (enough to fill r_e: 4).
/// The grid is built; the volume fraction and the pressure are left to the test.
template <int D>
std::unique_ptr<Bed<D>> lattice_bed(int columns, int granular_rows, int fluid_rows, bool submerged,
                                    int wall_layers = 4) {
  const int v = up_axis<D>;
  Vec<D> lower = Vec<D>::Zero(), upper = Vec<D>::Constant(columns * dl);
  lower[v] = -(wall_layers + 1) * dl - re_over_dl * dl;
  upper[v] = (granular_rows + fluid_rows + 1) * dl + re_over_dl * dl;
  std::array<bool, D> periodic{};
  for (int a = 0; a < D; ++a) periodic[static_cast<std::size_t>(a)] = a != v;
  auto bed = std::make_unique<Bed<D>>();
  bed->scene = scene_context<D>(submerged, lower, upper, periodic);
  bed->kernel = mps::Kernel{mps::KernelType::spiky, bed->scene.re};
  const int layers = (D == 2) ? 1 : columns;
  for (int row = -wall_layers; row < granular_rows + fluid_rows; ++row) {
    for (int c1 = 0; c1 < layers; ++c1) {
      for (int c0 = 0; c0 < columns; ++c0) {
        Vec<D> x;
        x[0] = (c0 + 0.5) * dl;
        if constexpr (D == 3) x[1] = (c1 + 0.5) * dl;
        x[v] = (row + 0.5) * dl;
        // A ghost's phase() is its boundary index: 1 here, the sand phase's number, so that a
        // model that took it for a phase would treat the ghosts as sand.
        if (row < 0)
          bed->add(x, ParticleKind::wall, 1);
        else if (row < granular_rows)
          bed->add(x, ParticleKind::phase, granular_phase);
        else
          bed->add(x, ParticleKind::phase, fluid_phase);
      }
    }
  }
  bed->y_top = (granular_rows - 1 + 0.5) * dl;
  bed->h_bed = bed->y_top + dl / 2;
  bed->h_water = (granular_rows + fluid_rows) * dl;
  bed->build_grid();
  return bed;
}

/// The registry with the built-in effective-pressure plugin, loaded once.
inline const Registry& registry() {
  static Registry r;
  static PluginLoader loader(r);
  static const bool loaded = [] {
    loader.load_file(testing::builtin_plugin("effective_pressure"));
    return true;
  }();
  (void)loaded;
  return r;
}

/// The model `name` built for the scene (parameters validated by its own table).
template <int D>
std::unique_ptr<EffectivePressureModel<D>> make_model(const std::string& name, const SceneContext<D>& scene,
                                                      const Json& params = Json::object()) {
  const ModelEntry& e = registry().find(ModelKind::effective_pressure, name);
  const ParameterValues values = e.parameters.validate(params, "effective_pressure", "test", D);
  return e.create<ModelKind::effective_pressure, D>(values, scene);
}

/// Sets the model up on the bed, as the core does before the first step (it takes its handles:
/// the fields it reads must exist, e.g. the bed's volume fraction).
template <int D>
void setup(EffectivePressureModel<D>& model, const Bed<D>& bed) {
  ModelSetup<D> s(bed.scene, 0.0, *bed.ps, "effective_pressure");
  model.setup(s);
}

/// Sets the model up and runs it on the bed: the output starts as `sentinel` everywhere.
template <int D>
std::vector<Real> evaluate(EffectivePressureModel<D>& model, const Bed<D>& bed) {
  setup<D>(model, bed);
  std::vector<Real> out(bed.size(), sentinel);
  model.evaluate(bed.context(), out);
  return out;
}
template <int D>
std::vector<Real> evaluate(const std::string& name, const Bed<D>& bed, const Json& params = Json::object()) {
  return evaluate<D>(*make_model<D>(name, bed.scene, params), bed);
}

/// Brute-force Eq. (h_i) over all pairs, with the finder's tie rule (higher, then lower index)
/// and the minimum image along periodic axes (period[a] > 0).
template <int D>
void brute_force_surface(const std::vector<Vec<D>>& x, const std::vector<std::uint8_t>& target,
                         const std::vector<std::uint8_t>& candidate, int vertical, Real up, Real reach,
                         const Vec<D>& period, std::vector<Real>& depth, std::vector<Index>& surface) {
  depth.assign(x.size(), sentinel);
  surface.assign(x.size(), -2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!target[i]) continue;
    Real best = -std::numeric_limits<Real>::infinity();
    Index best_j = -1;
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (!candidate[j]) continue;
      Real r2 = 0;
      for (int a = 0; a < D; ++a) {
        if (a == vertical) continue;
        Real d = x[j][a] - x[i][a];
        if (period[a] > 0) d -= period[a] * std::round(d / period[a]);
        r2 += d * d;
      }
      if (!(r2 < reach * reach)) continue;
      const Real s = up * x[j][vertical];
      if (s > best || (s == best && static_cast<Index>(j) < best_j)) {
        best = s;
        best_j = static_cast<Index>(j);
      }
    }
    surface[i] = best_j;
    depth[i] = best_j >= 0 ? std::max(Real(0), best - up * x[i][vertical]) : 0.0;
  }
}

}  // namespace wcmps::ep_test
