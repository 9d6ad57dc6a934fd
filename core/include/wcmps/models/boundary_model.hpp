#pragma once
// Boundary models (Sec. 3.3.3): walls of ghost particles, periodic axes, moving plates. A model
// lays its ghost particles when the scene is built and updates them every step.
#include "wcmps/models/model_context.hpp"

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
};

template <int D>
class BoundaryModel {
 public:
  virtual ~BoundaryModel() = default;
  /// Ghost particles on the lattice outside the flow region, enough layers to fill r_e.
  virtual GhostLayer<D> generate(const SceneContext<D>& scene) const { (void)scene; return {}; }
  /// The axis this boundary makes periodic, if any (the grid then wraps it).
  virtual std::optional<int> periodic_axis() const { return std::nullopt; }
  /// Coulomb friction coefficient mu_w of this wall at a ghost with this wall normal
  /// (stepping/wall_friction.hpp): its shear stress on a granular particle is at most mu_w p'.
  /// None: no limit there (plain no-slip or free-slip).
  virtual std::optional<Real> wall_friction(const Vec<D>& normal) const { (void)normal; return std::nullopt; }
  /// Prescribed motion of this boundary's ghosts at time t (moving gate); default: fixed.
  virtual void move(const StepContext<D>& ctx, std::span<const Index> ghosts) const noexcept { (void)ctx; (void)ghosts; }
  /// Sets pressure and velocity of this boundary's ghosts (indices in ghosts) from the flow.
  virtual void update_ghosts(const StepContext<D>& ctx, std::span<const Index> ghosts) const noexcept {
    (void)ctx; (void)ghosts;
  }
  /// After the position update: keeps phase particle i out of the wall. Returns false when the
  /// particle had crossed it (the core counts these and reports them). Gather-only.
  virtual bool constrain(const SceneContext<D>& scene, Vec<D>& position, Vec<D>& velocity) const noexcept {
    (void)scene; (void)position; (void)velocity; return true;
  }
};

}  // namespace wcmps
