#pragma once
// The granular surface above each particle (Sec. 3.2.1, static effective pressure; docs/paper_notes.md,
// "Static effective pressure"): the depth
//   h_i = max(y_j) - y_i  over the granular j with |x_j - x_i| < dl (horizontal) and phi_j > 0.5,
// and the surface particle j that attains the maximum (the submerged dynamic effective pressure
// takes its pressure p_j as the grain-fluid interface pressure).
//
// "Up" is -gravity, in any direction; heights are measured along it and the horizontal distance
// in the plane normal to it (docs/validation.md, "Beyond the paper's parameters"). When gravity
// lies along a coordinate axis the horizontal coordinates are the other D - 1 axes, taken by the
// minimum image along periodic ones. Otherwise (an inclined bed: gravity tilted, the domain
// aligned with the bed) each horizontal coordinate is a unit vector normal to up; one that is a
// coordinate axis (normal to gravity) wraps like the axis, and along a periodic axis that gravity
// is not normal to, the candidates' periodic images within the domain's horizontal extent take
// part (the material continued by its period above i). The reach is dl less a relative 1e-9
// (reach()), so that lattice neighbours exactly dl apart are never within it.
//
// Algorithm (O(N log N)): the candidates j are binned into columns of width >= dl along the
// horizontal axes and sorted by (column, height descending, index ascending). A target i looks at
// the 3 (3 x 3 in 3-D) columns around its own, each found in O(1) (a dense table of the columns
// the candidates span; a binary search if that table would be large), and walks each from
// its top only while the particles there are higher than the best found so far; the first one
// within reach ends the walk. A column whose candidates' horizontal bounding box is >= dl away is
// skipped whole, so lattice columns exactly dl apart (never within reach: the reach is strict) cost
// nothing. The walk thus visits, besides the answer, only the out-of-reach particles of the
// neighbouring columns that stand higher than i's surface: O(1) for a surface of bounded slope;
// only a vertical step of height H right next to a disordered column costs O(H / dl) per target.
// Gather-only: each target writes only its own outputs, every tie is broken by the particle
// index, so the result is the same on any number of threads.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "wcmps/base/real.hpp"

namespace wcmps::effective_pressure {

template <int D>
class GranularSurface {
  static_assert(D == 2 || D == 3, "wcmps supports D = 2 and D = 3");

 public:
  /// gravity: finite and non-zero (up = -gravity / |gravity|). spacing: dl, the horizontal reach
  /// (finite, > 0). periodic / lower / upper: the periodic axes and the domain box (the period
  /// along a periodic axis is upper - lower, finite and > 0; a periodic axis along gravity is
  /// ignored). Throws std::invalid_argument naming the offending value otherwise, and when an
  /// inclined gravity would need more than max_images periodic images along one axis.
  GranularSurface(const Vec<D>& gravity, Real spacing, const std::array<bool, D>& periodic = {},
                  const Vec<D>& lower = Vec<D>::Zero(), const Vec<D>& upper = Vec<D>::Zero());

  /// Whether gravity lies along a coordinate axis; then that axis and the sign of "up" along it
  /// (+1 or -1); otherwise vertical_axis() is -1.
  bool axis_aligned() const noexcept { return vertical_ >= 0; }
  int vertical_axis() const noexcept { return vertical_; }
  Real up_sign() const noexcept { return up_; }
  /// The unit vector up = -gravity / |gravity|.
  const Vec<D>& up() const noexcept { return up_vector_; }
  /// Images of the candidates per periodic axis on each side, at the most.
  static constexpr int max_images = 64;
  Real spacing() const noexcept { return dl_; }
  /// The horizontal reach actually used: dl (1 - reach_tolerance). Lattice neighbours exactly dl
  /// apart come out of the subtraction of their coordinates as dl plus or minus a few ulps; with
  /// the strict |x_ij| < dl taken literally, some would be in reach and some not, at random. The
  /// relative 1e-9 puts them all out of reach, as Eq. (h_i) means (on a lattice, only i's own
  /// column), and changes nothing for particles that are not exactly dl apart.
  Real reach() const noexcept { return reach_; }
  static constexpr Real reach_tolerance = 1e-9;

  /// For every particle i with target[i] != 0: depth[i] = h_i = max(0, s_j - s_i) (s = height
  /// along up) and surface[i] = j, the highest candidate (candidate[j] != 0) within horizontal
  /// reach |x_j - x_i| < reach() (i itself included when it is a candidate); among equally high ones
  /// the lowest index. Without any candidate in reach (an isolated particle), or when x_i is not
  /// finite: depth[i] = 0, surface[i] = -1. Candidates with a non-finite position are ignored.
  /// depth is clamped at 0: a particle can stand above its surface only if it is itself no
  /// candidate (phi_i <= 0.5). Other entries of depth and surface are left untouched.
  /// Throws std::invalid_argument (before any parallel work) when a span's size differs from
  /// x.size(). Not const: it reuses scratch buffers (one call at a time per object).
  /// With top_offset != 0 the surface is that far above the highest candidate's centre:
  /// depth[i] = max(0, s_j + top_offset - s_i) (dl / 2: the top of the material).
  void find(std::span<const Vec<D>> x, std::span<const std::uint8_t> target, std::span<const std::uint8_t> candidate,
            std::span<Real> depth, std::span<Index> surface, Real top_offset = 0);

 private:
  static constexpr int H = D - 1;              // number of horizontal axes
  using Coords = std::array<std::int64_t, H>;  // column coordinates along the horizontal axes

  /// The height along up, and horizontal coordinate k (wrapped where it is a periodic axis).
  Real height(const Vec<D>& x) const noexcept;
  Real horizontal(int k, const Vec<D>& x) const noexcept;
  /// Wrapped horizontal coordinate along horizontal axis k, and its column.
  Real wrap(int k, Real v) const noexcept;
  std::int64_t column(int k, Real u) const noexcept;
  /// The index of the column at coords c into column_start_ etc., or -1 if it holds no candidate.
  std::int64_t find_column(const Coords& c) const noexcept;

  int vertical_ = 0;  // -1: gravity off the axes
  Real up_ = 1;
  Vec<D> up_vector_ = Vec<D>::Zero();
  std::array<Vec<D>, H> tangent_{};                // off the axes: the unit horizontal directions
  std::array<int, H> tangent_axis_{};              // off the axes: the coordinate axis tangent k is, or -1
  std::vector<Vec<D>> image_shift_;                // off the axes: the periodic shifts of the candidates' images
  std::array<Real, H> extent_lo_{}, extent_hi_{};  // off the axes: the domain's horizontal extent, +- dl
  Real dl_ = 0;
  Real reach_ = 0;
  std::array<bool, H> periodic_{};      // periodic horizontal axes
  std::array<Real, H> lower_{};         // periodic: lower end of the domain
  std::array<Real, H> period_{};        // periodic: upper - lower
  std::array<std::int64_t, H> ncol_{};  // periodic: number of columns over the period
  std::array<Real, H> width_{};         // column width (>= dl)
  std::array<Real, H> origin_{};        // column 0 starts here (non-periodic: set per call)

  // Scratch of find(). The candidates' columns span cmin_ .. cmin_ + crange_ - 1 per axis; a
  // column's id packs its coordinates, (c0 - cmin0) + crange0 (c1 - cmin1). The candidates sorted
  // by (id, height desc, index asc); per column with candidates: id, first entry, horizontal
  // bounding box; dense_ maps an id to its column when the id range is small (else a binary
  // search over column_id_).
  struct Entry {
    std::int64_t id;
    Real s;
    Index j;
    std::array<Real, H> u;
  };
  std::vector<Entry> entries_;
  std::vector<Coords> coords_;
  Coords cmin_{};
  Coords crange_{};
  std::size_t id_axes_ = H;  // axes packed into the id (H; 1 in the unreachable overflow case)
  std::vector<std::int64_t> column_id_;
  std::vector<std::size_t> column_start_;
  std::vector<std::array<Real, H>> column_min_;
  std::vector<std::array<Real, H>> column_max_;
  std::vector<std::int64_t> dense_;
};

extern template class GranularSurface<2>;
extern template class GranularSurface<3>;

}  // namespace wcmps::effective_pressure
