// The velocity-profile recorder of output.profile (see velocity_profile_recorder.hpp).
#include "wcmps/measure/velocity_profile_recorder.hpp"

#include "wcmps/measure/velocity_profile.hpp"
#include "wcmps/particles/field_names.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

namespace wcmps {

template <int D>
VelocityProfileRecorder<D>::VelocityProfileRecorder(const ProfileOutputSpec& spec, Real spacing)
    : spec_(spec), width_(spec.bin.value_or(spacing)) {
  if (spec_.reference) exact_ = HerschelBulkleyPoiseuille{*spec_.reference};
}

template <int D>
typename VelocityProfileRecorder<D>::Measured VelocityProfileRecorder<D>::measure(const RecordInput<D>& in) const {
  ProfileSpec bins{spec_.phase_index, spec_.along, spec_.across, 0, width_, 0};
  if (spec_.reference) {
    bins.lower = spec_.reference->centre - spec_.reference->half_width;
    bins.bins = static_cast<std::size_t>(std::ceil(2 * spec_.reference->half_width / width_ - 1e-9));
  } else {
    bins.lower = in.scene.domain_min[spec_.across];
    bins.bins = static_cast<std::size_t>(std::ceil((in.scene.domain_max[spec_.across] - bins.lower) / width_ - 1e-9));
  }
  const auto& ps = in.particles;
  Measured m;
  m.have_yielded = ps.has_field(std::string(fields::yielded.name));
  m.profile = velocity_profile<D>(
      ps, bins, m.have_yielded ? &ps.template field<std::uint8_t>(std::string(fields::yielded.name)) : nullptr);
  if (spec_.reference) m.error = profile_error(m.profile, exact_, width_, m.have_yielded);
  return m;
}

template <int D>
std::vector<std::string> VelocityProfileRecorder<D>::columns(bool have_yielded) const {
  const char* axes = "xyz";
  std::vector<std::string> c{std::string(1, axes[spec_.across]), "u", "count"};
  if (spec_.reference) c.emplace_back("u_analytic");
  if (have_yielded) c.emplace_back("yielded_fraction");
  return c;
}

template <int D>
std::vector<output::CsvValue> VelocityProfileRecorder<D>::row(const ProfileBin& b, bool have_yielded) const {
  std::vector<output::CsvValue> r{b.position, b.velocity, static_cast<Index>(b.count)};
  if (spec_.reference) r.emplace_back(exact_.velocity(b.position));
  if (have_yielded) r.emplace_back(b.yielded_fraction);
  return r;
}

// Every output: the profile into profile_history.csv (with its time) and, with a reference, the
// error into profile_error.csv, so that a late drift shows.
template <int D>
void VelocityProfileRecorder<D>::record(const RecordInput<D>& in, output::RunOutput& out) {
  last_ = measure(in);
  last_time_ = in.time;
  const Measured& m = *last_;
  std::vector<std::string> c = columns(m.have_yielded);
  c.insert(c.begin(), "t");
  output::CsvTable& history = out.table("profile_history.csv", c);
  for (const ProfileBin& b : m.profile) {
    if (b.count == 0) continue;
    std::vector<output::CsvValue> r = row(b, m.have_yielded);
    r.insert(r.begin(), in.time);
    history.add_row(std::move(r));
  }
  if (m.error) {
    std::vector<std::string> ec{"t", "rmse_u_over_u0", "plug_half_width"};
    if (m.have_yielded) ec.emplace_back("unyielded_half_width");
    std::vector<output::CsvValue> r{in.time, m.error->rmse, m.error->plug_half_width};
    if (m.have_yielded) r.emplace_back(m.error->unyielded_half_width.value_or(0));
    out.table("profile_error.csv", ec).add_row(std::move(r));
    errors_.emplace_back(in.time, m.error->rmse);
  }
  out.flush_tables();
}

// The end: the final profile into profile.csv and, with a reference, profile_summary.json with
// the RMSE at the end and its largest value over the last half of the run.
template <int D>
void VelocityProfileRecorder<D>::finish(const RecordInput<D>& in, output::RunOutput& out) {
  // The run loop records the final state before it finishes: that measurement, not a second one.
  if (!last_ || last_time_ != in.time) last_ = measure(in);
  const Measured& m = *last_;
  output::CsvTable& table = out.table("profile.csv", columns(m.have_yielded));
  for (const ProfileBin& b : m.profile)
    if (b.count != 0) table.add_row(row(b, m.have_yielded));
  out.flush_tables();
  if (!m.error) return;
  const ProfileError& e = *m.error;
  const Real t0 = errors_.empty() ? in.time : errors_.front().first;
  const Real half = t0 + 0.5 * (in.time - t0);
  Real worst = e.rmse, worst_t = in.time;
  for (const auto& [t, rmse] : errors_)
    if (t >= half - 1e-12 * std::max<Real>(1, in.time) && rmse > worst) {
      worst = rmse;
      worst_t = t;
    }
  Json summary{{"t", in.time},
               {"rmse_u_over_u0", e.rmse},
               {"max_rmse_last_half", worst},
               {"t_of_max_rmse_last_half", worst_t},
               {"u0", e.reference_velocity},
               {"y0", exact_.plug_half_width()},
               {"beta", exact_.beta},
               {"bins", e.bins},
               {"bin_width", width_}};
  summary["plug_half_width"] = e.plug_half_width;
  if (e.unyielded_half_width) summary["unyielded_half_width"] = *e.unyielded_half_width;
  out.write_json("profile_summary.json", summary);
  spdlog::info(
      "velocity profile: RMSE of u/u0 = {:.4g} over {} bins (u0 = {:.5g}), largest over the last half of the run "
      "{:.4g} at t = {:.4g} s; plug half-width {:.4g}{} (analytic y0 = {:.4g})",
      e.rmse, e.bins, e.reference_velocity, worst, worst_t, e.plug_half_width,
      e.unyielded_half_width ? fmt::format(", unyielded half-width {:.4g}", *e.unyielded_half_width) : std::string(),
      exact_.plug_half_width());
}

// The RMSE at every output so far (the summary's largest over the last half); the last
// measurement is taken again from the particles where finish() needs it.
template <int D>
Json VelocityProfileRecorder<D>::checkpoint_state() const {
  Json errors = Json::array();
  for (const auto& [t, rmse] : errors_) errors.push_back({t, rmse});
  return {{"errors", errors}};
}

template <int D>
void VelocityProfileRecorder<D>::restore_checkpoint_state(const Json& s) {
  errors_.clear();
  for (const Json& e : s.at("errors")) errors_.emplace_back(e.at(0).get<Real>(), e.at(1).get<Real>());
  last_.reset();
}

template class VelocityProfileRecorder<2>;
template class VelocityProfileRecorder<3>;

}  // namespace wcmps
