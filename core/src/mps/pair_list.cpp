// The number density at r* keeping its pairs, and the pressure gradient over them (pair_list.hpp).
#include "wcmps/mps/pair_list.hpp"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <new>
#include <stdexcept>

#include "operator_checks.hpp"

namespace wcmps::mps {

template <int D>
void PairList<D>::number_density_keeping_pairs(const CellGrid<D>& grid, std::span<const Vec<D>> x, const Kernel& kernel,
                                               std::span<Real> n, std::span<const std::uint8_t> active) {
  const Index count = check_common("number_density_keeping_pairs", grid, x, kernel, active);
  check_size("number_density_keeping_pairs", "the output", n.size(), count);
  if (count > std::numeric_limits<std::int32_t>::max())
    throw std::length_error("number_density_keeping_pairs: more than 2^31 - 1 particles");
  active_.assign(active.begin(), active.end());
  particles_ = static_cast<std::size_t>(count);
  re_ = kernel.re;
  const std::span<const Index> order = grid.sorted_indices();
  const std::size_t total = order.size();
  const bool all = active.empty();
  bool out_of_memory = false;  // nothing is thrown inside the parallel region: a failed allocation is reported after it
#pragma omp parallel
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto nt = static_cast<std::size_t>(omp_get_num_threads());
#pragma omp single
    parts_.resize(nt);  // implicit barrier: every thread sees the parts
    Part& part = parts_[t];
    part.first = total * t / nt;
    part.last = total * (t + 1) / nt;
    part.start.resize(part.last - part.first + 1);
    part.j.clear();
    part.g.clear();
    try {
      // Room for the pairs before the walk, so that the buffers do not grow by doubling (a growth
      // holds the old and the new buffer at once: twice the pairs' memory at the peak). The first
      // build counts them with a walk of its own; later ones allow 10 % more than the last.
      if (part.j.capacity() == 0) {
        std::size_t pairs = 0;
        for (std::size_t k = part.first; k < part.last; ++k) {
          const auto i = static_cast<std::size_t>(order[k]);
          if (all || active[i] != 0)
            grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index, const Vec<D>&, Real) { ++pairs; });
        }
        part.last_pairs = pairs;
      }
      const std::size_t room = part.last_pairs + part.last_pairs / 10 + 64;
      if (part.j.capacity() < room) {
        part.j.reserve(room);
        part.g.reserve(room);
      }
      // Eq. (n): n_i = sum_{j!=i} W(r_ij, r_e), and per pair j and W / r^2
      for (std::size_t k = part.first; k < part.last; ++k) {
        part.start[k - part.first] = part.j.size();
        const auto i = static_cast<std::size_t>(order[k]);
        if (!all && active[i] == 0) continue;
        Real sum = 0;
        grid.for_each_neighbour(x, static_cast<Index>(i), kernel.re, [&](Index j, const Vec<D>&, Real r) {
          const Real w = kernel(r);
          sum += w;
          part.j.push_back(static_cast<std::int32_t>(j));
          part.g.push_back(r != 0 ? w / (r * r) : Real(0));
        });
        n[i] = sum;
      }
      part.start[part.last - part.first] = part.j.size();
      part.last_pairs = part.j.size();
    } catch (const std::bad_alloc&) {
#pragma omp atomic write
      out_of_memory = true;
    }
  }
  if (out_of_memory) {
    parts_.clear();
    throw std::bad_alloc();
  }
}

template <int D>
void PairList<D>::pressure_gradient(const CellGrid<D>& grid, std::span<const Vec<D>> x, Real n0,
                                    std::span<const Real> p, std::span<const Real> rho, std::span<Vec<D>> out) const {
  if (parts_.empty()) throw std::invalid_argument("PairList::pressure_gradient: no pairs kept (build first)");
  const auto count = static_cast<Index>(particles_);
  if (grid.num_particles() != count)
    throw std::invalid_argument("PairList::pressure_gradient: the grid is not the one of the kept pairs");
  check_size("PairList::pressure_gradient", "the positions", x.size(), count);
  check_size("PairList::pressure_gradient", "the pressure", p.size(), count);
  check_size("PairList::pressure_gradient", "the density", rho.size(), count);
  check_size("PairList::pressure_gradient", "the output", out.size(), count);
  check_positive("PairList::pressure_gradient", "n0", n0);
  const std::span<const Index> order = grid.sorted_indices();
  const auto part_count = static_cast<Index>(parts_.size());
  // Eq. (p_grad, erratum 3): <grad p>_i / rho_i = D/(rho_i n0) sum_j (p_j - p_hat_i) W_ij / r_ij^2 r_ij
#pragma omp parallel for schedule(static)
  for (Index pt = 0; pt < part_count; ++pt) {
    const Part& part = parts_[static_cast<std::size_t>(pt)];
    for (std::size_t k = part.first; k < part.last; ++k) {
      const std::size_t begin = part.start[k - part.first], end = part.start[k - part.first + 1];
      const auto i = static_cast<std::size_t>(order[k]);
      if (!active_.empty() && active_[i] == 0) continue;
      Real p_hat = p[i];
      for (std::size_t e = begin; e < end; ++e) p_hat = std::min(p_hat, p[static_cast<std::size_t>(part.j[e])]);
      Vec<D> sum = Vec<D>::Zero();
      for (std::size_t e = begin; e < end; ++e) {
        if (part.g[e] == 0) continue;  // coincident: no direction
        const auto j = static_cast<std::size_t>(part.j[e]);
        sum += ((p[j] - p_hat) * part.g[e]) * grid.displacement(x[i], x[j]);
      }
      out[i] = (Real(D) / (rho[i] * n0)) * sum;
    }
  }
}

template <int D>
std::size_t PairList<D>::pairs() const noexcept {
  std::size_t total = 0;
  for (const Part& part : parts_) total += part.j.size();
  return total;
}

template <int D>
std::size_t PairList<D>::bytes() const noexcept {
  std::size_t total = active_.capacity();
  for (const Part& part : parts_)
    total += part.start.capacity() * sizeof(std::size_t) + part.j.capacity() * sizeof(std::int32_t) +
             part.g.capacity() * sizeof(Real);
  return total;
}

template class PairList<2>;
template class PairList<3>;

}  // namespace wcmps::mps
