// The rules across two boundaries (see boundary_conflicts.hpp). No model is known here by name:
// a boundary's faces are the normals of the ghosts it lays, the region it keeps clear is its
// clear_region() (a gate's plate at its placement), so that a user's boundary plugin gets the
// same checks as the built-in ones. A boundary's ghosts are laid here a first time, before
// generate_particles lays them again and gives a lattice point shared by two boundaries to the
// first: the check needs each layer whole.
#include "wcmps/simulation/boundary_conflicts.hpp"

#include "wcmps/base/errors.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

namespace wcmps {

namespace {

constexpr std::array<const char*, 3> axis_names{"x", "y", "z"};

std::string boundary_key(std::size_t b) { return fmt::format("boundaries[{}]", b); }

// The key that names boundary b's periodic axis: its `axis` parameter where it has one.
std::string axis_key(const Scene& scene, std::size_t b) {
  return scene.boundaries[b].parameters.has("axis") ? boundary_key(b) + ".axis" : boundary_key(b);
}

template <int D>
std::string show(const Vec<D>& v) {
  return fmt::format("({:.6g})", fmt::join(std::vector<Real>(v.data(), v.data() + D), ", "));
}

// The ghost layers of the boundaries, each laid once when a rule first asks for it; an InputError
// of a model's generate() gets the scene file's name in front, like the model's other errors.
template <int D>
class Layers {
 public:
  Layers(const Scene& scene, const SceneContext<D>& context,
         const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries)
      : scene_(scene), context_(context), boundaries_(boundaries), layers_(boundaries.size()) {}

  const GhostLayer<D>& operator[](std::size_t b) {
    if (!layers_[b]) {
      const std::string src = scene_.source.string();
      try {
        layers_[b] = boundaries_[b]->generate(context_);
      } catch (const InputError& e) {
        const std::string what = e.what();
        if (what.rfind(src, 0) == 0) throw;
        throw InputError(fmt::format("{}: {}", src, what));
      }
    }
    return *layers_[b];
  }

 private:
  const Scene& scene_;
  const SceneContext<D>& context_;
  const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries_;
  std::vector<std::optional<GhostLayer<D>>> layers_;
};

// Rule: each axis is made periodic by one boundary only. Returns, per axis, the boundary that makes
// it periodic (none: not periodic).
template <int D>
std::array<std::optional<std::size_t>, D> periodic_axes_once(
    const Scene& scene, const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries) {
  const std::string src = scene.source.string();
  std::array<std::optional<std::size_t>, D> by{};
  for (std::size_t b = 0; b < boundaries.size(); ++b) {
    const std::optional<int> axis = boundaries[b]->periodic_axis();
    if (!axis) continue;
    auto& first = by[static_cast<std::size_t>(*axis)];
    if (first)
      throw InputError(fmt::format(
          "{}: {}: axis {} is already periodic by {}; expected each axis made periodic by one boundary only: "
          "remove {} (a second periodic boundary on the same axis adds nothing), or name another axis",
          src, axis_key(scene, b), axis_names[static_cast<std::size_t>(*axis)], axis_key(scene, *first),
          boundary_key(b)));
    first = b;
  }
  return by;
}

// Rule: a boundary's ghosts have no face on a periodic axis (they would meet the flow's periodic
// images); a wall with faces on the other axes only, the floor and roof of a channel, is fine. A
// boundary's faces are the directions of its ghosts' normals.
template <int D>
void walls_off_periodic_axes(const Scene& scene, const SceneContext<D>& context,
                             const std::array<std::optional<std::size_t>, D>& periodic_by, Layers<D>& layers) {
  const std::string src = scene.source.string();
  for (std::size_t b = 0; b < scene.boundaries.size(); ++b) {
    for (int a = 0; a < D; ++a) {
      const auto& by = periodic_by[static_cast<std::size_t>(a)];
      if (!by) continue;
      const GhostLayer<D>& layer = layers[b];
      std::size_t plus = 0, minus = 0;
      for (const Vec<D>& n : layer.normal) {
        if (n[a] > 1e-9) ++plus;
        if (n[a] < -1e-9) ++minus;
      }
      if (plus == 0 && minus == 0) continue;
      const char* name = axis_names[static_cast<std::size_t>(a)];
      std::vector<std::string> faces;
      if (plus) faces.push_back(fmt::format("+{} ({} ghosts)", name, plus));
      if (minus) faces.push_back(fmt::format("-{} ({} ghosts)", name, minus));
      const ParameterValues& p = scene.boundaries[b].parameters;
      const std::string shape = p.has("shape") && p.json("shape").is_string()
                                    ? fmt::format(", shape \"{}\"", p.json("shape").get<std::string>())
                                    : "";
      throw InputError(fmt::format(
          "{}: {} ({}{}): has faces on the {} axis, {}, which {} makes periodic: ghosts on a periodic axis meet "
          "the periodic images of the flow; expected a wall with no face on {}: a box spanning the period, "
          "{}.min[{}] = domain.min[{}] = {} and {}.max[{}] = domain.max[{}] = {} (as the floor and roof of a "
          "periodic channel), or no periodic boundary on {}",
          src, boundary_key(b), scene.boundaries[b].model, shape, name, fmt::join(faces, " and "), axis_key(scene, *by),
          name, boundary_key(b), a, a, context.domain_min[a], boundary_key(b), a, a, context.domain_max[a], name));
    }
  }
}

// Rule (README, "Built-in boundary models"): the region a boundary keeps clear (a gate's plate at
// its placement) does not overlap another boundary's ghosts, i.e. no ghost's lattice cell (the
// ghost +- dl/2 on every axis) reaches into the open box; touching a face is fine (a gate standing
// on a tank's floor).
template <int D>
void regions_clear_of_ghosts(const Scene& scene, const SceneContext<D>& context,
                             const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries, Layers<D>& layers) {
  const std::string src = scene.source.string();
  const Real dl = context.spacing, eps = 1e-9 * dl;
  for (std::size_t g = 0; g < boundaries.size(); ++g) {
    const std::optional<ClearRegion<D>> region = boundaries[g]->clear_region();
    if (!region) continue;
    const Vec<D> lo = region->min, hi = region->max;
    for (std::size_t b = 0; b < scene.boundaries.size(); ++b) {
      if (b == g) continue;
      const GhostLayer<D>& layer = layers[b];
      // The lattice cells of b's ghosts that reach into the box, and the box they span.
      std::size_t count = 0;
      Vec<D> cells_lo = Vec<D>::Constant(std::numeric_limits<Real>::infinity()), cells_hi = -cells_lo;
      for (const Vec<D>& x : layer.position) {
        Vec<D> c_lo, c_hi;
        bool in = true;
        for (int a = 0; a < D && in; ++a) {
          const Real k = std::round(x[a] / dl - 0.5);  // x = (k + 1/2) dl
          c_lo[a] = k * dl, c_hi[a] = (k + 1) * dl;
          in = c_lo[a] < hi[a] - eps && c_hi[a] > lo[a] + eps;
        }
        if (!in) continue;
        ++count;
        cells_lo = cells_lo.cwiseMin(c_lo);
        cells_hi = cells_hi.cwiseMax(c_hi);
      }
      if (count == 0) continue;
      // The smallest change of one face of the box that clears every one of those cells.
      int axis = -1;
      bool upper = false;
      Real best = std::numeric_limits<Real>::infinity(), target = 0;
      for (int a = 0; a < D; ++a) {
        if (cells_hi[a] < hi[a] - eps && cells_hi[a] - lo[a] < best)
          axis = a, upper = false, best = cells_hi[a] - lo[a], target = cells_hi[a];
        if (cells_lo[a] > lo[a] + eps && hi[a] - cells_lo[a] < best)
          axis = a, upper = true, best = hi[a] - cells_lo[a], target = cells_lo[a];
      }
      const std::string owner = boundary_key(g), other = boundary_key(b);
      const std::string& corner_key = upper ? region->max_key : region->min_key;
      if (corner_key.empty()) axis = -1;  // no key places that face: say what to clear, not which key
      const std::string key = axis < 0 ? owner : owner + "." + corner_key;
      const std::string fix =
          axis < 0 ? fmt::format("expected the {}'s box clear of {}'s ghosts", scene.boundaries[g].model, other)
                   : fmt::format("expected {}[{}] {} {:.6g} (where the ghosts of {} {})", key, axis,
                                 upper ? "<=" : ">=", target, other, upper ? "begin" : "end");
      throw InputError(fmt::format(
          "{}: {}: the {}'s box [min, max] = [{}, {}] reaches into the ghost particles of {} ({}): {} of them "
          "lie in it, their cells spanning {} to {}; a {} must not overlap another boundary's ghosts; {}",
          src, key, scene.boundaries[g].model, show<D>(lo), show<D>(hi), other, scene.boundaries[b].model, count,
          show<D>(cells_lo), show<D>(cells_hi), scene.boundaries[g].model, fix));
    }
  }
}

}  // namespace

template <int D>
void check_boundary_conflicts(const Scene& scene, const SceneContext<D>& context,
                              const std::vector<std::unique_ptr<BoundaryModel<D>>>& boundaries) {
  Layers<D> layers(scene, context, boundaries);
  const auto periodic_by = periodic_axes_once<D>(scene, boundaries);
  walls_off_periodic_axes<D>(scene, context, periodic_by, layers);
  regions_clear_of_ghosts<D>(scene, context, boundaries, layers);
}

template void check_boundary_conflicts<2>(const Scene&, const SceneContext<2>&,
                                          const std::vector<std::unique_ptr<BoundaryModel<2>>>&);
template void check_boundary_conflicts<3>(const Scene&, const SceneContext<3>&,
                                          const std::vector<std::unique_ptr<BoundaryModel<3>>>&);

}  // namespace wcmps
