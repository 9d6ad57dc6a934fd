// The flow front of the main body of a phase (see front_tracker.hpp).
#include "wcmps/measure/front_tracker.hpp"

#include "wcmps/mps/cell_grid.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

namespace wcmps {

namespace {
// Union-find over particle indices (serial: run at output intervals only).
struct DisjointSets {
  std::vector<Index> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), Index{0}); }
  Index find(Index i) {
    while (parent[static_cast<std::size_t>(i)] != i) {
      parent[static_cast<std::size_t>(i)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(i)])];
      i = parent[static_cast<std::size_t>(i)];
    }
    return i;
  }
  void unite(Index a, Index b) {
    a = find(a), b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};
}  // namespace

template <int D>
FrontMeasure measure_front(const ParticleSet<D>& ps, int phase, int axis, Real link, const Vec<D>& lo,
                           const Vec<D>& hi) {
  // Positions of the phase only, on a grid with cells of the link distance.
  std::vector<Vec<D>> x;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < ps.size(); ++i)
    if (!ps.is_wall(i) && ps.phase()[i] == phase) {
      x.push_back(ps.position()[i]);
      index.push_back(i);
    }
  FrontMeasure m;
  if (x.empty()) return m;
  mps::CellGrid<D> grid(lo, hi, link);
  grid.build(x);
  DisjointSets sets(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    grid.for_each_neighbour(x, static_cast<Index>(i), link,
                            [&](Index j, const Vec<D>&, Real) { sets.unite(static_cast<Index>(i), j); });
  std::vector<std::size_t> size(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); ++i) ++size[static_cast<std::size_t>(sets.find(static_cast<Index>(i)))];
  const auto main = static_cast<Index>(std::max_element(size.begin(), size.end()) - size.begin());
  m.bulk_size = size[static_cast<std::size_t>(main)];
  m.front = -std::numeric_limits<Real>::infinity();
  m.max_height = -std::numeric_limits<Real>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (sets.find(static_cast<Index>(i)) != main) continue;
    m.members.push_back(index[i]);
    m.front = std::max(m.front, x[i][axis]);
    m.max_height = std::max(m.max_height, x[i][D - 1]);
  }
  return m;
}

template FrontMeasure measure_front<2>(const ParticleSet<2>&, int, int, Real, const Vec<2>&, const Vec<2>&);
template FrontMeasure measure_front<3>(const ParticleSet<3>&, int, int, Real, const Vec<3>&, const Vec<3>&);

}  // namespace wcmps
