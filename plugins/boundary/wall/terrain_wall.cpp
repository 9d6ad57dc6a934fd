// A terrain (see wall_shape.hpp; docs/geometry.md, "Walls"): the flow lies above z = h(x, y), the
// surface of a height map or of an open STL surface sampled on the lattice (surface_height_map.hpp).
// The ghosts are the lattice points below it within the wall's thickness measured along the surface
// normal, (h - z) n_z <= thickness, each with that normal. A phase particle below the surface is
// put back onto its tangent plane.
#include "wall_shape.hpp"

#include "wcmps/geometry/height_map.hpp"
#include "wcmps/geometry/stl_file.hpp"
#include "wcmps/geometry/surface_height_map.hpp"

#include <algorithm>
#include <cmath>

namespace wcmps::wall {

namespace {

class TerrainWall final : public WallShape<3> {
 public:
  TerrainWall(const ParameterValues& p, const SceneContext<3>& scene) : map_(read(p, scene)) {
    const Real eps = 1e-9 * scene.spacing;
    // A wall outside the domain is bad input: the footprint must meet the domain and the surface
    // lie inside it (its ghosts may reach below, as a tank's lie outside its interior).
    if (map_.x_max() <= scene.domain_min[0] + eps || map_.x_min() >= scene.domain_max[0] - eps ||
        map_.y_max() <= scene.domain_min[1] + eps || map_.y_min() >= scene.domain_max[1] - eps)
      throw InputError(fmt::format(
          "{}.file: {}: the terrain spans x [{:.6g}, {:.6g}], y [{:.6g}, {:.6g}] m, outside the domain's x [{:.6g}, "
          "{:.6g}], y [{:.6g}, {:.6g}]; expected a terrain under the domain (see shift)",
          p.path(), map_.source(), map_.x_min(), map_.x_max(), map_.y_min(), map_.y_max(), scene.domain_min[0],
          scene.domain_max[0], scene.domain_min[1], scene.domain_max[1]));
    if (map_.lowest() < scene.domain_min[2] - eps || map_.highest() > scene.domain_max[2] + eps)
      throw InputError(fmt::format(
          "{}.file: {}: the terrain's heights span [{:.6g}, {:.6g}] m; expected them inside the domain's z [{:.6g}, "
          "{:.6g}] (the flow lies above the terrain; shift it, or widen the domain)",
          p.path(), map_.source(), map_.lowest(), map_.highest(), scene.domain_min[2], scene.domain_max[2]));
  }

  GhostLayer<3> ghosts(const SceneContext<3>& scene, Real t) const override {
    GhostLayer<3> out;
    const Real dl = scene.spacing;
    // Per lattice column of the footprint (within the domain): the points from the surface down.
    Vec<2> lo(std::max(map_.x_min(), scene.domain_min[0]), std::max(map_.y_min(), scene.domain_min[1]));
    Vec<2> hi(std::min(map_.x_max(), scene.domain_max[0]), std::min(map_.y_max(), scene.domain_max[1]));
    for (const Vec<2>& c : mps::lattice_points_in_box<2>(lo, hi, dl)) {
      const Real h = map_.height(c[0], c[1]);
      const Vec<3> n = map_.normal(c[0], c[1]);
      const Real bottom = h - t / n[2];
      for (Index k = static_cast<Index>(std::ceil(bottom / dl - 0.5)); (static_cast<Real>(k) + 0.5) * dl < h; ++k) {
        const Real z = (static_cast<Real>(k) + 0.5) * dl;
        if ((h - z) * n[2] > t) continue;
        out.position.emplace_back(c[0], c[1], z);
        out.normal.push_back(n);
      }
    }
    return out;
  }

  // Per column of the footprint, the points from the surface down to h - t / n_z: at most
  // t / (n_z dl) + 1, with n_z the least of the surface's normal (its steepest slope).
  double ghost_estimate(const SceneContext<3>& scene, Real t) const override {
    const Real dl = scene.spacing;
    const Vec<2> lo(std::max(map_.x_min(), scene.domain_min[0]), std::max(map_.y_min(), scene.domain_min[1]));
    const Vec<2> hi(std::min(map_.x_max(), scene.domain_max[0]), std::min(map_.y_max(), scene.domain_max[1]));
    const Real g = map_.steepest_gradient();
    return mps::lattice_count_in_box<2>(lo, hi, dl) * (t * std::sqrt(1 + g * g) / dl + 1);
  }

  bool keep_out(Vec<3>& x, Vec<3>& u) const noexcept override {
    if (!solid_at(x)) return true;
    const Vec<3> n = map_.normal(x[0], x[1]);
    x += (map_.height(x[0], x[1]) - x[2]) * n[2] * n;  // onto the tangent plane
    const Real below = map_.height(x[0], x[1]) - x[2];
    if (below > 0) x[2] += below;  // and not below a curved surface
    const Real un = u.dot(n);
    if (un < 0) u -= un * n;
    return false;
  }

  bool solid_at(const Vec<3>& x) const noexcept override {
    return x[0] >= map_.x_min() && x[0] <= map_.x_max() && x[1] >= map_.y_min() && x[1] <= map_.y_max() &&
           x[2] < map_.height(x[0], x[1]);
  }

 private:
  // The height map of `file`: an ESRI ASCII grid (height_map), or an open STL surface (stl) scaled
  // about the origin and sampled at the particle spacing.
  static geometry::HeightMap read(const ParameterValues& p, const SceneContext<3>& scene) {
    std::filesystem::path file(p.json("file").get<std::string>());
    if (file.empty())
      throw InputError(fmt::format("{}.file: expected the path of a {}, found \"\"", p.path(),
                                   p.string("shape") == "stl" ? "surface (STL)" : "height map"));
    if (file.is_relative()) file = scene.scene_folder / file;
    file = file.lexically_normal();
    const std::string key = p.path() + ".file";
    Vec<3> shift(0, 0, 0);
    if (!p.json("shift").is_null()) {
      const auto s = p.vector("shift");
      shift = Vec<3>(s[0], s[1], s[2]);
    }
    if (p.string("shape") == "stl") {
      geometry::TriangleMesh mesh = geometry::read_stl(file, key);
      mesh.transform(p.optional_real("scale").value_or(1), shift);
      return geometry::height_map_of_surface(mesh, scene.spacing, key);
    }
    geometry::HeightMap map = geometry::read_esri_ascii_grid(file, key);
    map.shift(shift);
    return map;
  }

  geometry::HeightMap map_;
};

}  // namespace

std::unique_ptr<WallShape<3>> make_terrain_wall(const ParameterValues& p, const SceneContext<3>& scene) {
  return std::make_unique<TerrainWall>(p, scene);
}

}  // namespace wcmps::wall
