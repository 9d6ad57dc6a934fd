#pragma once
// Boundary models (Sec. 3.3.3): walls of ghost particles, periodic axes, moving plates. A model
// lays its ghost particles when the scene is built, sets their pressure and velocity every step,
// and keeps the phase particles out of its region, block by block. What the core checks across
// boundaries (simulation/boundary_conflicts) it asks of the model through this interface: its
// ghosts' faces (their normals), the region it keeps clear, its solid, its periodic axis; it
// knows no model by name.
#include "wcmps/models/field_use.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/models/model_setup.hpp"

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace wcmps {

/// Ghost particles a boundary lays when the scene is built.
template <int D>
struct GhostLayer {
  std::vector<Vec<D>> position;
  std::vector<Vec<D>> normal;  // unit normal of the wall at the ghost, pointing into the flow
  /// A scalar field the boundary gives its ghosts (one value per ghost of this layer), e.g. a
  /// wall's friction coefficient; every other particle gets `fill`.
  struct Field {
    std::string name;
    Real fill = 0;
    std::vector<Real> values;
  };
  std::vector<Field> fields;
};

/// What a boundary may change of its own ghosts (the spans cover every particle; only the entries
/// of the listed ghosts may be written).
template <int D>
struct GhostAccess {
  std::span<const Index> ghosts;
  std::span<Vec<D>> position;
  std::span<Vec<D>> velocity;
  std::span<Real> pressure;
  std::span<const Vec<D>> normal;  // the ghosts' wall normals (fields::wall_normal)
};

/// The particles [begin, end) after the position update r^{t+dt} = r^t + dt u^{t+dt}: only those
/// with is_phase[i] are kept out of the boundary.
template <int D>
struct ConstrainBlock {
  std::size_t begin = 0;
  std::size_t end = 0;
  std::span<const std::uint8_t> is_phase;
  std::span<Vec<D>> position;
  std::span<Vec<D>> velocity;
};

/// A box no other boundary's ghosts may reach into (a gate's plate at its placement: ghosts there
/// would be dragged through the flow), with the keys that place its lower and upper corners for the
/// message that refuses an overlap (empty: the message names the boundary only).
template <int D>
struct ClearRegion {
  Vec<D> min = Vec<D>::Zero(), max = Vec<D>::Zero();
  std::string min_key, max_key;
};

template <int D>
class BoundaryModel {
 public:
  virtual ~BoundaryModel();
  /// Ghost particles on the lattice outside the flow region, enough layers to fill r_e.
  virtual GhostLayer<D> generate(const SceneContext<D>& scene) const {
    (void)scene;
    return {};
  }
  /// At most how many ghosts generate() lays, reckoned from the parameters without laying them:
  /// the run's size is checked with it before anything is allocated (docs/robustness.md, "Estimate
  /// before allocating"). nullopt: the model cannot tell; the estimate then counts none of its
  /// ghosts and `wcmps check` says so.
  virtual std::optional<double> ghost_estimate(const SceneContext<D>& scene) const {
    (void)scene;
    return std::nullopt;
  }
  /// Whether x lies in the boundary's solid, where no phase particle may start (a body is cut by
  /// it): beyond its ghosts' lattice points, which are taken already (below a terrain's ghosts).
  virtual bool solid_at(const SceneContext<D>& scene, const Vec<D>& x) const {
    (void)scene;
    (void)x;
    return false;
  }
  /// The region this boundary keeps to itself (the core refuses another boundary's ghosts in it).
  virtual std::optional<ClearRegion<D>> clear_region() const { return std::nullopt; }
  /// The axis this boundary makes periodic, if any (the grid then wraps it).
  virtual std::optional<int> periodic_axis() const { return std::nullopt; }
  /// The particle fields the boundary reads and writes besides its ghosts' core fields.
  virtual FieldUse fields() const { return {}; }
  /// Step hooks (by registered name) this boundary needs, e.g. a wall law; each named hook is made
  /// once per scene, whichever boundaries name it, and runs before the scene's own hooks.
  virtual std::vector<std::string> step_hooks() const { return {}; }
  /// Once the particles exist, before the first step: fields of its own, handles.
  virtual void setup(ModelSetup<D>& setup) { (void)setup; }
  /// Whether move() moves the ghosts (the core skips the call otherwise).
  virtual bool moves() const { return false; }
  /// Prescribed motion of this boundary's ghosts at ctx.time (a moving gate).
  virtual void move(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept {
    (void)ctx;
    (void)ghosts;
  }
  /// Sets pressure and velocity of this boundary's ghosts from the flow (at t, and again at t + dt
  /// before the correction).
  virtual void update_ghosts(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept {
    (void)ctx;
    (void)ghosts;
  }
  /// Whether constrain() can move a particle (the core skips the call otherwise).
  virtual bool constrains() const { return false; }
  /// After the position update: keeps the phase particles of the block out of the boundary and
  /// returns how many had crossed into it (the core counts these and reports them). Particle i
  /// writes only its own position and velocity.
  virtual Index constrain(const SceneContext<D>& scene, const ConstrainBlock<D>& block) const noexcept {
    (void)scene;
    (void)block;
    return 0;
  }
};

extern template class BoundaryModel<2>;
extern template class BoundaryModel<3>;

}  // namespace wcmps
