// Initial particles on the lattice (see particle_generator.hpp).
#include "wcmps/simulation/particle_generator.hpp"

#include <array>
#include <cmath>
#include <unordered_set>

namespace wcmps {

namespace {
// Lattice index of a coordinate: x = (k + 1/2) dl.
inline Index lattice_index(Real x, Real dl) { return static_cast<Index>(std::llround(x / dl - 0.5)); }

template <int D>
std::uint64_t lattice_key(const Vec<D>& x, Real dl) {
  // 21 bits per axis, offset so negative indices fit: enough for 2 million points per axis.
  std::uint64_t key = 0;
  for (int a = 0; a < D; ++a) key = (key << 21) | (static_cast<std::uint64_t>(lattice_index(x[a], dl) + (1 << 20)) & 0x1FFFFF);
  return key;
}
}  // namespace

template <int D>
std::vector<Vec<D>> lattice_points_in_box(const Vec<D>& min, const Vec<D>& max, Real dl) {
  const Real eps = 1e-9 * dl;
  std::array<Index, D> lo{}, hi{};
  for (int a = 0; a < D; ++a) {
    lo[a] = static_cast<Index>(std::ceil((min[a] - eps) / dl - 0.5));
    hi[a] = static_cast<Index>(std::ceil((max[a] - eps) / dl - 0.5)) - 1;  // last k with (k+1/2)dl < max
  }
  std::vector<Vec<D>> out;
  std::array<Index, D> k = lo;
  for (int a = 0; a < D; ++a)
    if (hi[a] < lo[a]) return out;
  while (true) {
    Vec<D> x;
    for (int a = 0; a < D; ++a) x[a] = (static_cast<Real>(k[a]) + 0.5) * dl;
    out.push_back(x);
    int a = 0;
    while (a < D && ++k[a] > hi[a]) {
      k[a] = lo[a];
      ++a;
    }
    if (a == D) break;
  }
  return out;
}

std::vector<Vec<2>> lattice_points_in_polygon(const std::vector<std::vector<Real>>& v, Real dl) {
  Vec<2> lo(v[0][0], v[0][1]), hi = lo;
  for (const auto& p : v) {
    lo = lo.cwiseMin(Vec<2>(p[0], p[1]));
    hi = hi.cwiseMax(Vec<2>(p[0], p[1]));
  }
  std::vector<Vec<2>> out;
  for (const Vec<2>& x : lattice_points_in_box<2>(lo, hi, dl)) {
    bool inside = false;  // even-odd crossing rule
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      const Real xi = v[i][0], yi = v[i][1], xj = v[j][0], yj = v[j][1];
      if ((yi > x[1]) != (yj > x[1]) && x[0] < (xj - xi) * (x[1] - yi) / (yj - yi) + xi) inside = !inside;
    }
    if (inside) out.push_back(x);
  }
  return out;
}

template <int D>
GenerationReport generate_particles(const Scene& scene, const SceneContext<D>& context,
                                    const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries,
                                    ParticleSet<D>& ps) {
  GenerationReport report;
  const Real dl = scene.spacing;
  // Ghosts first: they claim their lattice points.
  std::vector<Vec<D>> ghost_x, ghost_n;
  std::vector<std::int32_t> ghost_owner;
  std::unordered_set<std::uint64_t> taken;
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    GhostLayer<D> layer = boundaries[b]->generate(context);
    for (std::size_t k = 0; k < layer.position.size(); ++k) {
      if (!taken.insert(lattice_key<D>(layer.position[k], dl)).second) continue;  // shared corner of two walls
      ghost_x.push_back(layer.position[k]);
      ghost_n.push_back(layer.normal[k]);
      ghost_owner.push_back(static_cast<std::int32_t>(b));
    }
  }
  std::unordered_set<std::uint64_t> ghost_keys = taken;
  std::vector<Vec<D>> phase_x, phase_u;
  std::vector<std::int32_t> phase_of;
  for (const BodySpec& body : scene.bodies) {
    std::vector<Vec<D>> pts;
    if (body.shape == "box") {
      Vec<D> lo, hi;
      for (int a = 0; a < D; ++a) lo[a] = body.min[a], hi[a] = body.max[a];
      pts = lattice_points_in_box<D>(lo, hi, dl);
    } else if constexpr (D == 2) {
      pts = lattice_points_in_polygon(body.vertices, dl);
    }
    Vec<D> u;
    for (int a = 0; a < D; ++a) u[a] = body.velocity[a];
    for (const Vec<D>& x : pts) {
      const auto key = lattice_key<D>(x, dl);
      if (ghost_keys.count(key)) {
        ++report.removed_inside_walls;
        continue;
      }
      if (!taken.insert(key).second) {
        ++report.removed_duplicates;
        continue;
      }
      phase_x.push_back(x);
      if (const auto& vp = body.velocity_profile) {
        const Real d = (x[vp->axis] - vp->centre) / vp->half_width;
        phase_u.push_back(u * (1 - d * d));  // parabolic profile across vp->axis
      } else {
        phase_u.push_back(u);
      }
      phase_of.push_back(body.phase_index);
    }
  }
  const std::size_t np = phase_x.size(), ng = ghost_x.size();
  ps.resize(np + ng);
  auto& normal = ps.template add_field<Vec<D>>("wall_normal");
  for (std::size_t i = 0; i < np; ++i) {
    ps.id()[i] = static_cast<Index>(i);
    ps.position()[i] = phase_x[i];
    ps.velocity()[i] = phase_u[i];
    ps.phase()[i] = phase_of[i];
    ps.kind()[i] = static_cast<std::uint8_t>(ParticleKind::phase);
    ps.density()[i] = scene.phases[static_cast<std::size_t>(phase_of[i])].density;
    normal[i] = Vec<D>::Zero();
  }
  for (std::size_t k = 0; k < ng; ++k) {
    const std::size_t i = np + k;
    ps.id()[i] = static_cast<Index>(i);
    ps.position()[i] = ghost_x[k];
    ps.velocity()[i] = Vec<D>::Zero();
    ps.phase()[i] = ghost_owner[k];
    ps.kind()[i] = static_cast<std::uint8_t>(ParticleKind::wall);
    ps.density()[i] = scene.phases.front().density;  // unused: ghosts are never accelerated
    normal[i] = ghost_n[k];
  }
  report.phase_particles = np;
  report.wall_particles = ng;
  return report;
}

template std::vector<Vec<2>> lattice_points_in_box<2>(const Vec<2>&, const Vec<2>&, Real);
template std::vector<Vec<3>> lattice_points_in_box<3>(const Vec<3>&, const Vec<3>&, Real);
template GenerationReport generate_particles<2>(const Scene&, const SceneContext<2>&,
                                                const std::vector<std::unique_ptr<BoundaryModel<2>>>&, ParticleSet<2>&);
template GenerationReport generate_particles<3>(const Scene&, const SceneContext<3>&,
                                                const std::vector<std::unique_ptr<BoundaryModel<3>>>&, ParticleSet<3>&);

}  // namespace wcmps
