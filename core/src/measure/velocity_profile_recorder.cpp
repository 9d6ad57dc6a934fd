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
    : spec_(spec), spacing_(spacing) {}

template <int D>
void VelocityProfileRecorder<D>::record(const RecordInput<D>&, output::RunOutput&) {}  // the end only

template <int D>
void VelocityProfileRecorder<D>::finish(const RecordInput<D>& in, output::RunOutput& out) {
  const Real width = spec_.bin.value_or(spacing_);
  BinghamPoiseuille exact;  // the analytic profile, when the scene gives one
  if (spec_.reference) exact = BinghamPoiseuille{*spec_.reference};
  ProfileSpec bins{spec_.phase_index, spec_.along, spec_.across, 0, width, 0};
  if (spec_.reference) {
    bins.lower = spec_.reference->centre - spec_.reference->half_width;
    bins.bins = static_cast<std::size_t>(std::ceil(2 * spec_.reference->half_width / width - 1e-9));
  } else {
    bins.lower = in.scene.domain_min[spec_.across];
    bins.bins = static_cast<std::size_t>(std::ceil((in.scene.domain_max[spec_.across] - bins.lower) / width - 1e-9));
  }
  const auto& ps = in.particles;
  const bool have_yielded = ps.has_field(std::string(fields::yielded.name));
  const auto profile = velocity_profile<D>(
      ps, bins, have_yielded ? &ps.template field<std::uint8_t>(std::string(fields::yielded.name)) : nullptr);
  const char* axes = "xyz";
  std::vector<std::string> columns{std::string(1, axes[spec_.across]), "u", "count"};
  if (spec_.reference) columns.push_back("u_analytic");
  if (have_yielded) columns.push_back("yielded_fraction");
  output::CsvTable& table = out.table("profile.csv", columns);
  for (const ProfileBin& b : profile) {
    if (b.count == 0) continue;
    std::vector<output::CsvValue> row{b.position, b.velocity, static_cast<Index>(b.count)};
    if (spec_.reference) row.emplace_back(exact.velocity(b.position));
    if (have_yielded) row.emplace_back(b.yielded_fraction);
    table.add_row(std::move(row));
  }
  out.flush_tables();
  if (!spec_.reference) return;
  const ProfileError e = profile_error(profile, exact, width, have_yielded);
  Json summary{
      {"t", in.time},   {"rmse_u_over_u0", e.rmse}, {"u0", e.reference_velocity}, {"y0", exact.plug_half_width()},
      {"bins", e.bins}, {"bin_width", width}};
  summary["plug_half_width"] = e.plug_half_width;
  if (e.unyielded_half_width) summary["unyielded_half_width"] = *e.unyielded_half_width;
  out.write_json("profile_summary.json", summary);
  spdlog::info(
      "velocity profile: RMSE of u/u0 = {:.4g} over {} bins (u0 = {:.5g}); plug half-width {:.4g}{} "
      "(analytic y0 = {:.4g})",
      e.rmse, e.bins, e.reference_velocity, e.plug_half_width,
      e.unyielded_half_width ? fmt::format(", unyielded half-width {:.4g}", *e.unyielded_half_width) : std::string(),
      exact.plug_half_width());
}

template class VelocityProfileRecorder<2>;
template class VelocityProfileRecorder<3>;

}  // namespace wcmps
