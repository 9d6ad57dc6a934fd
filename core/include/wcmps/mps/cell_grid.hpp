#pragma once
// The cell grid (linked-cell neighbour search): particles are counting-sorted by the cell that
// holds them, and the neighbours of a particle are found in the 3^D cells around its own. The grid
// stores no neighbour lists; every operator walks the cells again.
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "wcmps/base/real.hpp"

namespace wcmps::mps {

/// A uniform grid of cells over the box [lower, upper] in D dimensions (D = 2, 3).
///
/// Along each axis the box is cut into n = floor(extent / cell_size) cells (at least 1) of equal
/// width extent / n >= cell_size. A neighbour search of radius r_e is complete when
/// r_e <= cell_size (require_radius checks this).
///
/// A periodic axis has period extent = upper - lower and needs n >= 3 cells, so the three cells
/// around a particle are distinct and no neighbour is seen twice; distances along it are taken by
/// the minimum image. On a non-periodic axis, positions outside the box are counted in the edge
/// cells (clamped); on a periodic axis they are wrapped. Either way the search stays complete and
/// nothing crashes: the solver's guards, not the grid, detect particles that left the domain.
/// Non-finite coordinates land in cell 0 and are never anyone's neighbour (their distances are
/// NaN or infinite).
///
/// Neighbour completeness is exact up to the rounding of the cell binning: with r_e equal to the
/// cell width, a pair closer than r_e by less than a few ulps of the coordinates could in theory be
/// missed. Both kernels vanish at r_e, so such a pair carries no weight.
template <int D>
class CellGrid {
  static_assert(D == 2 || D == 3, "wcmps supports D = 2 and D = 3");

 public:
  using Periodicity = std::array<bool, D>;

  /// Throws std::invalid_argument if a corner is not finite, upper <= lower on some axis,
  /// cell_size is not finite and > 0, a periodic axis has fewer than 3 cells, or the grid would
  /// have more than max_cells cells.
  CellGrid(const Vec<D>& lower, const Vec<D>& upper, Real cell_size, Periodicity periodic = {});

  /// The largest number of cells a grid may have (memory: one Index per cell).
  static constexpr Index max_cells = Index{1} << 31;

  /// Counting sort of the particle indices by cell (stable: ascending index within a cell), so
  /// the result does not depend on the number of threads. The cell of every particle is computed
  /// in parallel; the counting and placing passes are serial O(N + cells).
  void build(std::span<const Vec<D>> positions);

  /// Particle indices ordered by cell; those of cell c are
  /// sorted_indices()[cell_start()[c] .. cell_start()[c + 1]).
  std::span<const Index> sorted_indices() const noexcept { return sorted_; }
  /// num_cells() + 1 offsets into sorted_indices().
  std::span<const Index> cell_start() const noexcept { return cell_start_; }
  /// The cell of particle i at the last build (0 <= i < num_particles()).
  Index cell_of(Index i) const noexcept { return cell_of_[static_cast<std::size_t>(i)]; }
  /// The number of particles at the last build (0 before the first).
  Index num_particles() const noexcept { return static_cast<Index>(cell_of_.size()); }

  Index num_cells() const noexcept { return num_cells_; }
  const std::array<Index, D>& cells_per_axis() const noexcept { return cells_; }
  /// The cell size asked for: a lower bound of every axis' cell width.
  Real cell_size() const noexcept { return cell_size_; }
  const Vec<D>& cell_width() const noexcept { return width_; }
  const Vec<D>& lower() const noexcept { return lower_; }
  const Vec<D>& upper() const noexcept { return upper_; }
  /// upper - lower: the period along the periodic axes.
  const Vec<D>& extent() const noexcept { return extent_; }
  const Periodicity& periodic() const noexcept { return periodic_; }

  /// Throws std::invalid_argument unless re is finite, > 0 and <= cell_size(): the condition for
  /// for_each_neighbour to be complete. Call it before a parallel loop.
  void require_radius(Real re) const;

  /// The cell that holds x (clamped on non-periodic axes, wrapped on periodic ones).
  Index cell_index(const Vec<D>& x) const noexcept;

  /// The per-axis coordinates of a cell index (axis 0 runs fastest).
  std::array<Index, D> cell_coords(Index cell) const noexcept {
    std::array<Index, D> c{};
    for (int a = 0; a < D; ++a) {
      c[a] = cell % cells_[a];
      cell /= cells_[a];
    }
    return c;
  }

  /// to - from, by the minimum image on the periodic axes.
  Vec<D> displacement(const Vec<D>& from, const Vec<D>& to) const noexcept {
    Vec<D> d = to - from;
    for (int a = 0; a < D; ++a) {
      if (periodic_[a]) d[a] -= extent_[a] * std::round(d[a] * inv_extent_[a]);
    }
    return d;
  }

  /// Wraps x into [lower, upper) along the periodic axes; the other axes are left alone.
  void wrap(Vec<D>& x) const noexcept {
    for (int a = 0; a < D; ++a) {
      if (!periodic_[a] || !std::isfinite(x[a])) continue;
      const Real s = x[a] - lower_[a];
      Real t = lower_[a] + (s - extent_[a] * std::floor(s * inv_extent_[a]));
      if (t >= upper_[a]) t -= extent_[a];  // rounding can land on upper
      if (t < lower_[a]) t = lower_[a];
      x[a] = t;
    }
  }

  /// Calls f(j, r_ij_vector, r_ij) for every particle j != i with r_ij < re, where
  /// r_ij_vector = r_j - r_i (minimum image on periodic axes) and r_ij its length. The order of
  /// the calls is fixed by the grid (cells, then sorted indices), not by the thread.
  /// Preconditions: build(positions) was the last build, 0 <= i < num_particles(), and
  /// require_radius(re) passes. f is called as f(Index, const Vec<D>&, Real).
  template <class F>
  void for_each_neighbour(std::span<const Vec<D>> positions, Index i, Real re, F&& f) const {
    const auto ui = static_cast<std::size_t>(i);
    visit(positions, positions[ui], cell_of_[ui], i, re, f);
  }

  /// Whether any of the (up to) 3^D cells around `cell` (itself included, wrapped on periodic
  /// axes) has flags[c] != 0; flags has one entry per cell.
  bool any_cell_around(Index cell, std::span<const std::uint8_t> flags) const noexcept {
    const std::array<Index, D> c = cell_coords(cell);
    std::array<Index, D> lo{}, hi{};
    for (int a = 0; a < D; ++a) lo[a] = c[a] - 1, hi[a] = c[a] + 1;
    std::array<Index, D> k = lo;
    while (true) {
      Index index = 0, stride = 1;
      bool inside = true;
      for (int a = 0; a < D; ++a) {
        Index q = k[a];
        if (q < 0 || q >= cells_[a]) {
          if (!periodic_[a]) inside = false;
          q = q < 0 ? q + cells_[a] : q - cells_[a];
        }
        index += q * stride;
        stride *= cells_[a];
      }
      if (inside && flags[static_cast<std::size_t>(index)]) return true;
      int a = 0;
      while (a < D && ++k[a] > hi[a]) k[a] = lo[a], ++a;
      if (a == D) return false;
    }
  }
  /// out[c] = any_cell_around(c, flags) for every cell c, by one pass per axis (each cell ORs its
  /// two neighbours along it: 3 D reads a cell, where any_cell_around reads 3^D). `scratch` holds
  /// the passes between; both are resized to num_cells().
  void dilate(std::span<const std::uint8_t> flags, std::vector<std::uint8_t>& out,
              std::vector<std::uint8_t>& scratch) const;
  /// As for_each_neighbour, around an arbitrary point x: every particle j with |r_j - x| < re.
  template <class F>
  void for_each_neighbour_of_point(std::span<const Vec<D>> positions, const Vec<D>& x, Real re, F&& f) const {
    visit(positions, x, cell_index(x), Index{-1}, re, f);
  }

 private:
  template <class F>
  void visit(std::span<const Vec<D>> positions, const Vec<D>& x, Index cell, Index skip, Real re, F& f) const {
    const std::array<Index, D> c = cell_coords(cell);
    // The (up to) three distinct cells along each axis around c.
    std::array<std::array<Index, 3>, D> around{};
    std::array<int, D> count{};
    for (int a = 0; a < D; ++a) {
      count[a] = 0;
      for (Index o = -1; o <= 1; ++o) {
        Index k = c[a] + o;
        if (k < 0 || k >= cells_[a]) {
          if (!periodic_[a]) continue;
          k = (k < 0) ? k + cells_[a] : k - cells_[a];
        }
        around[a][static_cast<std::size_t>(count[a]++)] = k;
      }
    }
    const Real re2 = re * re;
    // Scans the particles sorted_[first, last) of consecutive cells.
    auto scan = [&](Index first, Index last) {
      for (Index s = first; s < last; ++s) {
        const Index j = sorted_[static_cast<std::size_t>(s)];
        if (j == skip) continue;
        const Vec<D> d = displacement(x, positions[static_cast<std::size_t>(j)]);
        const Real r2 = d.squaredNorm();
        if (!(r2 < re2)) continue;
        const Real r = std::sqrt(r2);
        if (r < re) f(j, static_cast<const Vec<D>&>(d), r);
      }
    };
    // Along axis 0 (the fastest) the cells around c are consecutive in memory unless the axis
    // wraps: one range per row then.
    const bool consecutive = around[0][static_cast<std::size_t>(count[0] - 1)] - around[0][0] == Index{count[0] - 1};
    auto scan_row = [&](Index row) {
      if (consecutive) {
        scan(cell_start_[static_cast<std::size_t>(row + around[0][0])],
             cell_start_[static_cast<std::size_t>(row + around[0][static_cast<std::size_t>(count[0] - 1)] + 1)]);
      } else {
        for (int a = 0; a < count[0]; ++a) {
          const auto cell_id = static_cast<std::size_t>(row + around[0][static_cast<std::size_t>(a)]);
          scan(cell_start_[cell_id], cell_start_[cell_id + 1]);
        }
      }
    };
    if constexpr (D == 2) {
      for (int b = 0; b < count[1]; ++b) scan_row(around[1][static_cast<std::size_t>(b)] * cells_[0]);
    } else {
      for (int e = 0; e < count[2]; ++e) {
        const Index plane = around[2][static_cast<std::size_t>(e)] * cells_[1];
        for (int b = 0; b < count[1]; ++b) {
          scan_row((plane + around[1][static_cast<std::size_t>(b)]) * cells_[0]);
        }
      }
    }
  }

  Vec<D> lower_;
  Vec<D> upper_;
  Vec<D> extent_;
  Vec<D> inv_extent_;
  Vec<D> width_;
  Vec<D> inv_width_;
  Real cell_size_ = 0;
  Periodicity periodic_{};
  std::array<Index, D> cells_{};
  Index num_cells_ = 0;
  std::vector<Index> cell_of_;
  std::vector<Index> cell_start_;
  std::vector<Index> sorted_;
};

extern template class CellGrid<2>;
extern template class CellGrid<3>;

}  // namespace wcmps::mps
