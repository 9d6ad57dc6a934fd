#pragma once
// What every box-shaped boundary shares (the wall plugin's solid box, the gate's plate): the ghost
// layout of a solid box and the push-out of a particle that reached into it.
#include "wcmps/models/boundary_model.hpp"

#include <algorithm>
#include <array>
#include <limits>

namespace wcmps {

/// The ghosts of a solid box [min, max] on the particle lattice: the lattice points inside it no
/// deeper than `thickness` below its faces (deeper ones are never a neighbour of the flow), each
/// with the unit normal of its nearest face (or the sum of the normals of the faces it is
/// equally near: a corner; zero in the middle of a plate with an odd layer count). `seam`: the
/// axes along which the box joins its own periodic image; they have no face.
template <int D>
GhostLayer<D> solid_box_ghosts(const Vec<D>& min, const Vec<D>& max, Real thickness, Real spacing,
                               const std::array<bool, D>& seam = {});

/// At most how many ghosts solid_box_ghosts lays, without laying them: the box's lattice points
/// less those of its core deeper than `thickness` (seams counted as faces: an upper bound).
template <int D>
double solid_box_ghost_estimate(const Vec<D>& min, const Vec<D>& max, Real thickness, Real spacing);

/// Keeps a particle out of the open box (min, max) (the seam axes ignored): a particle strictly
/// inside is put on the nearest face, and its velocity relative to the box along that face's
/// normal may not point into the box (`box_velocity`: the box's own velocity). Returns false when
/// it had reached into the box.
template <int D>
inline bool push_out_of_box(Vec<D>& x, Vec<D>& u, const Vec<D>& min, const Vec<D>& max, const Vec<D>& box_velocity,
                            const std::array<bool, D>& seam = {}) noexcept {
  for (int a = 0; a < D; ++a)
    if (!seam[static_cast<std::size_t>(a)] && !(x[a] > min[a] && x[a] < max[a])) return true;
  int axis = 0;
  bool upper = false;
  Real best = std::numeric_limits<Real>::infinity();
  for (int a = 0; a < D; ++a) {
    if (seam[static_cast<std::size_t>(a)]) continue;
    if (x[a] - min[a] < best) {
      best = x[a] - min[a];
      axis = a;
      upper = false;
    }
    if (max[a] - x[a] < best) {
      best = max[a] - x[a];
      axis = a;
      upper = true;
    }
  }
  const Real v = box_velocity[axis];
  x[axis] = upper ? max[axis] : min[axis];
  u[axis] = upper ? std::max(u[axis], v) : std::min(u[axis], v);
  return false;
}

extern template GhostLayer<2> solid_box_ghosts<2>(const Vec<2>&, const Vec<2>&, Real, Real, const std::array<bool, 2>&);
extern template GhostLayer<3> solid_box_ghosts<3>(const Vec<3>&, const Vec<3>&, Real, Real, const std::array<bool, 3>&);
extern template double solid_box_ghost_estimate<2>(const Vec<2>&, const Vec<2>&, Real, Real);
extern template double solid_box_ghost_estimate<3>(const Vec<3>&, const Vec<3>&, Real, Real);

}  // namespace wcmps
