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

// The period upper - lower along periodic axis a; std::invalid_argument unless finite and > 0.
template <int D>
Real period_along(int a, const Vec<D>& lower, const Vec<D>& upper) {
  const Real period = upper[a] - lower[a];
  if (!std::isfinite(period) || !(period > 0))
    throw std::invalid_argument(fmt::format(
        "granular surface: periodic axis {} needs a domain with upper > lower, got {} and {}", a, lower[a], upper[a]));
  return period;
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
  int nonzero = 0, last_nonzero = -1;
  for (int a = 0; a < D; ++a) {
    if (!std::isfinite(gravity[a]))
      throw std::invalid_argument(
          fmt::format("gravity {} is not finite; the granular surface needs a vertical direction", show<D>(gravity)));
    if (gravity[a] != 0) {
      ++nonzero;
      last_nonzero = a;
    }
  }
  if (nonzero == 0)
    throw std::invalid_argument(
        fmt::format("gravity {} is zero: the depth below the granular surface (Eq. h_i) needs a vertical direction",
                    show<D>(gravity)));
  dl_ = spacing;
  reach_ = spacing * (1 - reach_tolerance);
  up_vector_ = -gravity / gravity.norm();
  // The horizontal coordinates: the axes normal to gravity first (they wrap where periodic); off
  // the axes, the rest are unit vectors normal to up and to those.
  vertical_ = nonzero == 1 ? last_nonzero : -1;
  if (vertical_ >= 0) {
    up_ = gravity[vertical_] < 0 ? Real(1) : Real(-1);
    up_vector_ = Vec<D>::Zero();
    up_vector_[vertical_] = up_;
  }
  int k = 0;
  for (int a = 0; a < D; ++a) {
    if (gravity[a] != 0) continue;
    const auto kk = static_cast<std::size_t>(k);
    tangent_axis_[kk] = a;
    tangent_[kk] = Vec<D>::Unit(a);
    ++k;
  }
  if (vertical_ < 0) {
    // D = 2: the one horizontal direction; D = 3: one or two directions normal to up (and to the
    // axis already taken).
    if constexpr (D == 2) {
      tangent_[0] = Vec<D>(up_vector_[1], -up_vector_[0]);
      tangent_axis_[0] = -1;
    } else {
      const auto cross = [](const Vec<D>& a, const Vec<D>& b) {
        return Vec<D>(a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]);
      };
      while (k < H) {
        const auto kk = static_cast<std::size_t>(k);
        // Normal to up and to the tangent before it (or to the first axis up is not nearly along).
        const Vec<D> other = k > 0 ? tangent_[0] : Vec<D>(Vec<D>::Unit(std::abs(up_vector_[0]) < 0.9 ? 0 : 1));
        tangent_[kk] = cross(up_vector_, other).normalized();
        tangent_axis_[kk] = -1;
        ++k;
      }
    }
  }
  for (int h = 0; h < H; ++h) {
    const auto kk = static_cast<std::size_t>(h);
    width_[kk] = dl_;
    const int a = tangent_axis_[kk];
    periodic_[kk] = a >= 0 && periodic[static_cast<std::size_t>(a)];
    if (periodic_[kk]) {
      const Real period = period_along<D>(a, lower, upper);
      lower_[kk] = lower[a];
      period_[kk] = period;
      const Real n = std::floor(period / dl_);
      ncol_[kk] = n < 1 ? 1 : static_cast<std::int64_t>(std::min<Real>(n, max_column));
      width_[kk] = period / static_cast<Real>(ncol_[kk]);  // >= dl (or the whole period if shorter)
      origin_[kk] = lower[a];
    }
  }
  if (vertical_ >= 0) return;

  // Off the axes: the domain's horizontal extent (+- dl) and the periodic images along the
  // periodic axes that gravity is not normal to. An image shifted by n L e_a moves
  // horizontally by n L sqrt(1 - up_a^2); those within the extent can stand above a particle.
  for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) {
    Real lo = 0, hi = 0;
    for (int a = 0; a < D; ++a) {
      const Real t = tangent_[kk][a];
      lo += t * (t > 0 ? lower[a] : upper[a]);
      hi += t * (t > 0 ? upper[a] : lower[a]);
    }
    extent_lo_[kk] = lo - dl_;
    extent_hi_[kk] = hi + dl_;
  }
  image_shift_.assign(1, Vec<D>::Zero());
  for (int a = 0; a < D; ++a) {
    if (!periodic[static_cast<std::size_t>(a)] || gravity[a] == 0) continue;
    const Real period = period_along<D>(a, lower, upper);
    const Real step = period * std::sqrt(std::max<Real>(0, 1 - up_vector_[a] * up_vector_[a]));
    if (!(step > 0)) continue;  // periodic along gravity itself: ignored
    Real span = 0;
    for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk)
      span += (extent_hi_[kk] - extent_lo_[kk]) * (extent_hi_[kk] - extent_lo_[kk]);
    const Real needed = std::ceil(std::sqrt(span) / step);
    if (!(needed <= max_images))
      throw std::invalid_argument(
          fmt::format("granular surface: gravity {} is so nearly along periodic axis {} (period {}) that the material "
                      "above a particle spans more than {} periods; tilt the domain with the bed instead",
                      show<D>(gravity), a, period, max_images));
    const int n = static_cast<int>(needed);
    const std::vector<Vec<D>> before = image_shift_;
    image_shift_.clear();
    for (const Vec<D>& b : before)
      for (int m = -n; m <= n; ++m) image_shift_.push_back(b + static_cast<Real>(m) * period * Vec<D>::Unit(a));
  }
}

template <int D>
Real GranularSurface<D>::height(const Vec<D>& x) const noexcept {
  return vertical_ >= 0 ? up_ * x[vertical_] : up_vector_.dot(x);
}

template <int D>
Real GranularSurface<D>::horizontal(int k, const Vec<D>& x) const noexcept {
  const auto kk = static_cast<std::size_t>(k);
  const int a = tangent_axis_[kk];
  return a >= 0 ? wrap(k, x[a]) : tangent_[kk].dot(x);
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
                              std::span<const std::uint8_t> candidate, std::span<Real> depth, std::span<Index> surface,
                              Real top_offset) {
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
  const auto add_entry = [&](const Vec<D>& xj, std::size_t j) {
    Entry e{};
    e.s = height(xj);
    e.j = static_cast<Index>(j);
    for (int k = 0; k < H; ++k) e.u[static_cast<std::size_t>(k)] = horizontal(k, xj);
    if (vertical_ < 0)  // an image is kept only within the domain's horizontal extent
      for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk)
        if (tangent_axis_[kk] < 0 && !(e.u[kk] >= extent_lo_[kk] && e.u[kk] <= extent_hi_[kk])) return;
    for (std::size_t kk = 0; kk < static_cast<std::size_t>(H); ++kk) lowest[kk] = std::min(lowest[kk], e.u[kk]);
    entries_.push_back(e);
  };
  for (std::size_t j = 0; j < n; ++j) {
    if (candidate[j] == 0 || !finite<D>(x[j])) continue;
    if (vertical_ >= 0) {
      add_entry(x[j], j);
    } else {
      for (const Vec<D>& shift : image_shift_) add_entry(x[j] + shift, j);
    }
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
    const Real si = height(x[i]);
    std::array<Real, H> ui{};
    Coords home{};
    for (int k = 0; k < H; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      ui[kk] = horizontal(k, x[i]);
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
      depth[i] = std::max(Real(0), top_offset == 0 ? best_s - si : best_s - si + top_offset);
      surface[i] = best_j;
    }
  }
}

template class GranularSurface<2>;
template class GranularSurface<3>;

}  // namespace wcmps::effective_pressure
