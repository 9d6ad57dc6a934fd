#pragma once
// Scalar and vector types shared by the core and every plugin. The scalar type is part of the
// plugin build fingerprint (plugin/fingerprint.hpp): a plugin built for another type is refused.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace wcmps {

using Real = double;
using Index = std::int64_t;

/// A point or vector in D dimensions (D = 2 or 3, a compile-time parameter).
template <int D>
using Vec = Eigen::Matrix<Real, D, 1>;

/// A D x D tensor (strain rate, stress).
template <int D>
using Mat = Eigen::Matrix<Real, D, D>;

/// The first D entries of a scene's dimension-free vector (scene/scene.hpp) as a Vec<D>.
template <int D>
Vec<D> to_vec(const std::vector<Real>& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[static_cast<std::size_t>(a)];
  return out;
}

}  // namespace wcmps
