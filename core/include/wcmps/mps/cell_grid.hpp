#pragma once
// The cell grid (linked-cell neighbour search): particles are counting-sorted by the cell that
// holds them, and the neighbours of a particle are found in the cells within r_e of it. The grid
// stores no neighbour lists; every operator walks the cells again. Cells narrower than r_e
// (`subdivisions` per reach) scan fewer candidates per neighbour: docs/benchmarks.md, "Narrower
// cells".
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "wcmps/base/real.hpp"

namespace wcmps::mps {

/// A uniform grid of cells over the box [lower, upper] in D dimensions (D = 2, 3).
///
/// The grid serves searches of radius up to `reach`. With s = subdivisions, each axis of the box is
/// cut into n = floor(extent / cell_size) cells (at least 1) of equal width extent / n >= cell_size
/// = reach / s, so the cells within a search radius r_e <= reach lie within s cells of a particle's
/// own along every axis (require_radius checks r_e <= reach).
///
/// A periodic axis has period extent = upper - lower and needs n >= 2 s + 1 cells, so the cells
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

  /// Throws std::invalid_argument if a corner is not finite, upper <= lower on some axis, reach is
  /// not finite and > 0, subdivisions is not in [1, max_subdivisions], a periodic axis has fewer
  /// than 2 subdivisions + 1 cells, or the grid would have more than max_cells cells.
  CellGrid(const Vec<D>& lower, const Vec<D>& upper, Real reach, Periodicity periodic = {}, int subdivisions = 1);

  /// The most cells per reach a grid may be cut into.
  static constexpr int max_subdivisions = 4;

  /// The largest number of cells a grid may have (memory: one Index per cell).
  static constexpr Index max_cells = Index{1} << 31;

  /// Counting sort of the particle indices by cell (stable: ascending index within a cell), so
  /// the result does not depend on the number of threads. The cell of every particle is computed
  /// in parallel; the counting and placing passes are serial O(N + cells).
  void build(std::span<const Vec<D>> positions);
  /// As build, but only the particles `members` (ascending indices into positions) are sorted into
  /// the cells: the walks then see those alone, in the order build() would give them. The work is
  /// O(members + cells). cell_of() is set for the members only: walk from any other point with
  /// for_each_neighbour_of_point.
  void build(std::span<const Vec<D>> positions, std::span<const Index> members);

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
  /// The cell size asked for, reach / subdivisions: a lower bound of every axis' cell width.
  Real cell_size() const noexcept { return cell_size_; }
  /// The largest search radius the grid serves.
  Real reach() const noexcept { return reach_; }
  /// Cells per reach: a search of radius <= reach() meets the cells within this many of its own.
  int subdivisions() const noexcept { return subdivisions_; }
  const Vec<D>& cell_width() const noexcept { return width_; }
  const Vec<D>& lower() const noexcept { return lower_; }
  const Vec<D>& upper() const noexcept { return upper_; }
  /// upper - lower: the period along the periodic axes.
  const Vec<D>& extent() const noexcept { return extent_; }
  const Periodicity& periodic() const noexcept { return periodic_; }

  /// Throws std::invalid_argument unless re is finite, > 0 and <= reach(): the condition for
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
    if (subdivisions_ == 1)
      visit_around(positions, positions[ui], cell_of_[ui], i, re, f);
    else
      visit_clipped(positions, positions[ui], i, re, f);
  }

  /// Whether any of the (up to) (2 s + 1)^D cells within s = subdivisions() of `cell` along every
  /// axis (itself included, wrapped on periodic axes) has flags[c] != 0; flags has one entry per
  /// cell. Those cells hold every particle within reach() of any point of `cell`.
  bool any_cell_around(Index cell, std::span<const std::uint8_t> flags) const noexcept {
    const std::array<Index, D> c = cell_coords(cell);
    std::array<Index, D> lo{}, hi{};
    for (int a = 0; a < D; ++a) lo[a] = c[a] - subdivisions_, hi[a] = c[a] + subdivisions_;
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
  /// out[c] = any_cell_around(c, flags) for every cell c, by one pass per axis (each cell ORs the
  /// 2 s cells around it along the axis: (2 s + 1) D reads a cell, where any_cell_around reads
  /// (2 s + 1)^D). `scratch` holds the passes between; both are resized to num_cells().
  void dilate(std::span<const std::uint8_t> flags, std::vector<std::uint8_t>& out,
              std::vector<std::uint8_t>& scratch) const;
  /// As for_each_neighbour, around an arbitrary point x: every particle j with |r_j - x| < re.
  template <class F>
  void for_each_neighbour_of_point(std::span<const Vec<D>> positions, const Vec<D>& x, Real re, F&& f) const {
    if (subdivisions_ == 1)
      visit_around(positions, x, cell_index(x), Index{-1}, re, f);
    else
      visit_clipped(positions, x, Index{-1}, re, f);
  }

 private:
  template <class IndexAt>
  void sort_into_cells(std::span<const Vec<D>> positions, Index count, const IndexAt& index_at);

  // Tests the particles sorted_[first, last) against x: f(j, d, r) for each j != skip with
  // r = |d| < re, d = r_j - x by the minimum image.
  template <class F>
  void scan(std::span<const Vec<D>> positions, const Vec<D>& x, Index skip, Real re, Index first, Index last,
            F& f) const {
    const Real re2 = re * re;
    for (Index k = first; k < last; ++k) {
      const Index j = sorted_[static_cast<std::size_t>(k)];
      if (j == skip) continue;
      const Vec<D> d = displacement(x, positions[static_cast<std::size_t>(j)]);
      const Real r2 = d.squaredNorm();
      if (!(r2 < re2)) continue;
      const Real r = std::sqrt(r2);
      if (r < re) f(j, static_cast<const Vec<D>&>(d), r);
    }
  }

  // floor(v) as an index for v > -64 (the callers' v are within reach() cells of [-1, n]):
  // truncation of a positive number, without a call to floor.
  static Index floor_index(Real v) noexcept { return static_cast<Index>(v + Real(64)) - 64; }

  // Calls f(j, d, r) for every particle j != skip with r = |d| < re, d = r_j - x, scanning only the
  // cells whose content can lie within re of x: along each axis the cells [x - re, x + re] meets;
  // of those, the rows (cells along axis 0) whose distance from x across the other axes is below
  // re; and in a row only the cells that the chord of the sphere through the row meets. The
  // clipping is conservative by a relative 1e-9 (a scanned cell too many costs a rejected
  // candidate, never a neighbour); the order of the calls is the cells' order, then the sorted
  // indices, so it is fixed by the grid and the positions alone.
  template <class F>
  void visit_clipped(std::span<const Vec<D>> positions, const Vec<D>& x, Index skip, Real re, F& f) const {
    constexpr Real slack = 1e-9;
    const Real re2 = re * re;
    const Real re2_clip = re2 * (1 + slack);
    std::array<Real, D> t{};  // x in cell units, clamped to [-1, n] on non-periodic axes
    std::array<Index, D> lo{}, hi{};
    for (int a = 0; a < D; ++a) {
      if (!std::isfinite(x[a])) return;  // a non-finite position has no neighbours
      const Index n = cells_[a];
      Real s = x[a] - lower_[a];
      if (periodic_[a]) s -= extent_[a] * std::floor(s * inv_extent_[a]);
      const Real u = s * inv_width_[a];
      t[a] = periodic_[a] ? u : std::clamp(u, Real(-1), Real(n));
      const Real reach = re * inv_width_[a] * (1 + slack) + slack;
      lo[a] = floor_index(t[a] - reach);
      hi[a] = floor_index(t[a] + reach);
      if (!periodic_[a]) {
        lo[a] = std::clamp<Index>(lo[a], 0, n - 1);
        hi[a] = std::clamp<Index>(hi[a], 0, n - 1);
      }
    }
    // The squared distance across axis a from x to the content of the cell at unwrapped coordinate
    // q: the cell's slab, extended to infinity beyond the edge cells of a non-periodic axis (they
    // also hold the positions outside the grid).
    auto gap2 = [&](int a, Index q) {
      Real below = Real(q) - t[a], above = t[a] - Real(q + 1);
      if (!periodic_[a] && q == 0) below = 0;
      if (!periodic_[a] && q == cells_[a] - 1) above = 0;
      const Real g = std::max({Real(0), below, above}) * width_[a];
      return g * g;
    };
    auto wrapped = [&](int a, Index q) { return q < 0 ? q + cells_[a] : (q >= cells_[a] ? q - cells_[a] : q); };
    // On a periodic axis of 2 s + 1 cells the range can meet one cell twice, at q and q + n: it is
    // visited once, at q, with the nearer of the two gaps (at most one is below r_e: they sum to
    // (n - 1) widths >= 2 r_e).
    auto last_once = [&](int a) { return periodic_[a] ? std::min(hi[a], lo[a] + cells_[a] - 1) : hi[a]; };
    auto gap2_once = [&](int a, Index q) {
      const Real g = gap2(a, q);
      return periodic_[a] && q + cells_[a] <= hi[a] ? std::min(g, gap2(a, q + cells_[a])) : g;
    };
    // One row: the cells along axis 0 that the chord of half-length sqrt(re^2 - across2) meets,
    // in ascending unwrapped order, as contiguous ranges of the sorted indices.
    auto scan_row = [&](Index row, Real across2) {
      const Real h = std::sqrt(std::max(Real(0), re2_clip - across2)) * inv_width_[0] * (1 + slack) + slack;
      Index first = std::max(lo[0], floor_index(t[0] - h));
      Index last = std::min(hi[0], floor_index(t[0] + h));
      const Index n = cells_[0];
      if (!periodic_[0]) {
        first = std::clamp<Index>(first, 0, n - 1);
        last = std::clamp<Index>(last, 0, n - 1);
      }
      if (periodic_[0]) last = std::min(last, first + n - 1);  // each cell once
      // Contiguous runs of the row, split where the unwrapped coordinates wrap.
      for (Index q = first; q <= last;) {
        const Index w = wrapped(0, q);
        const Index run_last = std::min(last, q + (n - 1 - w));
        scan(positions, x, skip, re, cell_start_[static_cast<std::size_t>(row + w)],
             cell_start_[static_cast<std::size_t>(row + w + (run_last - q) + 1)], f);
        q = run_last + 1;
      }
    };
    if constexpr (D == 2) {
      for (Index q1 = lo[1], e1 = last_once(1); q1 <= e1; ++q1) {
        const Real g1 = gap2_once(1, q1);
        if (g1 >= re2_clip) continue;
        scan_row(wrapped(1, q1) * cells_[0], g1);
      }
    } else {
      for (Index q2 = lo[2], e2 = last_once(2); q2 <= e2; ++q2) {
        const Real g2 = gap2_once(2, q2);
        if (g2 >= re2_clip) continue;
        const Index plane = wrapped(2, q2) * cells_[1];
        for (Index q1 = lo[1], e1 = last_once(1); q1 <= e1; ++q1) {
          const Real g12 = g2 + gap2_once(1, q1);
          if (g12 >= re2_clip) continue;
          scan_row((plane + wrapped(1, q1)) * cells_[0], g12);
        }
      }
    }
  }

  // One subdivision: the 3^D cells around the particle's own, rows of three scanned whole (fewer
  // operations per particle than clipping them, which costs more than it saves with cells as wide
  // as r_e: docs/benchmarks.md, "Narrower cells").
  template <class F>
  void visit_around(std::span<const Vec<D>> positions, const Vec<D>& x, Index cell, Index skip, Real re, F& f) const {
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
    // Along axis 0 (the fastest) the cells around c are consecutive in memory unless the axis
    // wraps: one range per row then.
    const bool consecutive = around[0][static_cast<std::size_t>(count[0] - 1)] - around[0][0] == Index{count[0] - 1};
    auto scan_row = [&](Index row) {
      if (consecutive) {
        scan(positions, x, skip, re, cell_start_[static_cast<std::size_t>(row + around[0][0])],
             cell_start_[static_cast<std::size_t>(row + around[0][static_cast<std::size_t>(count[0] - 1)] + 1)], f);
      } else {
        for (int a = 0; a < count[0]; ++a) {
          const auto cell_id = static_cast<std::size_t>(row + around[0][static_cast<std::size_t>(a)]);
          scan(positions, x, skip, re, cell_start_[cell_id], cell_start_[cell_id + 1], f);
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
  Real reach_ = 0;
  int subdivisions_ = 1;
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
