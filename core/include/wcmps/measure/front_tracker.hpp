#pragma once
// The flow front (docs/paper_notes.md, "Flow front"): the largest x of a particle of a phase that is
// still connected to the main body through a chain of neighbours closer than link_distance
// (about 1.5 dl). Isolated particles and splashes that left the bulk do not count.
#include "wcmps/particles/particle_set.hpp"

#include <vector>

namespace wcmps {

struct FrontMeasure {
  Real front = 0;                    // largest coordinate along the axis of the main body [m]
  Real max_height = 0;               // largest coordinate along the last axis of the main body [m]
  std::size_t bulk_size = 0;         // particles in the main body
  std::vector<std::size_t> members;  // their indices in the particle set (current order)
};

/// Finds the main body (largest connected cluster) of the phase and measures its front.
template <int D>
FrontMeasure measure_front(const ParticleSet<D>& particles, int phase, int axis, Real link_distance,
                           const Vec<D>& domain_min, const Vec<D>& domain_max);

extern template FrontMeasure measure_front<2>(const ParticleSet<2>&, int, int, Real, const Vec<2>&, const Vec<2>&);
extern template FrontMeasure measure_front<3>(const ParticleSet<3>&, int, int, Real, const Vec<3>&, const Vec<3>&);

}  // namespace wcmps
