// Initial particles on the lattice (see particle_generator.hpp).
#include "wcmps/simulation/particle_generator.hpp"

#include "wcmps/measure/herschel_bulkley_poiseuille.hpp"
#include "wcmps/particles/field_names.hpp"
#include "wcmps/simulation/body_points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <unordered_set>

namespace wcmps {

namespace {
// Lattice index of a coordinate: x = (k + 1/2) dl.
inline Index lattice_index(Real x, Real dl) { return static_cast<Index>(std::llround(x / dl - 0.5)); }

// The body's velocity_profile at the coordinate a across it, 1 at its peak: (1 - d^2) for the parabolic
// shape, u_ref(a) / u0 for the reference shape (the steady Herschel-Bulkley Poiseuille flow).
Real profile_factor(const VelocityProfile& vp, Real a) {
  if (vp.shape == VelocityProfileShape::reference) {
    const HerschelBulkleyPoiseuille flow{vp.reference};
    return flow.velocity(a) / flow.plug_velocity();
  }
  const Real d = (a - vp.centre) / vp.half_width;
  return 1 - d * d;
}

template <int D>
std::uint64_t lattice_key(const Vec<D>& x, Real dl) {
  // 21 bits per axis, offset so negative indices fit: enough for 2 million points per axis.
  std::uint64_t key = 0;
  for (int a = 0; a < D; ++a)
    key = (key << 21) | (static_cast<std::uint64_t>(lattice_index(x[a], dl) + (1 << 20)) & 0x1FFFFF);
  return key;
}
}  // namespace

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
  // The boundaries' own ghost fields: name -> fill value and the values of the ghosts kept.
  std::vector<std::pair<std::string, Real>> extra;
  std::vector<std::vector<std::pair<std::size_t, Real>>> extra_values;  // per extra field: (ghost, value)
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    GhostLayer<D> layer = boundaries[b]->generate(context);
    std::vector<std::size_t> field_of;
    for (const auto& f : layer.fields) {
      std::size_t k = 0;
      while (k < extra.size() && extra[k].first != f.name) ++k;
      if (k == extra.size()) {
        extra.emplace_back(f.name, f.fill);
        extra_values.emplace_back();
      }
      field_of.push_back(k);
    }
    for (std::size_t k = 0; k < layer.position.size(); ++k) {
      if (!taken.insert(lattice_key<D>(layer.position[k], dl)).second) continue;  // shared corner of two walls
      for (std::size_t f = 0; f < layer.fields.size(); ++f)
        extra_values[field_of[f]].emplace_back(ghost_x.size(), layer.fields[f].values[k]);
      ghost_x.push_back(layer.position[k]);
      ghost_n.push_back(layer.normal[k]);
      ghost_owner.push_back(static_cast<std::int32_t>(b));
    }
  }
  std::unordered_set<std::uint64_t> ghost_keys = taken;
  std::vector<Vec<D>> phase_x, phase_u;
  std::vector<std::int32_t> phase_of;
  for (const BodySpec& body : scene.bodies) {
    const std::vector<Vec<D>> pts = body_lattice_points<D>(body, dl);
    Vec<D> u;
    for (int a = 0; a < D; ++a) u[a] = body.velocity[a];
    for (const Vec<D>& x : pts) {
      const auto key = lattice_key<D>(x, dl);
      // On a ghost's lattice point, or inside a boundary's solid deeper than its ghosts (below a terrain).
      const bool in_solid =
          ghost_keys.count(key) ||
          std::any_of(boundaries.begin(), boundaries.end(), [&](const auto& b) { return b->solid_at(context, x); });
      if (in_solid) {
        ++report.removed_inside_walls;
        continue;
      }
      if (!taken.insert(key).second) {
        ++report.removed_duplicates;
        continue;
      }
      phase_x.push_back(x);
      if (const auto& vp = body.velocity_profile) {
        phase_u.push_back(u * profile_factor(*vp, x[vp->axis]));
      } else {
        phase_u.push_back(u);
      }
      phase_of.push_back(body.phase_index);
    }
  }
  const std::size_t np = phase_x.size(), ng = ghost_x.size();
  ps.resize(np + ng);
  const auto normal = ps.add(fields::wall_normal<D>).span();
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
  for (std::size_t f = 0; f < extra.size(); ++f) {
    auto& field = ps.template add_field<Real>(extra[f].first);
    std::fill(field.begin(), field.end(), extra[f].second);
    for (const auto& [k, value] : extra_values[f]) field[np + k] = value;
  }
  report.phase_particles = np;
  report.wall_particles = ng;
  return report;
}

template GenerationReport generate_particles<2>(const Scene&, const SceneContext<2>&,
                                                const std::vector<std::unique_ptr<BoundaryModel<2>>>&, ParticleSet<2>&);
template GenerationReport generate_particles<3>(const Scene&, const SceneContext<3>&,
                                                const std::vector<std::unique_ptr<BoundaryModel<3>>>&, ParticleSet<3>&);

}  // namespace wcmps
