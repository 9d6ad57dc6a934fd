// What the run loop and the writers read of a simulation between steps: the guards' faults, the
// figures of diagnostics.csv, the particles as the writers see them, the memory held.
#include "wcmps/simulation/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace wcmps {

template <int D>
std::optional<Fault> Simulation<D>::check_guards() const {
  const auto& x = particles_.position();
  const auto& u = particles_.velocity();
  const auto& p = particles_.pressure();
  const auto& n = particles_.number_density();
  const auto eta = FieldHandle<const Real>(viscosity_).span();
  const auto N = static_cast<Index>(particles_.size());
  const Index none = std::numeric_limits<Index>::max();
  Index bad_value = none, outside = none, over_pressure = none;
  const Real p_max = scene_.guards.max_pressure.value_or(std::numeric_limits<Real>::infinity());
#pragma omp parallel for reduction(min : bad_value, outside, over_pressure)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!phase_mask_[ui]) continue;
    if (!x[ui].allFinite() || !u[ui].allFinite() || !std::isfinite(p[ui]) || !std::isfinite(n[ui]) ||
        !std::isfinite(eta[ui]))
      bad_value = std::min(bad_value, i);
    for (int a = 0; a < D; ++a)
      if (!grid_.periodic()[static_cast<std::size_t>(a)] &&
          (x[ui][a] < context_.domain_min[a] || x[ui][a] > context_.domain_max[a]))
        outside = std::min(outside, i);
    if (std::abs(p[ui]) > p_max) over_pressure = std::min(over_pressure, i);
  }
  auto describe = [&](Index i) {
    const auto ui = static_cast<std::size_t>(i);
    return fmt::format("position ({}), velocity ({}), pressure {}, number density {}, viscosity {}",
                       fmt::join(x[ui].data(), x[ui].data() + D, ", "), fmt::join(u[ui].data(), u[ui].data() + D, ", "),
                       p[ui], n[ui], eta[ui]);
  };
  if (bad_value != none)
    return Fault{"NaN or Inf in a particle field", particles_.id()[static_cast<std::size_t>(bad_value)],
                 describe(bad_value)};
  if (outside != none)
    return Fault{"particle left the domain", particles_.id()[static_cast<std::size_t>(outside)], describe(outside)};
  if (over_pressure != none)
    return Fault{fmt::format("pressure beyond the bound guards.max_pressure = {} Pa", p_max),
                 particles_.id()[static_cast<std::size_t>(over_pressure)], describe(over_pressure)};
  return std::nullopt;
}

template <int D>
Diagnostics Simulation<D>::diagnostics() const {
  Diagnostics d;
  d.count_per_phase.assign(scene_.phases.size(), 0);
  for (std::size_t k = 0; k < phase_members_.size(); ++k) d.count_per_phase[k] = phase_members_[k].size();
  const Real volume = std::pow(scene_.spacing, D);
  const auto& x = particles_.position();
  const auto& u = particles_.velocity();
  const auto& rho = particles_.density();
  const auto& n = particles_.number_density();
  const auto N = static_cast<Index>(particles_.size());
  // The energies as sums over fixed blocks of particles added in block order, the maxima exact:
  // the same bits for any thread count, so that the thread governor (thread_governor.hpp) changes
  // no figure of diagnostics.csv.
  constexpr Index block = 4096;
  const Index blocks = (N + block - 1) / block;
  std::vector<Real> ke_of(static_cast<std::size_t>(blocks)), pe_of(ke_of.size());
  Real vmax2 = 0, dn = 0;
  const Vec<D> g = context_.gravity;
#pragma omp parallel for schedule(static) reduction(max : vmax2, dn)
  for (Index b = 0; b < blocks; ++b) {
    Real ke_b = 0, pe_b = 0;
    for (Index i = b * block; i < std::min(N, (b + 1) * block); ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!phase_mask_[ui]) continue;
      const Real m = rho[ui] * volume;
      ke_b += 0.5 * m * u[ui].squaredNorm();
      pe_b -= m * g.dot(x[ui]);
      vmax2 = std::max(vmax2, u[ui].squaredNorm());
      dn = std::max(dn, std::abs(n[ui] / context_.n0 - 1));
    }
    ke_of[static_cast<std::size_t>(b)] = ke_b;
    pe_of[static_cast<std::size_t>(b)] = pe_b;
  }
  Real ke = 0, pe = 0;
  for (std::size_t b = 0; b < ke_of.size(); ++b) {
    ke += ke_of[b];
    pe += pe_of[b];
  }
  d.kinetic_energy = ke;
  d.potential_energy = pe;
  d.max_speed = std::sqrt(vmax2);
  d.max_density_error = dn;
  d.wall_crossings = wall_crossings_;
  d.max_wall_push = max_wall_push_ / scene_.spacing;
  for (const auto& hook : hooks_)
    for (auto& figure : hook->diagnostics()) d.hooks.push_back(std::move(figure));
  return d;
}

template <int D>
output::PointCloud Simulation<D>::point_cloud() const {
  using output::make_field;
  output::PointCloud cloud;
  cloud.count = particles_.size();
  cloud.dimension = D;
  cloud.positions = particles_.position().empty() ? nullptr : particles_.position().front().data();
  // Phase for the output: the phase index for phase particles, phases + b for the ghosts of
  // boundary b, labelled by name in the CSV ("wall" particles are named by their boundary model).
  std::vector<std::string> labels;
  for (const auto& ph : scene_.phases) labels.push_back(ph.name);
  for (std::size_t b = 0; b < scene_.boundaries.size(); ++b)
    labels.push_back(fmt::format("{}{}", scene_.boundaries[b].model, b));
  output_phase_.resize(particles_.size());
  const auto nphases = static_cast<std::int32_t>(scene_.phases.size());
  for (std::size_t i = 0; i < particles_.size(); ++i)
    output_phase_[i] = particles_.phase()[i] + (particles_.is_wall(i) ? nphases : 0);
  cloud.fields.push_back(make_field("id", particles_.id()));
  cloud.fields.push_back(output::PointField{"phase", output::ScalarType::Int32, 1, output_phase_.data(), {}, labels});
  cloud.fields.push_back(make_field("kind", particles_.kind()));
  std::vector<std::string> vnames =
      D == 2 ? std::vector<std::string>{"vx", "vy"} : std::vector<std::string>{"vx", "vy", "vz"};
  output::PointField vel{"velocity", output::ScalarType::Float64,
                         D,          particles_.velocity().empty() ? nullptr : particles_.velocity().front().data(),
                         vnames,     {}};
  cloud.fields.push_back(vel);
  cloud.fields.push_back(make_field("pressure", particles_.pressure()));
  cloud.fields.push_back(make_field("number_density", particles_.number_density()));
  for (const auto& f : output_fields_) cloud.fields.push_back(make_field(f, particles_.template field<Real>(f)));
  if (yielded_) cloud.fields.push_back(make_field("yielded", particles_.template field<std::uint8_t>("yielded")));
  return cloud;
}

template <int D>
std::vector<ArrayUse> Simulation<D>::memory_use() const {
  std::vector<ArrayUse> out;
  for (const auto& f : particles_.fields()) {
    const std::size_t scalar = f->type() == FieldType::uint8 ? 1 : f->type() == FieldType::int32 ? 4 : 8;
    out.push_back({f->name(), f->size() * scalar * static_cast<std::size_t>(f->components())});
  }
  auto scratch = [&](const char* what, const auto& v) {
    if (v.capacity() > 0) out.push_back({fmt::format("scratch: {}", what), v.capacity() * sizeof(v[0])});
  };
  scratch("strain tensor", strain_tensor_);
  scratch("stress tensor", stress_);
  scratch("laplacian correction", laplacian_correction_);
  scratch("viscous force", viscous_force_);
  scratch("pressure gradient", pressure_gradient_);
  scratch("old position", old_position_);
  scratch("rheology block inputs", block_in_);
  scratch("rheology block p'", block_p_);
  scratch("rheology block viscosity", block_eta_);
  scratch("rheology block yield stress", block_tau_);
  scratch("rheology block yielded", block_yielded_);
  scratch("granular mask", granular_mask_);
  scratch("implicit right-hand side", implicit_rhs_);
  if (pairs_at_star_.bytes() > 0) out.push_back({"scratch: pairs kept at r*", pairs_at_star_.bytes()});
  return out;
}

// The members defined here, for both dimensions (the class itself is instantiated in simulation.cpp).
#define WCMPS_INSTANTIATE_OBSERVE(D)                                 \
  template std::optional<Fault> Simulation<D>::check_guards() const; \
  template Diagnostics Simulation<D>::diagnostics() const;           \
  template output::PointCloud Simulation<D>::point_cloud() const;    \
  template std::vector<ArrayUse> Simulation<D>::memory_use() const;
WCMPS_INSTANTIATE_OBSERVE(2)
WCMPS_INSTANTIATE_OBSERVE(3)

}  // namespace wcmps
