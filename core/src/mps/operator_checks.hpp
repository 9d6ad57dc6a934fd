#pragma once
// The argument checks every neighbour-summing operator runs before its parallel loop
// (operators.hpp, "Common contract"): shared by operators.cpp and pair_list.cpp.
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <span>
#include <stdexcept>

namespace wcmps::mps {

/// Validates what every neighbour-summing operator needs; returns the particle count.
template <int D>
Index check_common(const char* op, const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel,
                   std::span<const std::uint8_t> active) {
  validate(kernel);
  grid.require_radius(kernel.re);
  const auto n = static_cast<Index>(x.size());
  if (grid.num_particles() != n) {
    throw std::invalid_argument(
        fmt::format("{}: the cell grid was built for {} particles, the positions have {} (rebuild the grid)", op,
                    grid.num_particles(), n));
  }
  if (!active.empty() && static_cast<Index>(active.size()) != n) {
    throw std::invalid_argument(
        fmt::format("{}: the active mask has {} entries for {} particles", op, active.size(), n));
  }
  return n;
}

inline void check_size(const char* op, const char* what, std::size_t size, Index n) {
  if (static_cast<Index>(size) != n) {
    throw std::invalid_argument(fmt::format("{}: {} has {} entries for {} particles", op, what, size, n));
  }
}

inline void check_positive(const char* op, const char* what, Real value) {
  if (!std::isfinite(value) || !(value > 0)) {
    throw std::invalid_argument(fmt::format("{}: {} must be finite and > 0, got {}", op, what, value));
  }
}

}  // namespace wcmps::mps
