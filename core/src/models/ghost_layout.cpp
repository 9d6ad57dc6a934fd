// The ghost layout of a solid box (see ghost_layout.hpp).
#include "wcmps/models/ghost_layout.hpp"

#include "wcmps/mps/lattice.hpp"

#include <algorithm>
#include <cmath>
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

template <int D>
double solid_box_ghost_estimate(const Vec<D>& min, const Vec<D>& max, Real thickness, Real dl) {
  // The core's points lie deeper than thickness + dl/2 from every face (a lattice point there is
  // never laid; the half spacing keeps the count an upper bound whatever the box's alignment).
  const Vec<D> margin = Vec<D>::Constant(thickness + 0.5 * dl);
  const Vec<D> lo = min + margin, hi = max - margin;
  const double all = mps::lattice_count_in_box<D>(min, max, dl);
  if (!std::isfinite(all)) return all;  // a box without bound (inf - inf would hide it)
  const double core = (hi - lo).minCoeff() > 0 ? mps::lattice_count_in_box<D>(lo, hi, dl) : 0.0;
  return std::max(0.0, all - core);
}

template GhostLayer<2> solid_box_ghosts<2>(const Vec<2>&, const Vec<2>&, Real, Real, const std::array<bool, 2>&);
template GhostLayer<3> solid_box_ghosts<3>(const Vec<3>&, const Vec<3>&, Real, Real, const std::array<bool, 3>&);
template double solid_box_ghost_estimate<2>(const Vec<2>&, const Vec<2>&, Real, Real);
template double solid_box_ghost_estimate<3>(const Vec<3>&, const Vec<3>&, Real, Real);

}  // namespace wcmps
