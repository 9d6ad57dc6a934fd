// A round tank or a pipe (see wall_shape.hpp; docs/geometry.md, "Walls"): the interior is the
// cylinder 0 <= (x - c) . a <= H, |x - c - ((x - c) . a) a| <= R; the ghosts are the lattice points
// outside it within the wall's thickness of it (through the floor and the lid only where those are
// closed), each with the unit normal towards its nearest interior point.
#include "wall_shape.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace wcmps::wall {

namespace {

class CylinderWall final : public WallShape<3> {
 public:
  CylinderWall(const ParameterValues& p, const SceneContext<3>&) {
    const auto c = p.vector("centre");
    centre_ = Vec<3>(c[0], c[1], c[2]);
    if (!p.json("axis").is_null()) {
      const auto a = p.vector("axis");
      axis_ = Vec<3>(a[0], a[1], a[2]);
    }
    if (!(axis_.norm() > 0))
      throw InputError(
          fmt::format("{}.axis: expected a direction (a vector of non-zero length), found (0, 0, 0)", p.path()));
    axis_.normalize();
    radius_ = *p.optional_real("radius");
    height_ = *p.optional_real("height");
    open_top_ = p.boolean("open_top");
    open_bottom_ = p.boolean("open_bottom");
  }

  GhostLayer<3> ghosts(const SceneContext<3>& scene, Real t) const override {
    GhostLayer<3> out;
    // The lattice points of the interior's bounding box widened by the thickness.
    Vec<3> lo, hi;
    for (int a = 0; a < 3; ++a) {
      const Real along = height_ * axis_[a], r = (radius_ + t) * std::sqrt(std::max<Real>(0, 1 - axis_[a] * axis_[a]));
      lo[a] = centre_[a] + std::min<Real>(0, along) - r - t;
      hi[a] = centre_[a] + std::max<Real>(0, along) + r + t;
    }
    for (const Vec<3>& x : mps::lattice_points_in_box<3>(lo, hi, scene.spacing)) {
      const Vec<3> near = nearest_interior(x);
      const Vec<3> d = near - x;
      const Real dist = d.norm();
      if (!(dist > 0) || dist > t) continue;  // inside, or deeper than the wall
      const Real along = (x - centre_).dot(axis_);
      if ((open_top_ && along > height_) || (open_bottom_ && along < 0)) continue;  // beyond an open end
      out.position.push_back(x);
      out.normal.push_back(d / dist);
    }
    return out;
  }

  // The shell outside the interior within t of it, widened by a spacing all round: each ghost's cell
  // lies in it (ends open or closed alike: an upper bound).
  double ghost_estimate(const SceneContext<3>& scene, Real t) const override {
    const Real dl = scene.spacing, pi = std::numbers::pi;
    const Real outer = pi * std::pow(radius_ + t + dl, 2) * (height_ + 2 * t + 2 * dl);
    const Real inner = pi * std::pow(std::max<Real>(0, radius_ - dl), 2) * std::max<Real>(0, height_ - 2 * dl);
    return (outer - inner) / (dl * dl * dl);
  }

  bool keep_out(Vec<3>& x, Vec<3>& u) const noexcept override {
    const Real along = (x - centre_).dot(axis_);
    if ((open_top_ && along > height_) || (open_bottom_ && along < 0)) return true;  // out through an open end
    const Vec<3> near = nearest_interior(x);
    const Vec<3> d = near - x;
    const Real dist = d.norm();
    if (!(dist > 0)) return true;
    const Vec<3> n = d / dist;  // into the flow
    x = near;
    const Real un = u.dot(n);
    if (un < 0) u -= un * n;
    return false;
  }

  bool solid_at(const Vec<3>&) const noexcept override { return false; }  // its ghosts are the whole solid

 private:
  // The interior point nearest x: its radial part clamped to R, its axial part to [0, H] (the open
  // ends unclamped).
  Vec<3> nearest_interior(const Vec<3>& x) const noexcept {
    const Vec<3> d = x - centre_;
    Real along = d.dot(axis_);
    Vec<3> radial = d - along * axis_;
    const Real r = radial.norm();
    if (r > radius_) radial *= radius_ / r;
    if (!open_bottom_) along = std::max<Real>(along, 0);
    if (!open_top_) along = std::min(along, height_);
    return centre_ + along * axis_ + radial;
  }

  Vec<3> centre_ = Vec<3>::Zero(), axis_ = Vec<3>::UnitZ();
  Real radius_ = 0, height_ = 0;
  bool open_top_ = true, open_bottom_ = false;
};

}  // namespace

std::unique_ptr<WallShape<3>> make_cylinder_wall(const ParameterValues& p, const SceneContext<3>& scene) {
  return std::make_unique<CylinderWall>(p, scene);
}

}  // namespace wcmps::wall
