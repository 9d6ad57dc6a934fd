// The cell grid: geometry, binning and the counting sort.
#include "wcmps/mps/cell_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <stdexcept>

namespace wcmps::mps {

template <int D>
CellGrid<D>::CellGrid(const Vec<D>& lower, const Vec<D>& upper, Real reach, Periodicity periodic, int subdivisions)
    : lower_(lower), upper_(upper), reach_(reach), subdivisions_(subdivisions), periodic_(periodic) {
  if (!std::isfinite(reach) || !(reach > 0)) {
    throw std::invalid_argument(fmt::format("cell grid: reach must be finite and > 0, got {}", reach));
  }
  if (subdivisions < 1 || subdivisions > max_subdivisions) {
    throw std::invalid_argument(
        fmt::format("cell grid: subdivisions must be in [1, {}], got {}", max_subdivisions, subdivisions));
  }
  const Real cell_size = reach / Real(subdivisions);
  cell_size_ = cell_size;
  Real total = 1;
  for (int a = 0; a < D; ++a) {
    if (!std::isfinite(lower[a]) || !std::isfinite(upper[a]) || !(upper[a] > lower[a])) {
      throw std::invalid_argument(
          fmt::format("cell grid: axis {} needs finite corners with max > min, got [{}, {}]", a, lower[a], upper[a]));
    }
    const Real extent = upper[a] - lower[a];
    const Real ratio = std::floor(extent / cell_size);
    if (!(ratio < Real(max_cells))) {
      throw std::invalid_argument(
          fmt::format("cell grid: axis {} would have {} cells (extent {}, cell size {}); use a larger "
                      "cell size or a smaller domain",
                      a, ratio, extent, cell_size));
    }
    Index n = std::max<Index>(1, static_cast<Index>(ratio));
    while (n > 1 && extent / Real(n) < cell_size) --n;  // width >= cell_size despite rounding
    if (periodic[a] && n < 2 * subdivisions + 1) {
      throw std::invalid_argument(
          fmt::format("cell grid: periodic axis {} has {} cell(s) (extent {}, cell size {}); it needs at "
                      "least {} so that no neighbour is seen twice",
                      a, n, extent, cell_size, 2 * subdivisions + 1));
    }
    cells_[a] = n;
    extent_[a] = extent;
    inv_extent_[a] = 1 / extent;
    width_[a] = extent / Real(n);
    inv_width_[a] = Real(n) / extent;
    total *= Real(n);
  }
  if (!(total <= Real(max_cells))) {
    throw std::invalid_argument(fmt::format(
        "cell grid: {} cells exceed the limit of {}; use a larger cell size or a smaller domain", total, max_cells));
  }
  num_cells_ = 1;
  for (int a = 0; a < D; ++a) num_cells_ *= cells_[a];
  cell_start_.assign(static_cast<std::size_t>(num_cells_) + 1, 0);
}

template <int D>
void CellGrid<D>::require_radius(Real re) const {
  if (!std::isfinite(re) || !(re > 0)) {
    throw std::invalid_argument(fmt::format("cell grid: search radius must be finite and > 0, got {}", re));
  }
  if (re > reach_) {
    throw std::invalid_argument(fmt::format(
        "cell grid: search radius {} exceeds the grid's reach {}; build the grid with a reach >= r_e", re, reach_));
  }
}

template <int D>
Index CellGrid<D>::cell_index(const Vec<D>& x) const noexcept {
  Index cell = 0;
  Index stride = 1;
  for (int a = 0; a < D; ++a) {
    const Index n = cells_[a];
    Index k = 0;
    if (std::isfinite(x[a])) {
      Real s = x[a] - lower_[a];
      if (periodic_[a]) s -= extent_[a] * std::floor(s * inv_extent_[a]);
      const Real t = s * inv_width_[a];
      if (t >= Real(n)) {
        k = n - 1;
      } else if (t > 0) {
        k = static_cast<Index>(t);
      }
    }
    cell += k * stride;
    stride *= n;
  }
  return cell;
}

// The cells of the particles index_at(0 .. count - 1) (ascending), then their counting sort:
// cell_start_[c] first counts cell c, then (inclusive prefix sum) marks its end; placing the
// particles backwards moves it to the start of c, ascending indices within a cell.
template <int D>
template <class IndexAt>
void CellGrid<D>::sort_into_cells(std::span<const Vec<D>> positions, Index count, const IndexAt& index_at) {
  cell_of_.resize(positions.size());
  sorted_.resize(static_cast<std::size_t>(count));
  // The cell of each particle: independent per particle.
#pragma omp parallel for schedule(static) if (count > 8192)
  for (Index k = 0; k < count; ++k) {
    const auto i = static_cast<std::size_t>(index_at(k));
    cell_of_[i] = cell_index(positions[i]);
  }
  std::fill(cell_start_.begin(), cell_start_.end(), Index{0});
  for (Index k = 0; k < count; ++k)
    ++cell_start_[static_cast<std::size_t>(cell_of_[static_cast<std::size_t>(index_at(k))])];
  Index running = 0;
  for (std::size_t c = 0; c < static_cast<std::size_t>(num_cells_); ++c) {
    running += cell_start_[c];
    cell_start_[c] = running;
  }
  cell_start_[static_cast<std::size_t>(num_cells_)] = count;
  for (Index k = count - 1; k >= 0; --k) {
    const Index i = index_at(k);
    const auto c = static_cast<std::size_t>(cell_of_[static_cast<std::size_t>(i)]);
    sorted_[static_cast<std::size_t>(--cell_start_[c])] = i;
  }
}

template <int D>
void CellGrid<D>::build(std::span<const Vec<D>> positions) {
  sort_into_cells(positions, static_cast<Index>(positions.size()), [](Index k) { return k; });
}

template <int D>
void CellGrid<D>::build(std::span<const Vec<D>> positions, std::span<const Index> members) {
  sort_into_cells(positions, static_cast<Index>(members.size()),
                  [members](Index k) { return members[static_cast<std::size_t>(k)]; });
}

template <int D>
void CellGrid<D>::dilate(std::span<const std::uint8_t> flags, std::vector<std::uint8_t>& out,
                         std::vector<std::uint8_t>& scratch) const {
  const auto n = static_cast<std::size_t>(num_cells_);
  out.resize(n);
  scratch.resize(n);
  std::span<const std::uint8_t> src = flags;
  Index stride = 1;
  for (int a = 0; a < D; ++a) {
    // The last pass writes out; the passes before alternate so that none reads what it writes.
    std::vector<std::uint8_t>& dst = (D - 1 - a) % 2 == 0 ? out : scratch;
    const Index m = cells_[a], period = m * stride;
    const bool wrap = periodic_[a];
    const Index reach = subdivisions_;
#pragma omp parallel for schedule(static)
    for (Index c = 0; c < num_cells_; ++c) {
      const Index k = (c / stride) % m;  // the cell's coordinate along a
      std::uint8_t any = src[static_cast<std::size_t>(c)];
      for (Index o = 1; o <= reach && !any; ++o) {
        if (k - o >= 0)
          any |= src[static_cast<std::size_t>(c - o * stride)];
        else if (wrap)
          any |= src[static_cast<std::size_t>(c - o * stride + period)];
        if (k + o < m)
          any |= src[static_cast<std::size_t>(c + o * stride)];
        else if (wrap)
          any |= src[static_cast<std::size_t>(c + o * stride - period)];
      }
      dst[static_cast<std::size_t>(c)] = any;
    }
    src = dst;
    stride *= m;
  }
}

template class CellGrid<2>;
template class CellGrid<3>;

}  // namespace wcmps::mps
