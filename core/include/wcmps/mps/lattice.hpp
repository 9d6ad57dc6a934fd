#pragma once
// The particle lattice x_k = (k + 1/2) dl (global origin 0, so that bodies and walls placed at
// multiples of dl line up): the lattice points inside a box or a 2-D polygon. Bodies are filled
// and ghost layers are laid with these.
#include "wcmps/base/real.hpp"

#include <vector>

namespace wcmps::mps {

/// Lattice points of a box [min, max) (half-open, so adjacent boxes do not overlap).
template <int D>
std::vector<Vec<D>> lattice_points_in_box(const Vec<D>& min, const Vec<D>& max, Real spacing);
/// How many points lattice_points_in_box(min, max, spacing) holds, without laying them (a double:
/// a box far too fine for memory still has a count).
template <int D>
double lattice_count_in_box(const Vec<D>& min, const Vec<D>& max, Real spacing);
/// Lattice points inside a 2-D polygon (even-odd rule).
std::vector<Vec<2>> lattice_points_in_polygon(const std::vector<std::vector<Real>>& vertices, Real spacing);

extern template std::vector<Vec<1>> lattice_points_in_box<1>(const Vec<1>&, const Vec<1>&, Real);
extern template std::vector<Vec<2>> lattice_points_in_box<2>(const Vec<2>&, const Vec<2>&, Real);
extern template std::vector<Vec<3>> lattice_points_in_box<3>(const Vec<3>&, const Vec<3>&, Real);
extern template double lattice_count_in_box<2>(const Vec<2>&, const Vec<2>&, Real);
extern template double lattice_count_in_box<3>(const Vec<3>&, const Vec<3>&, Real);

}  // namespace wcmps::mps
