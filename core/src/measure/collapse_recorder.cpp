// The collapse recorder of output.front (see collapse_recorder.hpp).
#include "wcmps/measure/collapse_recorder.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/measure/front_tracker.hpp"
#include "wcmps/measure/phase_energy.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <limits>

namespace wcmps {

std::optional<Real> energy_stop_time(std::span<const CollapseSample> history, Real fraction) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < history.size(); ++k)
    if (history[k].kinetic_energy > history[peak].kinetic_energy || std::isnan(history[peak].kinetic_energy)) peak = k;
  std::optional<Real> t_stop;
  for (std::size_t k = history.size(); k-- > peak;) {
    if (!(history[k].kinetic_energy < fraction * history[peak].kinetic_energy)) break;
    t_stop = history[k].t;
  }
  return t_stop;
}

// Lajeunesse et al. 2005 time the flow by its front.
std::optional<Real> front_stop_time(std::span<const CollapseSample> history, Real tolerance, Real min_rest) {
  std::optional<Real> t_stop;
  if (history.empty()) return t_stop;
  const CollapseSample& last = history.back();
  for (std::size_t k = history.size(); k-- > 0;) {
    if (!(std::abs(history[k].front - last.front) <= tolerance)) break;
    t_stop = history[k].t;
  }
  if (t_stop && !(last.t - *t_stop >= min_rest)) t_stop.reset();
  return t_stop;
}

template <int D>
void resolve_front_reference(Scene& scene, const ParticleSet<D>& particles, const SceneContext<D>& context) {
  auto& f = scene.output.front;
  if (!f) return;
  const Real dl = scene.spacing;
  const FrontMeasure m = measure_front<D>(particles, f->phase_index, f->axis, f->link_over_spacing * dl,
                                          context.domain_min, context.domain_max);
  if (m.members.empty())
    throw InputError(fmt::format("{}: output.front.phase: phase \"{}\" has no particles to measure",
                                 scene.source.string(), f->phase));
  Real back = std::numeric_limits<Real>::infinity(), bottom = back;
  for (std::size_t i : m.members) {
    back = std::min(back, particles.position()[i][f->axis]);
    bottom = std::min(bottom, particles.position()[i][D - 1]);
  }
  if (!f->origin) f->origin = back - 0.5 * dl;
  if (!f->base) f->base = bottom - 0.5 * dl;
  if (!f->l0) f->l0 = m.front + 0.5 * dl - *f->origin;
  if (!f->h0) f->h0 = m.max_height + 0.5 * dl - *f->base;
  auto& r = scene.resolved["output"]["front"];
  r["origin"] = *f->origin;
  r["base"] = *f->base;
  r["l0"] = *f->l0;
  r["h0"] = *f->h0;
}

template <int D>
CollapseRecorder<D>::CollapseRecorder(const FrontSpec& spec, Real spacing, Real g)
    : spec_(spec), spacing_(spacing), time_scale_(std::sqrt(*spec.h0 / g)) {}

template <int D>
void CollapseRecorder<D>::record(const RecordInput<D>& in, output::RunOutput& out) {
  const Real dl = spacing_;
  const FrontMeasure m = measure_front<D>(in.particles, spec_.phase_index, spec_.axis, spec_.link_over_spacing * dl,
                                          in.scene.domain_min, in.scene.domain_max);
  const Real t = in.time, T = t / time_scale_;
  const Real L = m.front + 0.5 * dl - *spec_.origin, H = m.max_height + 0.5 * dl - *spec_.base;
  const Real ke = phase_kinetic_energy<D>(in.particles, spec_.phase_index, dl);
  out.table("front.csv", {"t", "T", "front", "runout", "height", "bulk_particles", "kinetic_energy"})
      .add_row({t, T, L, (L - *spec_.l0) / *spec_.l0, H, static_cast<Index>(m.bulk_size), ke});
  last_profile_ = surface_profile<D>(in.particles, m.members, spec_.axis, *spec_.origin, *spec_.base, dl);
  if (spec_.section) write_section(in, m.members, out);
  const std::string file = fmt::format("surface_{:06d}.csv", profiles_written_++);
  // h: the column tops; h_smooth: without one-column teeth (surface_profile.hpp), for the shape measures
  const std::vector<SurfacePoint> smooth = smoothed_surface(last_profile_, surface_smoothing_half_window, dl);
  output::CsvTable profile({"x", "h", "h_smooth"}, "profiles/" + file);
  for (std::size_t k = 0; k < last_profile_.size(); ++k)
    profile.add_row({last_profile_[k].x, last_profile_[k].h, smooth[k].h});
  std::error_code ec;
  std::filesystem::create_directories(out.dir() / "profiles", ec);
  if (ec) throw IoError(fmt::format("{}: cannot be created: {}", (out.dir() / "profiles").string(), ec.message()));
  profile.write(out.dir() / "profiles" / file);
  out.table("profiles/index.csv", {"file", "t", "T"}).add_row({file, t, T});
  history_.push_back({t, ke, L});
  last_ = {L, H};
  out.flush_tables();
}

// The surface profile in a vertical plane along the flow: of the main body's particles in the slice
// [section - w/2, section + w/2) across it (w: section_width, else one spacing: one row of the
// lattice), in profiles/section_NNNNNN.csv, numbered as the whole body's profile of the same output.
template <int D>
void CollapseRecorder<D>::write_section(const RecordInput<D>& in, const std::vector<std::size_t>& members,
                                        output::RunOutput& out) {
  if constexpr (D == 3) {
    const Real dl = spacing_, half = 0.5 * spec_.section_width.value_or(dl);
    const int across = 1 - spec_.axis;  // the horizontal axis across the flow (the axis is x or y)
    std::vector<std::size_t> slice;
    for (const std::size_t i : members) {
      const Real y = in.particles.position()[i][across];
      if (y >= *spec_.section - half && y < *spec_.section + half) slice.push_back(i);
    }
    const auto profile = surface_profile<D>(in.particles, slice, spec_.axis, *spec_.origin, *spec_.base, dl);
    const std::vector<SurfacePoint> smooth = smoothed_surface(profile, surface_smoothing_half_window, dl);
    const std::string file = fmt::format("section_{:06d}.csv", profiles_written_);
    output::CsvTable table({"x", "h", "h_smooth"}, "profiles/" + file);
    for (std::size_t k = 0; k < profile.size(); ++k) table.add_row({profile[k].x, profile[k].h, smooth[k].h});
    std::error_code ec;
    std::filesystem::create_directories(out.dir() / "profiles", ec);
    if (ec) throw IoError(fmt::format("{}: cannot be created: {}", (out.dir() / "profiles").string(), ec.message()));
    table.write(out.dir() / "profiles" / file);
    out.table("profiles/section_index.csv", {"file", "t", "T", "particles"})
        .add_row({file, in.time, in.time / time_scale_, static_cast<Index>(slice.size())});
  } else {
    (void)in, (void)members, (void)out;  // refused in 2-D by the scene's validation
  }
}

// The history of the front and the energy, the last profile and the count of profiles written.
template <int D>
Json CollapseRecorder<D>::checkpoint_state() const {
  Json history = Json::array(), profile = Json::array();
  for (const auto& h : history_) history.push_back({h.t, h.kinetic_energy, h.front});
  for (const auto& p : last_profile_) profile.push_back({p.x, p.h});
  return {{"history", history},
          {"last_profile", profile},
          {"last_front", last_.first},
          {"last_height", last_.second},
          {"profiles_written", profiles_written_}};
}

template <int D>
void CollapseRecorder<D>::restore_checkpoint_state(const Json& s) {
  history_.clear();
  last_profile_.clear();
  for (const Json& h : s.at("history"))
    history_.push_back({h.at(0).get<Real>(), h.at(1).get<Real>(), h.at(2).get<Real>()});
  for (const Json& p : s.at("last_profile")) last_profile_.push_back({p.at(0).get<Real>(), p.at(1).get<Real>()});
  last_ = {s.at("last_front").get<Real>(), s.at("last_height").get<Real>()};
  profiles_written_ = s.at("profiles_written").get<Index>();
}

template <int D>
void CollapseRecorder<D>::finish(const RecordInput<D>& in, output::RunOutput& out) {
  if (history_.empty()) return;
  const Real dl = spacing_;
  const std::optional<Real> t_stop = energy_stop_time(history_, spec_.stop_fraction);
  // At rest for half a tau_c: a front slower than a spacing per half tau_c is taken as stopped.
  const std::optional<Real> t_front_stop = front_stop_time(history_, dl, 0.5 * time_scale_);
  const Real area = profile_area(last_profile_, dl), initial = *spec_.l0 * *spec_.h0;
  const Real nan = std::numeric_limits<Real>::quiet_NaN();
  const Real runout = (last_.first - *spec_.l0) / *spec_.l0;
  std::vector<output::CsvValue> row;
  for (Real v : {in.time, t_stop.value_or(nan), t_stop ? *t_stop / time_scale_ : nan, t_front_stop.value_or(nan),
                 t_front_stop ? *t_front_stop / time_scale_ : nan, last_.first, runout, last_.second, area, initial,
                 area / initial})
    row.emplace_back(v);
  out.table("deposit.csv", {"t_end", "t_stop", "T_stop", "t_front_stop", "T_front_stop", "L", "runout", "H", "area",
                            "initial_area", "area_ratio"})
      .add_row(std::move(row));
  out.flush_tables();
  spdlog::info("deposit: runout (L - l0)/l0 = {:.4g}, height {:.4g} m, area {:.3f} of the column's; front {}; {}",
               runout, last_.second, area / initial,
               t_front_stop
                   ? fmt::format("stopped at t = {:.4g} s ([T] = {:.3g})", *t_front_stop, *t_front_stop / time_scale_)
                   : std::string("still moving at the end"),
               t_stop ? fmt::format("kinetic energy below {:g} of its peak from t = {:.4g} s ([T] = {:.3g})",
                                    spec_.stop_fraction, *t_stop, *t_stop / time_scale_)
                      : fmt::format("kinetic energy still above {:g} of its peak at the end", spec_.stop_fraction));
}

template class CollapseRecorder<2>;
template class CollapseRecorder<3>;
template void resolve_front_reference<2>(Scene&, const ParticleSet<2>&, const SceneContext<2>&);
template void resolve_front_reference<3>(Scene&, const ParticleSet<3>&, const SceneContext<3>&);

}  // namespace wcmps
