// A moving gate (Sec. 4.2, Table 1): a plate of ghost (dummy) wall particles that moves with a
// prescribed velocity, e.g. the vertical plate at x = l0 that holds a granular column and is lifted
// at v_g from t = 0. The plate is a box [min, max] filled with ghosts on the particle lattice
// x_k = (k + 1/2) dl (as the wall plugin's solid box); its motion is a rigid translation
// offset(t), either a constant velocity or a piecewise-linear path of (t, offset) points, from
// `start_time` on. The ghosts take part in the flow as wall ghosts do: pressure extrapolated
// hydrostatically from the flow, velocity = plate velocity + the mirrored (no-slip) or copied
// (free-slip) tangential flow velocity relative to the plate (models/ghost_extrapolation).
//
// Positions follow from the time only: ghost g sits at origin_g + offset(t), with origin_g its
// generated lattice position, kept in a particle field of this boundary ("gate_origin_<b>", b the
// boundary's index, added at set-up) that moves with the particles through every reordering, so
// there is no drift.
// A 3-D gate may instead be a lifted cylinder (shape "cylinder", the tube of the axisymmetric
// collapses): a vertical tube of inner radius `radius` from `centre` (its base) up by `height`,
// its wall the layers' thickness; its box [min, max] is then the tube's bounding box.
// Phase particles are kept out of the plate's current region (pushed to the nearest face, no
// velocity into the plate relative to the plate's velocity). With `remove_after`, the plate is
// parked, from that time on, more than 2 r_e beyond the neighbour grid along the vertical axis
// (the grid counts positions outside it in its edge cells, so nothing breaks) and no longer
// constrains the flow.
#include "wcmps/sdk.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace wcmps;

template <int D>
class Gate final : public BoundaryModel<D> {
 public:
  Gate(const ParameterValues& p, const SceneContext<D>& scene) : path_(p.path()) {
    slip_ = p.string("slip") == "free_slip" ? WallSlip::free_slip : WallSlip::no_slip;
    clamp_ = scene.clamp_negative_pressure;
    start_ = p.real("start_time");
    remove_after_ = p.optional_real("remove_after");
    const Index layers = p.integer("layers");
    layers_ = layers > 0 ? layers : static_cast<Index>(std::ceil(scene.re / scene.spacing - 1e-9));
    thickness_ = static_cast<Real>(layers_) * scene.spacing;
    cylinder_ = p.string("shape") == "cylinder";
    if (cylinder_) {
      if (D != 3)
        throw InputError(fmt::format("{}.shape: a cylinder gate is 3-D; in 2-D use a box (the plate)", path_));
      const auto c = p.vector("centre");
      radius_ = *p.optional_real("radius");
      const Real height = *p.optional_real("height");
      for (int a = 0; a < D; ++a) base_[a] = c[static_cast<std::size_t>(a)];
      min_ = base_ - Vec<D>::Constant(radius_ + thickness_);
      max_ = base_ + Vec<D>::Constant(radius_ + thickness_);
      min_[D - 1] = base_[D - 1];
      max_[D - 1] = base_[D - 1] + height;
    } else {
      const auto lo = p.vector("min"), hi = p.vector("max");
      for (int a = 0; a < D; ++a) min_[a] = lo[static_cast<std::size_t>(a)], max_[a] = hi[static_cast<std::size_t>(a)];
      for (int a = 0; a < D; ++a)
        if (!(max_[a] > min_[a]))
          throw InputError(fmt::format("{}: expected max > min on every axis, found {} and {} on axis {}", path_,
                                       min_[a], max_[a], a));
    }

    const Json& v = p.json("velocity");
    const Json& path = p.json("path");  // velocity or path: the table's rule
    velocity_ = Vec<D>::Zero();
    if (!v.is_null()) {
      const auto vel = p.vector("velocity");
      for (int a = 0; a < D; ++a) velocity_[a] = vel[static_cast<std::size_t>(a)];
    }
    if (!path.is_null()) read_path(path);
    set_state(0);
  }

  GhostLayer<D> generate(const SceneContext<D>& scene) const override {
    if (remove_after_) {
      bool any = false;
      for (int a = 0; a < D; ++a) any = any || !scene.periodic[static_cast<std::size_t>(a)];
      if (!any)
        throw InputError(
            fmt::format("{}.remove_after: every axis is periodic, so the plate cannot be parked outside "
                        "the domain; leave remove_after unset",
                        path_));
    }
    check_floor(scene);
    if (cylinder_) return tube_ghosts(scene.spacing);
    // The lattice points of the box, as the wall plugin's solid box lays them; points deeper than
    // the layers (r_e) are never a neighbour of the flow and are left out. No face where the box
    // spans a periodic axis (a plate across a periodic slab joins its own images there).
    seam_ = seam_axes(scene);
    return solid_box_ghosts<D>(min_, max_, thickness_, scene.spacing, seam_);
  }

  // Upper bounds of generate()'s count: the plate's as the wall's solid box; the tube's as its
  // ring [radius, radius + thickness) over its height, widened by a spacing all round (each
  // ghost's cell lies in that).
  std::optional<double> ghost_estimate(const SceneContext<D>& scene) const override {
    const Real dl = scene.spacing;
    if (!cylinder_) return solid_box_ghost_estimate<D>(min_, max_, thickness_, dl);
    const Real ring = std::pow(radius_ + thickness_ + dl, 2) - std::pow(std::max<Real>(0, radius_ - dl), 2);
    return std::numbers::pi * ring * (max_[D - 1] - min_[D - 1] + 2 * dl) / std::pow(dl, D);
  }

  std::optional<ClearRegion<D>> clear_region() const override {
    if (cylinder_) return ClearRegion<D>{min_, max_, "", ""};
    return ClearRegion<D>{min_, max_, "min", "max"};
  }

  // The ghosts' initial positions, a particle field of this boundary that is permuted with the
  // particles: ghost i's origin is its position now (the plate at its placement, offset 0 at t = 0).
  void setup(ModelSetup<D>& setup) override {
    const auto ghosts = setup.ghosts();
    if (ghosts.empty()) return;  // no ghost of this boundary: nothing to place
    const auto b =
        setup.particles().phase()[static_cast<std::size_t>(ghosts.front())];  // a ghost's phase: its boundary
    origin_name_ = fmt::format("gate_origin_{}", b);
    origin_ = setup.add_field(FieldName<Vec<D>>(origin_name_));
    const auto origin = origin_.span();
    const Vec<D> off = offset(0);
    for (const Index g : ghosts) {
      const auto i = static_cast<std::size_t>(g);
      origin[i] = setup.particles().position()[i] - off;
    }
  }

  bool moves() const override { return true; }
  void move(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept override { place(ctx, ghosts); }

  void update_ghosts(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept override {
    // The core calls this at t (after move) and at t + dt (before the corrector and constrain):
    // the plate's region at ctx.time is what constrain() keeps the particles out of.
    set_state(ctx.time);
    extrapolate_ghosts<D>(ctx, ghosts, slip_, state_.velocity, clamp_);
  }

  bool constrains() const override { return true; }

  Index constrain(const SceneContext<D>&, const ConstrainBlock<D>& block) const noexcept override {
    if (state_.removed) return 0;
    // Inside the plate: out through the nearest face, no velocity into it relative to the plate.
    Index crossed = 0;
    for (std::size_t i = block.begin; i < block.end; ++i)
      if (block.is_phase[i] && !(cylinder_ ? push_out_of_tube(block.position[i], block.velocity[i])
                                           : push_out_of_box<D>(block.position[i], block.velocity[i], state_.lo,
                                                                state_.hi, state_.velocity, seam_)))
        ++crossed;
    return crossed;
  }

 private:
  // The plate at one time: its region, its velocity, whether it has been removed.
  struct State {
    Vec<D> lo, hi, velocity;
    bool removed = false;
  };

  // Axes along which the plate spans the whole period (see the wall plugin's solid box).
  std::array<bool, D> seam_axes(const SceneContext<D>& scene) const {
    std::array<bool, D> seam{};
    const Real eps = 1e-9 * scene.spacing;
    for (int a = 0; a < D; ++a)
      seam[static_cast<std::size_t>(a)] = scene.periodic[static_cast<std::size_t>(a)] &&
                                          min_[a] <= scene.domain_min[a] + eps && max_[a] >= scene.domain_max[a] - eps;
    return seam;
  }

  // The tube's radial distance and radial unit vector of x (the tube's axis through its base now).
  Real tube_radius(const Vec<D>& x, Vec<D>& radial) const noexcept {
    radial = x - (state_.lo + (base_ - min_));
    radial[D - 1] = 0;
    const Real r = radial.norm();
    if (r > 0) radial /= r;
    return r;
  }

  // The lattice points of the tube's wall, radius <= r < radius + thickness, each with the normal of
  // its nearest face: inward (towards the axis), outward, down or up.
  GhostLayer<D> tube_ghosts(Real dl) const {
    GhostLayer<D> out;
    for (const Vec<D>& x : mps::lattice_points_in_box<D>(min_, max_, dl)) {
      Vec<D> radial;
      const Real r = tube_radius(x, radial);
      if (r < radius_ || r >= radius_ + thickness_) continue;
      const Real faces[4] = {r - radius_, radius_ + thickness_ - r, x[D - 1] - min_[D - 1], max_[D - 1] - x[D - 1]};
      const int k = static_cast<int>(std::min_element(faces, faces + 4) - faces);
      Vec<D> n = Vec<D>::Zero();
      if (k == 0) n = -radial;
      if (k == 1) n = radial;
      if (k == 2) n[D - 1] = -1;
      if (k == 3) n[D - 1] = 1;
      out.position.push_back(x);
      out.normal.push_back(n);
    }
    return out;
  }

  // Keeps a particle out of the tube's wall: onto the nearest of its four faces, no velocity into
  // it relative to the tube. False when it had reached into the wall.
  bool push_out_of_tube(Vec<D>& x, Vec<D>& u) const noexcept {
    if (!(x[D - 1] > state_.lo[D - 1] && x[D - 1] < state_.hi[D - 1])) return true;
    Vec<D> radial;
    const Real r = tube_radius(x, radial);
    if (!(r > radius_ && r < radius_ + thickness_)) return true;
    const Real faces[4] = {r - radius_, radius_ + thickness_ - r, x[D - 1] - state_.lo[D - 1],
                           state_.hi[D - 1] - x[D - 1]};
    const int k = static_cast<int>(std::min_element(faces, faces + 4) - faces);
    const Vec<D> rel = u - state_.velocity;
    if (k < 2) {
      const Vec<D> n = k == 0 ? Vec<D>(-radial) : radial;  // out of the wall
      x += faces[k] * n;
      const Real un = rel.dot(n);
      if (un < 0) u -= un * n;
    } else {
      const Real sign = k == 2 ? -1 : 1;
      x[D - 1] = k == 2 ? state_.lo[D - 1] : state_.hi[D - 1];
      if (sign * rel[D - 1] < 0) u[D - 1] = state_.velocity[D - 1];
    }
    return false;
  }

  void read_path(const Json& path) {
    const std::string key = path_ + ".path";
    const std::string row_form = D == 2 ? "[t, dx, dy]" : "[t, dx, dy, dz]";
    if (path.size() < 2)
      throw InputError(fmt::format("{}: expected at least 2 points {} (t in s from start_time, offsets in m), found {}",
                                   key, row_form, show_value(path)));
    for (std::size_t k = 0; k < path.size(); ++k) {
      const Json& row = path[k];
      bool ok = row.is_array() && row.size() == static_cast<std::size_t>(D + 1);
      for (std::size_t c = 0; ok && c < row.size(); ++c) ok = row[c].is_number() && std::isfinite(row[c].get<Real>());
      if (!ok)
        throw InputError(
            fmt::format("{}[{}]: expected {} ({} real numbers: t [s] and the plate's offset [m]), found {}", key, k,
                        row_form, D + 1, show_value(row)));
      const Real t = row[0].get<Real>();
      Vec<D> d;
      for (int a = 0; a < D; ++a) d[a] = row[static_cast<std::size_t>(a + 1)].get<Real>();
      if (k == 0 && t < 0)
        throw InputError(fmt::format("{}[0]: expected a time >= 0 s (measured from start_time), found {}", key, t));
      if (k == 0 && !d.isZero(0))
        throw InputError(
            fmt::format("{}[0]: expected a zero offset at the first point (the plate starts at its "
                        "placement [min, max]), found {}",
                        key, show_value(row)));
      if (k > 0 && !(t > path_t_.back()))
        throw InputError(fmt::format("{}[{}]: expected times that increase strictly, found t = {} s after t = {} s",
                                     key, k, t, path_t_.back()));
      path_t_.push_back(t);
      path_d_.push_back(d);
    }
  }

  // The plate may not move down through the floor (the domain's lower end along the axis it is
  // parked along, the vertical): its ghosts would sink into the floor's and squeeze the flow under
  // it out through the wall. A path or a velocity that takes it there while it acts is refused;
  // a constant downward velocity never stopped reaches the floor only at a time the run may not
  // reach, so that is a warning.
  void check_floor(const SceneContext<D>& scene) const {
    int v = D - 1;
    while (v > 0 && scene.periodic[static_cast<std::size_t>(v)]) --v;
    if (scene.periodic[static_cast<std::size_t>(v)]) return;  // no floor
    const Real floor = scene.domain_min[v], eps = 1e-9 * scene.spacing;
    const char axis = "xyz"[v];
    auto below = [&](const Vec<D>& off) { return off[v] < 0 && min_[v] + off[v] < floor - eps; };
    auto refuse = [&](const std::string& key, const std::string& what) {
      throw InputError(fmt::format(
          "{}: moves the plate down through the floor ({} = {} m, domain.min): {}; expected a motion that keeps the "
          "plate at or above the floor",
          key, axis, floor, what));
    };
    auto reaches = [&](const Vec<D>& off, const std::string& when) {
      return fmt::format("its lower face reaches {} = {} m{}", axis, min_[v] + off[v], when);
    };
    if (!path_t_.empty()) {
      for (std::size_t k = 1; k < path_t_.size(); ++k) {
        const bool cut = remove_after_ && start_ + path_t_[k] > *remove_after_;  // removed before point k
        const Vec<D> off = cut ? offset(*remove_after_) : path_d_[k];
        if (below(off))
          refuse(fmt::format("{}.path[{}]", path_, k),
                 reaches(off, cut ? fmt::format(" by remove_after = {} s", *remove_after_) : std::string()));
        if (cut) break;
      }
      return;
    }
    if (!(velocity_[v] < 0)) return;
    if (remove_after_) {
      if (*remove_after_ > start_ && below(offset(*remove_after_)))
        refuse(path_ + ".velocity",
               reaches(offset(*remove_after_), fmt::format(" by remove_after = {} s", *remove_after_)));
      return;
    }
    if (min_[v] <= floor + eps)
      refuse(path_ + ".velocity", fmt::format("its lower face is at {} = {} m when it starts down at start_time = {} s",
                                              axis, min_[v], start_));
    spdlog::warn(
        "{}.velocity: the plate moves down at {} m/s and reaches the floor ({} = {} m) at t = {} s, then goes through "
        "it; set remove_after, or give a path that stops, if the run lasts that long",
        path_, -velocity_[v], axis, floor, start_ + (min_[v] - floor) / -velocity_[v]);
  }

  // The plate's offset from its placement, and its velocity, at time t (before the removal).
  Vec<D> offset(Real t) const noexcept {
    const Real tau = t - start_;
    if (path_t_.empty()) return tau > 0 ? Vec<D>(velocity_ * tau) : Vec<D>::Zero();
    if (tau <= path_t_.front()) return path_d_.front();
    if (tau >= path_t_.back()) return path_d_.back();
    const std::size_t k = segment(tau);
    const Real s = (tau - path_t_[k]) / (path_t_[k + 1] - path_t_[k]);
    return path_d_[k] + s * (path_d_[k + 1] - path_d_[k]);
  }
  Vec<D> plate_velocity(Real t) const noexcept {
    const Real tau = t - start_;
    if (path_t_.empty()) return tau >= 0 ? velocity_ : Vec<D>::Zero();
    if (tau < path_t_.front() || tau >= path_t_.back()) return Vec<D>::Zero();
    const std::size_t k = segment(tau);
    return (path_d_[k + 1] - path_d_[k]) / (path_t_[k + 1] - path_t_[k]);
  }
  // The segment k with path_t_[k] <= tau < path_t_[k + 1] (path_t_.front() <= tau < path_t_.back()).
  std::size_t segment(Real tau) const noexcept {
    const auto it = std::upper_bound(path_t_.begin(), path_t_.end(), tau);
    return static_cast<std::size_t>(it - path_t_.begin()) - 1;
  }
  bool removed(Real t) const noexcept { return remove_after_ && t >= *remove_after_; }

  // The offset of the parked plate: its offset at remove_after, then along the highest
  // non-periodic axis until its lower face is 2 r_e beyond the upper end of the grid.
  Vec<D> parked_offset(const Vec<D>& grid_upper, Real re, const std::array<bool, D>& periodic) const noexcept {
    Vec<D> off = offset(*remove_after_);
    int axis = D - 1;
    while (axis > 0 && periodic[static_cast<std::size_t>(axis)]) --axis;
    off[axis] = std::max(off[axis], grid_upper[axis] + 2 * re - min_[axis]);
    return off;
  }

  void set_state(Real t) const noexcept {
    state_.removed = removed(t);
    const Vec<D> off = state_.removed ? offset(*remove_after_) : offset(t);
    state_.lo = min_ + off;
    state_.hi = max_ + off;
    state_.velocity = state_.removed ? Vec<D>::Zero() : plate_velocity(t);
  }

  // Ghost positions and velocities at ctx.time, from the time only: origin + offset(t).
  void place(const StepContext<D>& ctx, const GhostAccess<D>& ghosts) const noexcept {
    const auto origin = origin_.span();
    set_state(ctx.time);
    const auto x = ghosts.position;
    const auto u = ghosts.velocity;
    Vec<D> off;
    if (state_.removed) {
      std::array<bool, D> periodic{};
      for (int a = 0; a < D; ++a)
        periodic[static_cast<std::size_t>(a)] = ctx.grid.periodic()[static_cast<std::size_t>(a)];
      off = parked_offset(ctx.grid.upper(), ctx.kernel.re, periodic);
    } else {
      off = offset(ctx.time);
    }
    const Vec<D> vel = state_.velocity;
    for (const Index g : ghosts.ghosts) {
      const auto i = static_cast<std::size_t>(g);
      x[i] = origin[i] + off;
      u[i] = vel;
    }
  }

  std::string path_;
  Vec<D> min_ = Vec<D>::Zero(), max_ = Vec<D>::Zero();
  Vec<D> velocity_ = Vec<D>::Zero();
  std::vector<Real> path_t_;
  std::vector<Vec<D>> path_d_;
  Real start_ = 0;
  std::optional<Real> remove_after_;
  WallSlip slip_ = WallSlip::no_slip;
  bool clamp_ = true;
  Index layers_ = 0;
  Real thickness_ = 0;
  bool cylinder_ = false;
  Vec<D> base_ = Vec<D>::Zero();        // cylinder: the centre of its base at its placement
  Real radius_ = 0;                     // cylinder: inner radius
  mutable std::array<bool, D> seam_{};  // box: the axes along which it joins its periodic images (set by generate)
  std::string origin_name_;
  FieldHandle<Vec<D>> origin_;
  // The plate at the time of the last move/update_ghosts call (serial, before the core's
  // constrain loop reads it): derived from the time alone, so nothing here needs a checkpoint.
  mutable State state_;
};

void register_models(Registry& registry) {
  ParameterTable t;
  ParameterSpec path{"path",
                     ParameterType::array,
                     "",
                     Json(),
                     {},
                     {},
                     0,
                     "piecewise-linear motion [[t, dx, dy(, dz)], ...]: the plate's offset [m] from its placement at "
                     "time t [s] after start_time; t increasing from >= 0, the first offset zero, constant after the "
                     "last point (unset: constant velocity)"};
  t.choice("shape", {"box", "cylinder"}, "box",
           "box: the plate is the block [min, max] (flow outside); cylinder (3-D): a vertical tube {centre, radius, "
           "height}, its wall the layers thick (the lifted cylinder of the axisymmetric collapses)")
      .optional_vector("min", "m", -1, Range::any(), "box: lower corner of the plate at its placement")
      .optional_vector("max", "m", -1, Range::any(), "box: upper corner of the plate at its placement")
      .optional_vector("centre", "m", -1, Range::any(), "cylinder: the centre of the tube's base at its placement")
      .optional_real("radius", "m", Range::positive(), "cylinder: the tube's inner radius")
      .optional_real("height", "m", Range::positive(), "cylinder: the tube's height")
      .optional_vector("velocity", "m/s", -1, Range::any(),
                       "constant velocity of the plate from start_time on (unset: at rest, or the path)")
      .add(std::move(path))
      .real("start_time", "s", 0.0, Range::non_negative(),
            "when the motion begins (the plate rests at its placement before)")
      .optional_real(
          "remove_after", "s", Range::non_negative(),
          "from this time on the plate is parked outside the domain and no longer acts on the flow (unset: never)")
      .choice("slip", {"no_slip", "free_slip"}, "no_slip",
              "tangential condition relative to the plate: mirrored (no-slip) or copied (free-slip)")
      .integer(
          "layers", 0, Range::closed(0, 20),
          "ghost layers kept inside the plate from each face, or the tube's wall thickness in layers (0: enough to "
          "fill r_e, ceil(r_e / dl))")
      .required_if("min", "shape", {"box"})
      .required_if("max", "shape", {"box"})
      .only_if("min", "shape", {"box"})
      .only_if("max", "shape", {"box"})
      .required_if("centre", "shape", {"cylinder"})
      .only_if("centre", "shape", {"cylinder"})
      .required_if("radius", "shape", {"cylinder"})
      .only_if("radius", "shape", {"cylinder"})
      .required_if("height", "shape", {"cylinder"})
      .only_if("height", "shape", {"cylinder"})
      .one_of({"velocity", "path"}, false, "a constant velocity, or a piecewise-linear motion");
  registry.add<Gate>("gate", "moving plate of ghost particles (constant velocity or piecewise-linear path)",
                     std::move(t));
}

}  // namespace

WCMPS_PLUGIN("gate", "1.0.0", register_models)
