#pragma once
// The pairs of one neighbour walk, kept for a second operator at the same positions
// (docs/benchmarks.md, "The pairs of the number density kept for the pressure gradient").
//
// At r* the number density (Eq. n), the equation of state, the ghosts and the pressure gradient
// (Eq. p_grad) must run in that order (p_j needs n*_j of every neighbour), so they cannot share
// one walk; but they read the same pairs. number_density_keeping_pairs() walks the cells once and
// keeps, for every pair, j and g_ij = W(r_ij) / r_ij^2 (12 bytes); pressure_gradient() then sums
// over the kept pairs with no walk, no square root and no kernel. Its result differs from
// mps::pressure_gradient's in the last bits only: (p_j - p_hat_i) g_ij r_ij_vector instead of
// ((p_j - p_hat_i) W_ij / r_ij^2) r_ij_vector.
//
// Each thread keeps the pairs of a contiguous range of the grid's sorted order in its own buffer
// (gather only: particle i's pairs are written by the thread that owns i); the pressure gradient
// reads the same ranges, whatever the thread count then. The pairs belong to the grid and the
// positions of the walk: build() again after either changes.
#include "wcmps/base/real.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace wcmps::mps {

template <int D>
class PairList {
 public:
  /// Eq. (n): n_i = sum_{j!=i} W(r_ij, r_e) for the active particles (empty: all), exactly as
  /// mps::number_density computes it (the same sum in the same order), keeping the pairs.
  /// Validates as the operators do (operators.hpp); throws std::invalid_argument before any work.
  void number_density_keeping_pairs(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel,
                                    std::span<Real> n, std::span<const std::uint8_t> active = {});
  /// Eq. (p_grad, erratum 3) over the kept pairs: out_i = D / (rho_i n0) sum_j (p_j - p_hat_i)
  /// g_ij r_ij_vector, p_hat_i = min(p_i, min_j p_j) over every kept pair (coincident ones
  /// included, which add no term), for the particles active at the build. grid and x must be the
  /// build's. Throws std::invalid_argument on a size mismatch or without a build.
  void pressure_gradient(const CellGrid<D>& grid, std::span<const Vec<D>> x, Real n0, std::span<const Real> p,
                         std::span<const Real> rho, std::span<Vec<D>> out) const;

  /// The pairs kept, and the bytes their arrays hold (capacity).
  std::size_t pairs() const noexcept;
  std::size_t bytes() const noexcept;

 private:
  struct Part {
    std::size_t first = 0, last = 0;  // the range [first, last) of the grid's sorted order
    std::vector<std::size_t> start;   // per position of the range: its first pair; one more at the end
    std::vector<std::int32_t> j;
    std::vector<Real> g;         // W / r^2; 0 for a coincident pair (no direction)
    std::size_t last_pairs = 0;  // the pairs of the last build (its room for the next)
  };
  std::vector<Part> parts_;
  std::vector<std::uint8_t> active_;  // the build's mask (empty: all)
  std::size_t particles_ = 0;
  Real re_ = 0;
};

extern template class PairList<2>;
extern template class PairList<3>;

}  // namespace wcmps::mps
