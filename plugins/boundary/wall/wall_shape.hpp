#pragma once
// A wall's shape beyond the boxes and segments of wall.cpp (docs/geometry.md, "Walls"): where its
// ghosts lie, how a phase particle that crossed it is put back, and where its solid is. The ghost
// layout, the extrapolation of the flow onto the ghosts and the friction are wall.cpp's, shared.
#include "wcmps/sdk.hpp"

#include <memory>

namespace wcmps::wall {

template <int D>
class WallShape {
 public:
  virtual ~WallShape() = default;
  /// The ghosts on the lattice behind the wall, no deeper than `thickness`, with their normals
  /// into the flow.
  virtual GhostLayer<D> ghosts(const SceneContext<D>& scene, Real thickness) const = 0;
  /// At most how many ghosts ghosts(scene, thickness) lays, reckoned without laying them.
  virtual double ghost_estimate(const SceneContext<D>& scene, Real thickness) const = 0;
  /// Puts x back on the flow side when it crossed the wall, with no velocity into the wall;
  /// false when it had crossed.
  virtual bool keep_out(Vec<D>& x, Vec<D>& u) const noexcept = 0;
  /// Whether x lies in the wall's solid (a body is cut by it).
  virtual bool solid_at(const Vec<D>& x) const noexcept = 0;
};

/// A round tank or a pipe (3-D): the flow inside a cylinder (`centre` of its base, `axis`, `radius`,
/// `height`), walls on its mantle, a floor unless open at the bottom and a lid unless open at the top.
std::unique_ptr<WallShape<3>> make_cylinder_wall(const ParameterValues& p, const SceneContext<3>& scene);

/// A terrain (3-D): the flow above z = h(x, y) of a height map (an ESRI ASCII grid), shifted.
std::unique_ptr<WallShape<3>> make_terrain_wall(const ParameterValues& p, const SceneContext<3>& scene);

}  // namespace wcmps::wall
