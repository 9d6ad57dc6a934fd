#pragma once
// The loops every MPS operator shares (operators.hpp, the viscous terms, the fused forces):
// for_each_target runs a gather body over the target particles in the grid's sorted order, and
// gather_neighbours keeps one cell walk's neighbours, in the walk's order, for the sums that need
// them more than once (a minimum first, or two operators from one walk).
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace wcmps::mps {

/// Runs body(i) for every active particle i (empty mask: all), in parallel, in the grid's sorted
/// order. The order of the targets does not matter for the result (each out[i] is computed by one
/// iteration, its neighbour sum in the grid's fixed order), so any schedule and thread count give
/// the same bits. The body must not throw.
template <int D, class Body>
void for_each_target(const CellGrid<D>& grid, std::span<const std::uint8_t> active, const Body& body) noexcept {
  const std::span<const Index> order = grid.sorted_indices();
  const auto n = static_cast<Index>(order.size());
  const bool all = active.empty();
#pragma omp parallel for schedule(dynamic, 256)
  for (Index k = 0; k < n; ++k) {
    const Index i = order[static_cast<std::size_t>(k)];
    if (all || active[static_cast<std::size_t>(i)] != 0) body(static_cast<std::size_t>(i));
  }
}

/// One neighbour j of a particle as the cell walk gave it: index, r_j - r_i and |r_j - r_i|.
template <int D>
struct Neighbour {
  Index j;
  Vec<D> d;
  Real r;
};

/// The neighbours of i within re, in the order of CellGrid::for_each_neighbour, into `near`
/// (cleared first; its capacity is kept, so a thread's buffer stops allocating after a few calls).
template <int D>
void gather_neighbours(const CellGrid<D>& grid, std::span<const Vec<D>> x, std::size_t i, Real re,
                       std::vector<Neighbour<D>>& near) {
  near.clear();
  grid.for_each_neighbour(x, static_cast<Index>(i), re, [&](Index j, const Vec<D>& d, Real r) {
    near.push_back({j, d, r});
  });
}

/// The calling thread's neighbour buffer (one per thread, kept for the process).
template <int D>
std::vector<Neighbour<D>>& thread_neighbour_buffer() {
  thread_local std::vector<Neighbour<D>> near;
  return near;
}

}  // namespace wcmps::mps
