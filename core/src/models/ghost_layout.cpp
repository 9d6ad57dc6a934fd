// The ghost layout of a solid box (see ghost_layout.hpp).
#include "wcmps/models/ghost_layout.hpp"

#include "wcmps/mps/lattice.hpp"

#include <algorithm>
#include <limits>

namespace wcmps {

template <int D>
GhostLayer<D> solid_box_ghosts(const Vec<D>& min, const Vec<D>& max, Real thickness, Real dl,
                               const std::array<bool, D>& seam) {
  GhostLayer<D> out;
  for (const Vec<D>& x : mps::lattice_points_in_box<D>(min, max, dl)) {
    Real depth = std::numeric_limits<Real>::infinity();
    for (int a = 0; a < D; ++a)
      if (!seam[static_cast<std::size_t>(a)]) depth = std::min({depth, x[a] - min[a], max[a] - x[a]});
    if (depth > thickness) continue;  // deeper than r_e: never a neighbour of the flow
    Vec<D> n = Vec<D>::Zero();
    for (int a = 0; a < D; ++a) {
      if (seam[static_cast<std::size_t>(a)]) continue;  // no face where the periodic images of the box join
      if (x[a] - min[a] <= depth + 1e-9 * dl) n[a] -= 1;
      if (max[a] - x[a] <= depth + 1e-9 * dl) n[a] += 1;
    }
    out.position.push_back(x);
    out.normal.push_back(n.normalized());
  }
  return out;
}

template GhostLayer<2> solid_box_ghosts<2>(const Vec<2>&, const Vec<2>&, Real, Real, const std::array<bool, 2>&);
template GhostLayer<3> solid_box_ghosts<3>(const Vec<3>&, const Vec<3>&, Real, Real, const std::array<bool, 3>&);

}  // namespace wcmps
