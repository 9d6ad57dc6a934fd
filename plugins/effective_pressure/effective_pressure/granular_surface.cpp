// The granular surface finder: columns of width >= dl along the horizontal axes, each column's
// candidates sorted by height; every target walks the 3 (3 x 3) columns around its own from the
// top (see the header for the cost and the tie rule).
#include "granular_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace wcmps::effective_pressure {

namespace {

template <int D>
std::string show(const Vec<D>& v) {
  std::string s = "[";
  for (int a = 0; a < D; ++a) s += fmt::format("{}{}", a ? ", " : "", v[a]);
  return s + "]";
}

template <int D>
bool finite(const Vec<D>& v) noexcept {
  for (int a = 0; a < D; ++a)
    if (!std::isfinite(v[a])) return false;
  return true;
}

// Column coordinates are clamped to this magnitude before the integer conversion (a far-off but
// finite coordinate must not overflow; such a particle has no neighbour column anyway).
constexpr Real max_column = 1e15;

}  // namespace

template <int D>
GranularSurface<D>::GranularSurface(const Vec<D>& gravity, Real spacing, const std::array<bool, D>& periodic,
                                    const Vec<D>& lower, const Vec<D>& upper) {
  if (!std::isfinite(spacing) || !(spacing > 0))
    throw std::invalid_argument(
        fmt::format("granular surface: the particle spacing must be finite and > 0, got {}", spacing));
  int nonzero = 0;
  for (int a = 0; a < D; ++a) {
    if (!std::isfinite(gravity[a]))
      throw std::invalid_argument(
          fmt::format("gravity {} is not finite; the granular surface needs a vertical axis", show<D>(gravity)));
    if (gravity[a] != 0) {
      ++nonzero;
      vertical_ = a;
    }
  }
  if (nonzero != 1)
    throw std::invalid_argument(fmt::format(
        "gravity {} must lie along one coordinate axis (exactly one non-zero component) for the depth below "
        "the granular surface (Eq. h_i); found {} non-zero components",
        show<D>(gravity), nonzero));
  up_ = gravity[vertical_] < 0 ? Real(1) : Real(-1);
  dl_ = spacing;
  reach_ = spacing * (1 - reach_tolerance);
  int k = 0;
  for (int a = 0; a < D; ++a) {
    if (a == vertical_) continue;
    axis_[static_cast<std::size_t>(k)] = a;
    const auto kk = static_cast<std::size_t>(k);
    periodic_[kk] = periodic[static_cast<std::size_t>(a)];
    width_[kk] = dl_;
    if (periodic_[kk]) {
      const Real period = upper[a] - lower[a];
      if (!std::isfinite(period) || !(period > 0))
        throw std::invalid_argument(
            fmt::format("granular surface: periodic axis {} needs a domain with upper > lower, got {} and {}", a,
                        lower[a], upper[a]));
      lower_[kk] = lower[a];
      period_[kk] = period;
      const Real n = std::floor(period / dl_);
      ncol_[kk] = n < 1 ? 1 : static_cast<std::int64_t>(std::min<Real>(n, max_column));
      width_[kk] = period / static_cast<Real>(ncol_[kk]);  // >= dl (or the whole period if shorter)
      origin_[kk] = lower[a];
    }
    ++k;
  }
}

template <int D>
Real GranularSurface<D>::wrap(int k, Real v) const noexcept {
  const auto kk = static_cast<std::size_t>(k);
  if (!periodic_[kk]) return v;
  const Real s = v - lower_[kk];
  Real u = lower_[kk] + (s - period_[kk] * std::floor(s / period_[kk]));
  if (u >= lower_[kk] + period_[kk]) u -= period_[kk];  // rounding can land on upper
  if (u < lower_[kk]) u = lower_[kk];
  return u;
}

template <int D>
std::int64_t GranularSurface<D>::column(int k, Real u) const noexcept {
  const auto kk = static_cast<std::size_t>(k);
  Real q = std::floor((u - origin_[kk]) / width_[kk]);
  q = std::clamp(q, -max_column, max_column);
  auto c = static_cast<std::int64_t>(q);
  if (periodic_[kk]) c = std::clamp<std::int64_t>(c, 0, ncol_[kk] - 1);
  return c;
}

template <int D>
std::int64_t GranularSurface<D>::find_column(const Coords& c) const noexcept {
  std::int64_t id = 0, stride = 1;
  for (std::size_t kk = 0; kk < id_axes_; ++kk) {
    const std::int64_t r = c[kk] - cmin_[kk];
    if (r < 0 || r >= crange_[kk]) return -1;
    id += stride * r;
    stride *= crange_[kk];
  }
  if (!dense_.empty()) return dense_[static_cast<std::size_t>(id)];
  const auto it = std::lower_bound(column_id_.begin(), column_id_.end(), id);
  if (it == column_id_.end() || *it != id) return -1;
  return static_cast<std::int64_t>(it - column_id_.begin());
}

template <int D>
void GranularSurface<D>::find(std::span<const Vec<D>> x, std::span<const std::uint8_t> target,
                              std::span<const std::uint8_t> candidate, std::span<Real> depth,
                              std::span<Index> surface) {
  const std::size_t n = x.size();
  const auto check = [&](const char* what, std::size_t size) {
    if (size != n)
      throw std::invalid_argument(fmt::format("granular surface: {} has {} entries for {} particles", what, size, n));
  };
  check("the target mask", target.size());
  check("the candidate mask", candidate.size());
  check("the depth output", depth.size());
  check("the surface output", surface.size());

  // Candidates: finite positions only; non-periodic columns start half a spacing below the lowest
  // candidate coordinate, so lattice columns sit in the middle of theirs.
  entries_.clear();
  coords_.clear();
  std::array<Real, H> lowest;
  lowest.fill(std::numeric_limits<Real>::infinity());
  for (std::size_t j = 0; j < n; ++j) {
    if (candidate[j] == 0 || !finite<D>(x[j])) continue;
    Entry e{};
    e.s = up_ * x[j][vertical_];
    e.j = static_cast<Index>(j);
    for (int k = 0; k < H; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      e.u[kk] = wrap(k, x[j][axis_[kk]]);
      lowest[kk] = std::min(lowest[kk], e.u[kk]);
    }
    entries_.push_back(e);
  }
  std::array<std::int64_t, H> cmax{};
  for (int k = 0; k < H; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (!periodic_[kk]) origin_[kk] = entries_.empty() ? 0 : lowest[kk] - Real(0.5) * dl_;
    cmin_[kk] = std::numeric_limits<std::int64_t>::max();
    cmax[kk] = std::numeric_limits<std::int64_t>::min();
  }
  coords_.resize(entries_.size());
  for (std::size_t m = 0; m < entries_.size(); ++m) {
    for (int k = 0; k < H; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      const std::int64_t c = column(k, entries_[m].u[kk]);
      coords_[m][kk] = c;
      cmin_[kk] = std::min(cmin_[kk], c);
      cmax[kk] = std::max(cmax[kk], c);
    }
  }
  // Pack the coordinates into one id (the ranges are at most 2e15 + 1 per axis; in 3-D a product
  // beyond 2^62, possible only for absurdly spread particles, falls back to sorting by axis 0).
  bool packed = true;
  std::int64_t ids = 1;
  for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) {
    crange_[kk] = entries_.empty() ? 0 : cmax[kk] - cmin_[kk] + 1;
    if (crange_[kk] > 0 && ids > (std::int64_t{1} << 62) / crange_[kk])
      packed = false;
    else
      ids *= std::max<std::int64_t>(crange_[kk], 1);
  }
  // Otherwise only the first axis goes into the id: columns then merge along axis 1 (still exact,
  // as every particle is tested for reach, only slower). Unreachable for any real domain.
  id_axes_ = packed ? static_cast<std::size_t>(H) : 1;
  if (!packed) ids = crange_[0];
  for (std::size_t m = 0; m < entries_.size(); ++m) {
    std::int64_t id = 0, stride = 1;
    for (std::size_t kk = 0; kk < id_axes_; ++kk) {
      id += stride * (coords_[m][kk] - cmin_[kk]);
      stride *= crange_[kk];
    }
    entries_[m].id = id;
  }
  // A total order (the index breaks every tie): the same on every run and thread count.
  std::sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    if (a.id != b.id) return a.id < b.id;
    if (a.s != b.s) return a.s > b.s;
    return a.j < b.j;
  });
  column_id_.clear();
  column_start_.clear();
  column_min_.clear();
  column_max_.clear();
  for (std::size_t m = 0; m < entries_.size(); ++m) {
    const Entry& e = entries_[m];
    if (column_id_.empty() || column_id_.back() != e.id) {
      column_id_.push_back(e.id);
      column_start_.push_back(m);
      column_min_.push_back(e.u);
      column_max_.push_back(e.u);
    } else {
      for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) {
        column_min_.back()[kk] = std::min(column_min_.back()[kk], e.u[kk]);
        column_max_.back()[kk] = std::max(column_max_.back()[kk], e.u[kk]);
      }
    }
  }
  column_start_.push_back(entries_.size());
  // A dense id -> column table when it is not much larger than the candidate list.
  dense_.clear();
  if (packed && !entries_.empty() && ids <= static_cast<std::int64_t>(4 * entries_.size() + 4096)) {
    dense_.assign(static_cast<std::size_t>(ids), -1);
    for (std::size_t c = 0; c < column_id_.size(); ++c)
      dense_[static_cast<std::size_t>(column_id_[c])] = static_cast<std::int64_t>(c);
  }

  const Real reach2 = reach_ * reach_;
  constexpr int offsets = (H == 1) ? 3 : 9;
  constexpr std::array<std::int64_t, 3> shift{0, -1, 1};  // i's own column first: the best start
  const auto count = static_cast<Index>(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (Index ii = 0; ii < count; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (target[i] == 0) continue;
    depth[i] = 0;
    surface[i] = -1;
    if (!finite<D>(x[i]) || column_id_.empty()) continue;
    const Real si = up_ * x[i][vertical_];
    std::array<Real, H> ui{};
    Coords home{};
    for (int k = 0; k < H; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      ui[kk] = wrap(k, x[i][axis_[kk]]);
      home[kk] = column(k, ui[kk]);
    }
    Real best_s = -std::numeric_limits<Real>::infinity();
    Index best_j = -1;
    for (int o = 0; o < offsets; ++o) {
      // The neighbouring column and the image of x_i next to it (shifted by a period where the
      // column index wraps), so that distances are plain differences.
      Coords c{};
      std::array<Real, H> t = ui;
      int rest = o;
      for (int k = 0; k < H; ++k) {
        const auto kk = static_cast<std::size_t>(k);
        std::int64_t ck = home[kk] + shift[static_cast<std::size_t>(rest % 3)];
        rest /= 3;
        if (periodic_[kk]) {
          if (ck < 0) {
            ck += ncol_[kk];
            t[kk] += period_[kk];
          } else if (ck >= ncol_[kk]) {
            ck -= ncol_[kk];
            t[kk] -= period_[kk];
          }
        }
        c[kk] = ck;
      }
      const std::int64_t col64 = find_column(c);
      if (col64 < 0) continue;
      const auto col = static_cast<std::size_t>(col64);
      // Skip the column when its bounding box is out of reach (the same differences as below, so
      // the test never discards a particle that the exact test would keep).
      Real gap2 = 0;
      for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) {
        const Real g = std::max({Real(0), column_min_[col][kk] - t[kk], t[kk] - column_max_[col][kk]});
        gap2 += g * g;
      }
      if (!(gap2 < reach2)) continue;
      for (std::size_t m = column_start_[col]; m < column_start_[col + 1]; ++m) {
        const Entry& e = entries_[m];
        if (!(e.s > best_s || (e.s == best_s && e.j < best_j))) break;  // nothing higher below
        Real r2 = 0;
        for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) {
          const Real d = e.u[kk] - t[kk];
          r2 += d * d;
        }
        if (r2 < reach2) {  // the first within reach is this column's highest
          best_s = e.s;
          best_j = e.j;
          break;
        }
      }
    }
    if (best_j >= 0) {
      // Eq. (h_i), Sec. 3.2.1: h_i = max(y_j) - y_i, j granular, |x_ij| < dl, phi_j > 0.5
      depth[i] = std::max(Real(0), best_s - si);
      surface[i] = best_j;
    }
  }
}

template class GranularSurface<2>;
template class GranularSurface<3>;

}  // namespace wcmps::effective_pressure
