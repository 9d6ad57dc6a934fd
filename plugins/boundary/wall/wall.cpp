// Solid walls of fixed ghost (dummy) particles (Sec. 3.3.3): a tank (the walls around an
// interior box, top open by default), a solid box, (2-D) a straight segment with the flow on
// its left (from start to end), or (3-D) a round tank or pipe and a terrain from a height map
// or an open STL surface (wall_shape.hpp). Ghosts sit on the particle lattice outside
// the flow, enough layers to fill r_e; their pressure is extrapolated hydrostatically from the
// flow and their velocity mirrors (no-slip) or copies (free-slip) the tangential flow velocity
// with zero normal component. Phase particles are never allowed inside the wall. A no-slip wall
// may have a Coulomb friction coefficient: its shear stress on grains is then at most mu_w p'
// (coulomb_friction.hpp; the wall gives its ghosts mu_w and asks for the hook that applies it).
#include "wall_plugin.hpp"
#include "wall_shape.hpp"

#include "wcmps/sdk.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>

namespace wcmps::wall {

namespace {

template <int D>
class Wall final : public BoundaryModel<D> {
 public:
  Wall(const ParameterValues& p, const SceneContext<D>& scene) {
    const std::string shape = p.string("shape");
    tank_ = shape == "tank";
    segment_ = shape == "segment";
    slip_ = p.string("slip") == "free_slip" ? WallSlip::free_slip : WallSlip::no_slip;
    open_top_ = p.boolean("open_top");
    friction_ = p.optional_real("friction");  // no-slip walls only, friction_faces only with it: the table's rules
    const auto faces = p.string_list("friction_faces");
    static const char* const names[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    for (std::size_t k = 0; k < faces.size(); ++k) {
      int face = -1;
      for (int f = 0; f < 2 * D; ++f)
        if (faces[k] == names[f]) face = f;
      if (face < 0)
        throw InputError(
            fmt::format("{}.friction_faces[{}]: unknown face \"{}\"; expected one of {} (the direction of the "
                        "wall normal into the flow: a tank's floor is \"+{}\")",
                        p.path(), k, faces[k], fmt::join(std::vector<std::string>(names, names + 2 * D), ", "),
                        D == 2 ? "y" : "z"));
      // A face named twice is a slip of the pen (another face was likely meant): refused, not merged.
      if (friction_faces_[static_cast<std::size_t>(face)])
        throw InputError(
            fmt::format("{}.friction_faces[{}]: face \"{}\" is named twice; expected each face at most once", p.path(),
                        k, faces[k]));
      friction_faces_[static_cast<std::size_t>(face)] = true;
    }
    all_faces_ = faces.empty();
    clamp_ = scene.clamp_negative_pressure;
    // Unset, the ghosts are the lattice points within r_e of the face: a phase particle is kept on
    // the flow's side of the face, so a deeper one is never its neighbour (3 layers at r_e = 3.1 dl,
    // where ceil(r_e / dl) = 4 laid a fourth that no particle ever saw).
    const Index layers = p.integer("layers");
    thickness_ = layers > 0 ? static_cast<Real>(layers) * scene.spacing : scene.re;
    if (shape == "cylinder" || shape == "height_map" || shape == "stl") {
      if constexpr (D == 3) {
        shape_ = shape == "cylinder" ? make_cylinder_wall(p, scene) : make_terrain_wall(p, scene);
      } else {
        throw InputError(
            fmt::format("{}.shape: {} walls are 3-D; in 2-D use a tank, a box or a segment", p.path(), shape));
      }
      return;
    }
    if (segment_) {
      if (D != 2)
        throw InputError(fmt::format("{}.shape: segment walls are 2-D; use a box or a tank in 3-D", p.path()));
      const auto a = p.vector("start"), b = p.vector("end");
      for (int k = 0; k < D; ++k) start_[k] = a[static_cast<std::size_t>(k)], end_[k] = b[static_cast<std::size_t>(k)];
      length_ = (end_ - start_).norm();
      if (!(length_ > 0)) throw InputError(fmt::format("{}: start and end of a segment must differ", p.path()));
      tangent_ = (end_ - start_) / length_;
      inward_ = Vec<D>::Zero();
      inward_[0] = -tangent_[1];  // the left normal: the flow side
      inward_[1] = tangent_[0];
    } else {
      const auto lo = p.vector("min"), hi = p.vector("max");
      for (int a = 0; a < D; ++a) min_[a] = lo[static_cast<std::size_t>(a)], max_[a] = hi[static_cast<std::size_t>(a)];
      for (int a = 0; a < D; ++a)
        if (!(max_[a] > min_[a]))
          throw InputError(fmt::format("{}: expected max > min on every axis, found {} and {} on axis {}", p.path(),
                                       min_[a], max_[a], a));
    }
  }

  GhostLayer<D> generate(const SceneContext<D>& scene) const override {
    GhostLayer<D> out;
    const Real dl = scene.spacing;
    if (shape_) {
      out = shape_->ghosts(scene, thickness_);
      add_friction(out);
      return out;
    }
    if (segment_) {
      // Lattice points behind the segment (right side), within the wall thickness, along the
      // segment extended by the thickness at both ends so that corners with other walls close.
      Vec<D> lo = start_.cwiseMin(end_) - Vec<D>::Constant(2 * thickness_);
      Vec<D> hi = start_.cwiseMax(end_) + Vec<D>::Constant(2 * thickness_);
      for (const Vec<D>& x : mps::lattice_points_in_box<D>(lo, hi, dl)) {
        const Real depth = -(x - start_).dot(inward_);
        const Real along = (x - start_).dot(tangent_);
        if (!(depth > 0 && depth <= thickness_ && along >= -thickness_ && along <= length_ + thickness_)) continue;
        out.position.push_back(x);
        out.normal.push_back(inward_);
      }
      add_friction(out);
      return out;
    }
    if (tank_) {
      Vec<D> lo = min_ - Vec<D>::Constant(thickness_), hi = max_ + Vec<D>::Constant(thickness_);
      if (open_top_) hi[D - 1] = max_[D - 1];
      for (const Vec<D>& x : mps::lattice_points_in_box<D>(lo, hi, dl)) {
        if (inside(x, min_, max_)) continue;  // the interior is the flow
        const Vec<D> c = x.cwiseMax(min_).cwiseMin(max_);
        out.position.push_back(x);
        out.normal.push_back((c - x).normalized());
      }
    } else {
      out = solid_box_ghosts<D>(min_, max_, thickness_, dl, seam_axes(scene));
    }
    add_friction(out);
    return out;
  }

  // Upper bounds of generate()'s count. A region's lattice points are at most its volume, widened
  // by a spacing all round, over dl^D: each point's cell lies in the widened region.
  std::optional<double> ghost_estimate(const SceneContext<D>& scene) const override {
    const Real dl = scene.spacing, t = thickness_;
    if (shape_) return shape_->ghost_estimate(scene, t);
    if (segment_) return (length_ + 2 * t + 2 * dl) * (t + 2 * dl) / (dl * dl);
    if (!tank_) return solid_box_ghost_estimate<D>(min_, max_, t, dl);
    Vec<D> lo = min_ - Vec<D>::Constant(t), hi = max_ + Vec<D>::Constant(t);
    if (open_top_) hi[D - 1] = max_[D - 1];
    // less the interior's points (those half a spacing inside it at least: a lower bound of them)
    const Vec<D> in_lo = min_ + Vec<D>::Constant(0.5 * dl), in_hi = max_ - Vec<D>::Constant(0.5 * dl);
    const double all = mps::lattice_count_in_box<D>(lo, hi, dl);
    if (!std::isfinite(all)) return all;  // a box without bound (inf - inf would hide it)
    const double interior = (in_hi - in_lo).minCoeff() > 0 ? mps::lattice_count_in_box<D>(in_lo, in_hi, dl) : 0.0;
    return std::max(0.0, all - interior);
  }

  std::vector<std::string> step_hooks() const override {
    if (!friction_) return {};
    return {std::string(coulomb_hook_name)};
  }

  void update_ghosts(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept override {
    extrapolate_ghosts<D>(ctx, ghosts, slip_, Vec<D>::Zero(), clamp_);
  }

  bool solid_at(const SceneContext<D>&, const Vec<D>& x) const override { return shape_ && shape_->solid_at(x); }

  bool constrains() const override { return true; }

  Index constrain(const SceneContext<D>& scene, const ConstrainBlock<D>& block) const noexcept override {
    Index crossed = 0;
    for (std::size_t i = block.begin; i < block.end; ++i)
      if (block.is_phase[i] && !constrain(scene, block.position[i], block.velocity[i])) ++crossed;
    return crossed;
  }

 private:
  // Keeps one phase particle out of the wall; false when it had crossed into it.
  bool constrain(const SceneContext<D>& scene, Vec<D>& x, Vec<D>& u) const noexcept {
    bool ok = true;
    if (shape_) return shape_->keep_out(x, u);
    if (segment_) {
      // Behind the segment (within the wall's band): back onto the line, no velocity into the wall.
      const Real depth = -(x - start_).dot(inward_);
      const Real along = (x - start_).dot(tangent_);
      if (!(depth > 0 && depth <= thickness_ && along >= 0 && along <= length_)) return true;
      x += depth * inward_;
      const Real un = u.dot(inward_);
      if (un < 0) u -= un * inward_;
      return false;
    }
    if (tank_) {
      // Keep the particle inside the interior (except through an open top).
      for (int a = 0; a < D; ++a) {
        if (x[a] < min_[a]) {
          x[a] = min_[a];
          u[a] = std::max<Real>(u[a], 0);
          ok = false;
        }
        if (x[a] > max_[a] && !(open_top_ && a == D - 1)) {
          x[a] = max_[a];
          u[a] = std::min<Real>(u[a], 0);
          ok = false;
        }
      }
      return ok;
    }
    // A solid box: out through the nearest face.
    return push_out_of_box<D>(x, u, min_, max_, Vec<D>::Zero(), seam_axes(scene));
  }

  // The ghosts' mu_w (infinite off the friction faces): a ghost is on face "+a" when its normal
  // points along +a (corners: on both).
  void add_friction(GhostLayer<D>& layer) const {
    if (!friction_) return;
    typename GhostLayer<D>::Field f{std::string(friction_field), std::numeric_limits<Real>::infinity(), {}};
    for (const Vec<D>& normal : layer.normal) {
      bool on = all_faces_;
      for (int a = 0; a < D && !on; ++a)
        on = (normal[a] > 1e-9 && friction_faces_[static_cast<std::size_t>(2 * a)]) ||
             (normal[a] < -1e-9 && friction_faces_[static_cast<std::size_t>(2 * a + 1)]);
      f.values.push_back(on ? *friction_ : std::numeric_limits<Real>::infinity());
    }
    layer.fields.push_back(std::move(f));
  }

  static bool inside(const Vec<D>& x, const Vec<D>& lo, const Vec<D>& hi) {
    for (int a = 0; a < D; ++a)
      if (x[a] < lo[a] || x[a] >= hi[a]) return false;
    return true;
  }
  // Axes along which the box spans the whole period: its faces there are where its periodic
  // images join, not solid faces.
  std::array<bool, D> seam_axes(const SceneContext<D>& scene) const {
    std::array<bool, D> seam{};
    const Real eps = 1e-9 * scene.spacing;
    for (int a = 0; a < D; ++a)
      seam[a] = scene.periodic[a] && min_[a] <= scene.domain_min[a] + eps && max_[a] >= scene.domain_max[a] - eps;
    return seam;
  }

  bool tank_ = true;
  bool segment_ = false;
  Vec<D> start_ = Vec<D>::Zero(), end_ = Vec<D>::Zero(), tangent_ = Vec<D>::Zero(), inward_ = Vec<D>::Zero();
  Real length_ = 0;
  bool open_top_ = true;
  bool clamp_ = true;
  WallSlip slip_ = WallSlip::no_slip;
  std::optional<Real> friction_;
  std::array<bool, 6> friction_faces_{};  // +x, -x, +y, -y, +z, -z
  bool all_faces_ = true;
  Vec<D> min_, max_;
  Real thickness_ = 0;
  std::unique_ptr<WallShape<D>> shape_;  // cylinder, height_map, stl
};

}  // namespace

void register_wall(Registry& registry) {
  ParameterTable t;
  t.choice("shape", {"tank", "box", "segment", "cylinder", "height_map", "stl"}, std::nullopt,
           "tank: walls around the interior box [min, max] (flow inside); box: a solid block [min, max] (flow "
           "outside); segment (2-D): a wall from start to end with the flow on its left; cylinder (3-D): a round "
           "tank or a pipe {centre, axis, radius, height} (flow inside); height_map (3-D): a terrain z = h(x, y) "
           "from an ESRI ASCII grid {file, shift} (flow above); stl (3-D): a terrain from an open triangulated "
           "surface {file, scale, shift}, one height over each point, sampled at the spacing (flow above) "
           "(docs/geometry.md)")
      .optional_vector("min", "m", -1, Range::any(), "tank, box: lower corner (tank: of the interior)")
      .optional_vector("max", "m", -1, Range::any(), "tank, box: upper corner (tank: of the interior)")
      .optional_vector("start", "m", -1, Range::any(), "segment: first end point")
      .optional_vector("end", "m", -1, Range::any(),
                       "segment: second end point (the flow is on the left of start -> end)")
      .choice("slip", {"no_slip", "free_slip"}, "no_slip",
              "tangential condition: mirrored (no-slip) or copied (free-slip)")
      .boolean("open_top", true, "tank, cylinder: no wall above the interior")
      .optional_real("friction", "", Range::closed(0, 10),
                     "no_slip: Coulomb friction coefficient mu_w; the wall's shear stress on a granular particle is "
                     "at most mu_w p' (absent: no limit)")
      .string_list("friction_faces", std::vector<std::string>{},
                   "the faces the friction applies to, by the direction of their normal into the flow (+x, -x, +y, "
                   "-y, +z, -z; a tank's back wall at x = min is +x, its floor +y in 2-D); empty: all faces")
      .optional_vector("centre", "m", -1, Range::any(), "cylinder: the centre of its base")
      .optional_vector("axis", "-", -1, Range::any(), "cylinder: the direction from its base to its top (unset: +z)")
      .optional_real("radius", "m", Range::positive(), "cylinder: the inner radius (the flow's side)")
      .optional_real("height", "m", Range::positive(), "cylinder: the length along axis from the base")
      .boolean("open_bottom", false, "cylinder: no floor at the base (a pipe; open_top for the other end)")
      .optional_string("file",
                       "height_map: the ESRI ASCII grid of heights; stl: the STL file of the surface, binary or ASCII "
                       "(relative to the scene's folder)")
      .optional_vector("shift", "m", -1, Range::any(),
                       "height_map: added to the grid's x, y and heights; stl: added to the vertices after scale "
                       "(unset: none)")
      .optional_real("scale", "-", Range::positive(),
                     "stl: the vertices' factor to metres (0.001 for a file in mm; unset: 1)")
      .integer("layers", 0, Range::closed(0, 20), "ghost layers (0: every lattice point within r_e of the wall's face)")
      .required_if("min", "shape", {"tank", "box"})
      .required_if("max", "shape", {"tank", "box"})
      .only_if("min", "shape", {"tank", "box"})
      .only_if("max", "shape", {"tank", "box"})
      .required_if("start", "shape", {"segment"})
      .required_if("end", "shape", {"segment"})
      .only_if("start", "shape", {"segment"})
      .only_if("end", "shape", {"segment"})
      .required_if("centre", "shape", {"cylinder"})
      .only_if("centre", "shape", {"cylinder"})
      .only_if("axis", "shape", {"cylinder"})
      .required_if("radius", "shape", {"cylinder"})
      .only_if("radius", "shape", {"cylinder"})
      .required_if("height", "shape", {"cylinder"})
      .only_if("height", "shape", {"cylinder"})
      .required_if("file", "shape", {"height_map", "stl"})
      .only_if("file", "shape", {"height_map", "stl"})
      .only_if("shift", "shape", {"height_map", "stl"})
      .only_if("scale", "shape", {"stl"})
      .only_if("friction", "slip", {"no_slip"},
               "a Coulomb limit applies to a no-slip wall; a free-slip wall carries "
               "no shear stress")
      .needs("friction_faces", "friction", "the Coulomb coefficient it applies");
  registry.add<Wall>("wall",
                     "solid wall of fixed ghost particles (tank, box, segment, cylinder, height map or STL terrain)",
                     std::move(t));
}

}  // namespace wcmps::wall
