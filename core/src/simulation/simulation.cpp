// One simulation: set-up from the scene and Algorithm 1 of the paper (see simulation.hpp).
#include "wcmps/simulation/simulation.hpp"

#include "wcmps/base/errors.hpp"
#include "wcmps/mps/lattice_constants.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/simulation/front_tracker.hpp"
#include "wcmps/stepping/artificial_viscosity.hpp"
#include "wcmps/stepping/particle_collision.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace wcmps {

namespace {

template <int D>
Vec<D> to_vec(const std::vector<Real>& v) {
  Vec<D> out;
  for (int a = 0; a < D; ++a) out[a] = v[static_cast<std::size_t>(a)];
  return out;
}

// The rheology's factory for this dimension.
template <int D>
const auto& rheology_factory(const ModelEntry& e) {
  if constexpr (D == 2) return e.rheology2; else return e.rheology3;
}
template <int D>
const auto& boundary_factory(const ModelEntry& e) {
  if constexpr (D == 2) return e.boundary2; else return e.boundary3;
}
template <int D>
const auto& effective_pressure_factory(const ModelEntry& e) {
  if constexpr (D == 2) return e.effective_pressure2; else return e.effective_pressure3;
}

void note_plugin(std::vector<PluginInfo>& used, const PluginInfo& p) {
  for (const auto& q : used)
    if (q.path == p.path) return;
  used.push_back(p);
}

constexpr std::size_t rheology_block = 1024;  // particles per rheology call

// Builds a model; an InputError from the model's constructor (cross-key rules its table cannot
// state) gets the scene file's name in front, like the table's own errors.
template <class Factory, class... Args>
auto build_model(const Factory& factory, const std::string& src, const Args&... args) {
  try {
    return factory(args...);
  } catch (const InputError& e) {
    const std::string what = e.what();
    if (what.rfind(src, 0) == 0) throw;
    throw InputError(fmt::format("{}: {}", src, what));
  }
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const Scene& scene, const Registry& registry)
    : scene_(scene),
      kernel_{mps::kernel_type_from_name(scene.numerics.kernel), scene.numerics.re_over_spacing * scene.spacing},
      viscous_operator_(viscous_operator_from_name(scene.numerics.viscous_operator)),
      grid_(to_vec<D>(scene.domain_min), to_vec<D>(scene.domain_max), kernel_.re) {
  if (scene.dimension != D) throw std::logic_error("Simulation<D> built for a scene of another dimension");
  const std::string src = scene.source.string();
  const Real dl = scene.spacing;

  // Scene constants: n0 and lambda from the initial lattice (PAPER_NOTES, "Gaps").
  const mps::LatticeConstants lc = mps::lattice_constants<D>(kernel_, dl);
  context_.spacing = dl;
  context_.re = kernel_.re;
  context_.n0 = lc.n0;
  context_.lambda = lc.lambda;
  context_.gravity = to_vec<D>(scene.gravity);
  context_.domain_min = to_vec<D>(scene.domain_min);
  context_.domain_max = to_vec<D>(scene.domain_max);
  for (const auto& ph : scene.phases)
    context_.phases.push_back({ph.name, ph.kind, ph.density, ph.grain_density, ph.phi0, ph.pore_fluid_density});
  context_.clamp_negative_pressure = scene.numerics.eos.clamp_negative_pressure;
  const Vec<D> extent = context_.domain_max - context_.domain_min;
  if (extent.minCoeff() < 3 * kernel_.re)
    throw InputError(fmt::format("{}: domain: every side must be at least 3 r_e = {} m long; found {}", src,
                                 3 * kernel_.re, extent.minCoeff()));

  // Models.
  std::set<std::string> required;
  for (std::size_t k = 0; k < scene.phases.size(); ++k) {
    const auto& ph = scene.phases[k];
    const ModelEntry& e = registry.find(ModelKind::rheology, ph.rheology.model);
    rheology_.push_back(build_model(rheology_factory<D>(e), src, ph.rheology.parameters, context_));
    note_plugin(plugins_used_, e.plugin);
    for (const auto& f : rheology_.back()->required_fields()) required.insert(f);
    for (const auto& f : rheology_.back()->provided_fields())
      if (f == "yield_stress") need_yield_stress_ = true;
  }
  if (scene.effective_pressure) {
    const ModelEntry& e = registry.find(ModelKind::effective_pressure, scene.effective_pressure->model);
    effective_pressure_ = build_model(effective_pressure_factory<D>(e), src, scene.effective_pressure->parameters, context_);
    note_plugin(plugins_used_, e.plugin);
    for (const auto& f : effective_pressure_->required_fields()) required.insert(f);
  }
  if (required.count("effective_pressure") && !effective_pressure_)
    throw InputError(fmt::format("{}: effective_pressure: a phase's rheology needs the effective pressure p'; "
                                 "add an effective_pressure model to the scene",
                                 src));
  typename mps::CellGrid<D>::Periodicity periodic{};
  for (std::size_t b = 0; b < scene.boundaries.size(); ++b) {
    const ModelEntry& e = registry.find(ModelKind::boundary, scene.boundaries[b].model);
    boundaries_.push_back(build_model(boundary_factory<D>(e), src, scene.boundaries[b].parameters, context_));
    note_plugin(plugins_used_, e.plugin);
    if (auto axis = boundaries_.back()->periodic_axis()) {
      const Real cells = extent[*axis] / dl;
      if (std::abs(cells - std::round(cells)) > 1e-6)
        throw InputError(fmt::format("{}: boundaries[{}]: a periodic axis needs a domain length that is a whole "
                                     "number of particle spacings; found {} spacings",
                                     src, b, cells));
      periodic[static_cast<std::size_t>(*axis)] = true;
    }
  }
  for (int a = 0; a < D; ++a) context_.periodic[static_cast<std::size_t>(a)] = periodic[static_cast<std::size_t>(a)];

  // What this scene computes: the models' needs plus what the output asks for.
  const auto& fields = scene.output.fields;
  const bool all = std::find(fields.begin(), fields.end(), "all") != fields.end();
  auto wants = [&](const std::string& f) { return all || std::find(fields.begin(), fields.end(), f) != fields.end(); };
  // "all" writes what the models compute anyway; a field named explicitly is computed for the output.
  const bool named_strain_rate = std::find(fields.begin(), fields.end(), "strain_rate") != fields.end();
  const bool named_volume_fraction = std::find(fields.begin(), fields.end(), "volume_fraction") != fields.end();
  const bool named_yielded = std::find(fields.begin(), fields.end(), "yielded") != fields.end();
  need_strain_rate_ = required.count("strain_rate") > 0 || named_strain_rate || named_yielded;
  need_volume_fraction_ = required.count("volume_fraction") > 0 || named_volume_fraction;
  std::vector<std::string> known_fields{"viscosity", "strain_rate", "effective_pressure", "yield_stress",
                                        "volume_fraction", "yielded"};
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (fields[i] == "all") continue;
    if (std::find(known_fields.begin(), known_fields.end(), fields[i]) == known_fields.end()) {
      const std::string guess = closest_match(fields[i], known_fields);
      throw InputError(fmt::format("{}: output.fields[{}]: unknown field \"{}\"{}; fields: all, {}", src, i, fields[i],
                                   guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess),
                                   join(known_fields)));
    }
  }
  if (wants("yield_stress") && !all && !need_yield_stress_)
    throw InputError(fmt::format("{}: output.fields: \"yield_stress\" is asked for but no phase's rheology provides it", src));
  if (named_yielded && !need_yield_stress_)
    throw InputError(fmt::format("{}: output.fields: \"yielded\" (||tau|| > tau_y) is asked for but no phase's rheology provides a yield stress", src));
  // The yielded flag is cheap once strain rate and yield stress exist: "all" includes it then.
  need_yielded_ = need_yield_stress_ && need_strain_rate_ && wants("yielded");
  if (wants("effective_pressure") && !all && !effective_pressure_)
    throw InputError(fmt::format("{}: output.fields: \"effective_pressure\" is asked for but the scene has no effective_pressure model", src));
  if (wants("viscosity")) output_fields_.push_back("viscosity");
  if (need_strain_rate_ && wants("strain_rate")) output_fields_.push_back("strain_rate");
  if (effective_pressure_ && wants("effective_pressure")) output_fields_.push_back("effective_pressure");
  if (need_yield_stress_ && wants("yield_stress")) output_fields_.push_back("yield_stress");
  if (need_volume_fraction_ && wants("volume_fraction")) output_fields_.push_back("volume_fraction");

  // Particles.
  generation_ = generate_particles<D>(scene, context_, boundaries_, particles_);
  if (generation_.phase_particles == 0)
    throw InputError(fmt::format("{}: bodies: no particle lies inside the bodies (spacing {} m)", src, dl));
  // Coulomb walls: each ghost carries its wall's friction coefficient there (infinity: no limit).
  std::vector<Real> ghost_friction(particles_.size(), std::numeric_limits<Real>::infinity());
  std::vector<std::uint8_t> has_friction(boundaries_.size(), 0);
  const auto& ghost_normal = particles_.template field<Vec<D>>("wall_normal");
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!particles_.is_wall(i)) continue;
    const auto b = static_cast<std::size_t>(particles_.phase()[i]);
    if (const auto mu = boundaries_[b]->wall_friction(ghost_normal[i])) ghost_friction[i] = *mu, has_friction[b] = 1;
  }
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    if (!has_friction[b]) continue;
    if (viscous_operator_ != ViscousOperator::harmonic_mean)
      throw InputError(fmt::format("{}: boundaries[{}].friction: a Coulomb wall needs numerics.viscous_operator = "
                                   "\"harmonic_mean\"",
                                   src, b));
    if (!effective_pressure_)
      throw InputError(fmt::format("{}: boundaries[{}].friction: a Coulomb wall limits its stress on grains by their "
                                   "effective pressure p'; add an effective_pressure model to the scene",
                                   src, b));
    coulomb_walls_ = true;
  }
  if (coulomb_walls_) particles_.template add_field<Real>("wall_friction") = std::move(ghost_friction);
  // The grid covers the domain and the ghost layers outside it (non-periodic axes).
  Vec<D> grid_lo = context_.domain_min, grid_hi = context_.domain_max;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!particles_.is_wall(i)) continue;
    for (int a = 0; a < D; ++a) {
      if (periodic[static_cast<std::size_t>(a)]) continue;
      grid_lo[a] = std::min(grid_lo[a], particles_.position()[i][a] - scene.spacing);
      grid_hi[a] = std::max(grid_hi[a], particles_.position()[i][a] + scene.spacing);
    }
  }
  grid_ = mps::CellGrid<D>(grid_lo, grid_hi, kernel_.re, periodic);
  particles_.template add_field<Real>("viscosity");
  if (need_strain_rate_) particles_.template add_field<Real>("strain_rate");
  if (effective_pressure_) particles_.template add_field<Real>("effective_pressure");
  if (need_yield_stress_) particles_.template add_field<Real>("yield_stress");
  if (need_volume_fraction_) particles_.template add_field<Real>("volume_fraction");
  if (need_yielded_) particles_.template add_field<std::uint8_t>("yielded");
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec<D>& x = particles_.position()[i];
    if (particles_.is_wall(i)) continue;
    for (int a = 0; a < D; ++a)
      if (x[a] < context_.domain_min[a] || x[a] > context_.domain_max[a])
        throw InputError(fmt::format("{}: bodies: particle at {} lies outside the domain", src,
                                     fmt::join(std::vector<Real>(x.data(), x.data() + D), ", ")));
  }

  // The collapse measurements' reference: the initial main body of the front's phase.
  if (auto& f = scene_.output.front) {
    const FrontMeasure m = measure_front<D>(particles_, f->phase_index, f->axis, f->link_over_spacing * dl,
                                            context_.domain_min, context_.domain_max);
    Real back = std::numeric_limits<Real>::infinity(), bottom = back;
    for (std::size_t i : m.members) {
      back = std::min(back, particles_.position()[i][f->axis]);
      bottom = std::min(bottom, particles_.position()[i][D - 1]);
    }
    if (m.members.empty())
      throw InputError(fmt::format("{}: output.front.phase: phase \"{}\" has no particles to measure", src, f->phase));
    if (!f->origin) f->origin = back - 0.5 * dl;
    if (!f->base) f->base = bottom - 0.5 * dl;
    if (!f->l0) f->l0 = m.front + 0.5 * dl - *f->origin;
    if (!f->h0) f->h0 = m.max_height + 0.5 * dl - *f->base;
    auto& r = scene_.resolved["output"]["front"];
    r["origin"] = *f->origin;
    r["base"] = *f->base;
    r["l0"] = *f->l0;
    r["h0"] = *f->h0;
  }

  // Equation of state; c0 derived when unset (PAPER_NOTES: c0 = 10 sqrt(2 g H)).
  eos_.gamma = scene.numerics.eos.gamma;
  eos_.n0 = context_.n0;
  eos_.clamp_negative = scene.numerics.eos.clamp_negative_pressure;
  if (scene.numerics.eos.sound_speed) {
    eos_.sound_speed = *scene.numerics.eos.sound_speed;
  } else {
    const Real g = context_.gravity.norm();
    if (!(g > 0))
      throw InputError(fmt::format("{}: numerics.eos.sound_speed: required when gravity is zero (it cannot be derived)", src));
    const Vec<D> down = context_.gravity / g;
    Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      if (particles_.is_wall(i)) continue;
      const Real h = -particles_.position()[i].dot(down);
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
    const Real H = std::max(hi - lo + dl, dl);
    eos_.sound_speed = 10.0 * std::sqrt(2.0 * g * H);
  }
  nu_av_ = scene.numerics.artificial_viscosity * eos_.sound_speed * dl;

  // Explicit or implicit viscosity: "auto" is implicit where the viscous limit would bind, i.e.
  // where the largest viscosity a model can give makes rho dl^2 / (2 D eta) < dl / c0.
  const std::string& integration = scene.numerics.viscous_integration;
  if (integration == "implicit") {
    implicit_ = true;
  } else if (integration == "auto") {
    Real min_ratio = std::numeric_limits<Real>::infinity();
    for (std::size_t k = 0; k < rheology_.size(); ++k)
      min_ratio = std::min(min_ratio, scene.phases[k].density / rheology_[k]->viscosity_bound());
    const Real viscous = min_ratio * dl * dl / (2.0 * D), acoustic = dl / eos_.sound_speed;
    implicit_ = viscous < acoustic && viscous_operator_ == ViscousOperator::harmonic_mean;
  }
  scene_.resolved["numerics"]["viscous_integration_used"] = implicit_ ? "implicit" : "explicit";
  scene_.resolved["numerics"]["eos"]["sound_speed"] = eos_.sound_speed;
  scene_.resolved["numerics"]["n0"] = context_.n0;
  scene_.resolved["numerics"]["lambda"] = context_.lambda;
  scene_.resolved["numerics"]["re"] = kernel_.re;
  if (!scene.output.interval) scene_.resolved["output"]["interval"] = scene.time.t_end / 100;

  // Initial state: sorted, n and p from the lattice, ghosts from the flow, viscosity.
  reorder();
  mps::number_density<D>(grid_, particles_.position(), kernel_, particles_.number_density(), phase_mask_);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (phase_mask_[i]) particles_.pressure()[i] = eos_.pressure(particles_.density()[i], particles_.number_density()[i]);
  update_ghosts(0);
  compute_viscosity();
}

template <int D>
Simulation<D>::~Simulation() = default;

template <int D>
StepContext<D> Simulation<D>::step_context(Real time, Real dt) {
  return StepContext<D>{context_, particles_, grid_, kernel_, time, dt};
}

template <int D>
void Simulation<D>::rebuild_index_lists() {
  const std::size_t n = particles_.size();
  phase_members_.assign(scene_.phases.size(), {});
  ghost_members_.assign(boundaries_.size(), {});
  phase_mask_.assign(n, 0);
  wall_mask_.assign(n, 0);
  granular_mask_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto owner = static_cast<std::size_t>(particles_.phase()[i]);
    if (particles_.is_wall(i)) {
      wall_mask_[i] = 1;
      ghost_members_[owner].push_back(static_cast<Index>(i));
    } else {
      phase_mask_[i] = 1;
      granular_mask_[i] = context_.phases[owner].granular() ? 1 : 0;
      phase_members_[owner].push_back(static_cast<Index>(i));
    }
  }
  strain_tensor_.resize(n);
  stress_.resize(n);
  viscous_force_.resize(n);
  pressure_gradient_.resize(n);
  old_position_.resize(n);
}

template <int D>
void Simulation<D>::reorder() {
  // Sort by cell so that neighbours are close in memory; every registered field moves together.
  grid_.build(particles_.position());
  const auto order = grid_.sorted_indices();
  std::vector<Index> permutation(order.begin(), order.end());
  particles_.permute(permutation);
  grid_.build(particles_.position());
  rebuild_index_lists();
}

template <int D>
void Simulation<D>::update_ghosts(Real time) {
  const StepContext<D> ctx = step_context(time, last_dt_.dt);
  for (std::size_t b = 0; b < boundaries_.size(); ++b) boundaries_[b]->update_ghosts(ctx, ghost_members_[b]);
}

template <int D>
void Simulation<D>::compute_viscosity() {
  // Strain rate (Eq. srt, erratum 6) only where a model or the output needs it.
  std::vector<Real>* strain = need_strain_rate_ ? &particles_.template field<Real>("strain_rate") : nullptr;
  if (strain) {
    mps::strain_rate<D>(grid_, particles_.position(), kernel_, context_.n0, particles_.velocity(), strain_tensor_, phase_mask_);
    mps::strain_rate_norm<D>(strain_tensor_, *strain, phase_mask_);
  }
  // Volume fraction (Eq. vf) before the effective pressure that may use it.
  if (need_volume_fraction_)
    mps::volume_fraction<D>(grid_, particles_.position(), kernel_, context_.n0, granular_mask_, wall_mask_,
                            particles_.template field<Real>("volume_fraction"), phase_mask_);
  std::vector<Real>* p_eff = effective_pressure_ ? &particles_.template field<Real>("effective_pressure") : nullptr;
  if (p_eff) effective_pressure_->evaluate(step_context(time_, last_dt_.dt), *p_eff);
  std::vector<Real>& eta = particles_.template field<Real>("viscosity");
  std::vector<Real>* tau_y = need_yield_stress_ ? &particles_.template field<Real>("yield_stress") : nullptr;
  std::vector<std::uint8_t>* yielded = need_yielded_ ? &particles_.template field<std::uint8_t>("yielded") : nullptr;

  // Rheology per phase, per block of particles: gather inputs contiguously, one call per block.
  for (std::size_t k = 0; k < phase_members_.size(); ++k) {
    const auto& members = phase_members_[k];
    const std::size_t n = members.size();
    block_in_.resize(n);
    block_p_.resize(n);
    block_eta_.resize(n);
    block_tau_.resize(n);
    const RheologyModel& model = *rheology_[k];
    const auto blocks = static_cast<Index>((n + rheology_block - 1) / rheology_block);
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) {
      const std::size_t lo = static_cast<std::size_t>(b) * rheology_block, hi = std::min(n, lo + rheology_block);
      for (std::size_t m = lo; m < hi; ++m) {
        const auto i = static_cast<std::size_t>(members[m]);
        block_in_[m] = strain ? (*strain)[i] : 0.0;
        block_p_[m] = p_eff ? (*p_eff)[i] : 0.0;
      }
      RheologyBlock blk{hi - lo, block_in_.data() + lo, p_eff ? block_p_.data() + lo : nullptr, block_eta_.data() + lo,
                        tau_y ? block_tau_.data() + lo : nullptr};
      model.evaluate(blk);
      for (std::size_t m = lo; m < hi; ++m) {
        const auto i = static_cast<std::size_t>(members[m]);
        eta[i] = block_eta_[m];
        if (tau_y) (*tau_y)[i] = block_tau_[m];
        // Yielded where ||tau|| = 2 eta ||E'|| exceeds tau_y (Eq. H-B's condition).
        if (yielded) (*yielded)[i] = 2 * block_eta_[m] * block_in_[m] > block_tau_[m] ? 1 : 0;
      }
    }
  }
}

template <int D>
TimeStepLimit Simulation<D>::time_step_limit() const {
  const auto& u = particles_.velocity();
  const auto& rho = particles_.density();
  const auto& eta = particles_.template field<Real>("viscosity");
  Real max_speed2 = 0, min_ratio = std::numeric_limits<Real>::infinity();
  const auto n = static_cast<Index>(particles_.size());
#pragma omp parallel for reduction(max : max_speed2) reduction(min : min_ratio)
  for (Index i = 0; i < n; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!phase_mask_[ui]) continue;
    max_speed2 = std::max(max_speed2, u[ui].squaredNorm());
    if (eta[ui] > 0) min_ratio = std::min(min_ratio, rho[ui] / eta[ui]);
  }
  if (implicit_) min_ratio = std::numeric_limits<Real>::infinity();  // backward Euler: no viscous limit
  if (nu_av_ > 0) min_ratio = std::min(min_ratio, 1.0 / nu_av_);  // the artificial viscosity's own limit
  return wcmps::time_step_limit(scene_.time.cfl, scene_.spacing, D, eos_.sound_speed, std::sqrt(max_speed2), min_ratio,
                                scene_.time.dt_max);
}

template <int D>
void Simulation<D>::step(Real dt_cap) {
  auto clock = StepTimers::Clock::now();
  // Prescribed motion of moving boundaries, then the neighbour grid at r^t.
  {
    const StepContext<D> ctx = step_context(time_, last_dt_.dt);
    for (std::size_t b = 0; b < boundaries_.size(); ++b) boundaries_[b]->move(ctx, ghost_members_[b]);
  }
  clock = timers_.lap(StepPhase::boundaries, clock);
  if (steps_ % scene_.numerics.sort_interval == 0) reorder();
  else grid_.build(particles_.position());
  clock = timers_.lap(StepPhase::neighbours, clock);

  auto& x = particles_.position();
  auto& u = particles_.velocity();
  auto& p = particles_.pressure();
  auto& n_star = particles_.number_density();
  const auto& rho = particles_.density();
  const auto N = static_cast<Index>(particles_.size());

  // Algorithm 1, first loop: ghosts, strain rate, effective pressure, yield stress, viscosity.
  update_ghosts(time_);
  clock = timers_.lap(StepPhase::boundaries, clock);
  compute_viscosity();
  clock = timers_.lap(StepPhase::viscosity, clock);

  // Second loop: viscous force (Eq. SS1-3), pressure force at t (Eq. p_grad); predictor.
  if (coulomb_walls_) {
    const auto& p_eff = particles_.template field<Real>("effective_pressure");
    coulomb_normal_stress_.resize(particles_.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      coulomb_normal_stress_[ui] = granular_mask_[ui] ? std::max<Real>(p_eff[ui], 0) : Real(-1);
    }
  }
  const WallFriction<D> friction{coulomb_walls_ ? std::span<const Real>(particles_.template field<Real>("wall_friction")) : std::span<const Real>{},
                                 particles_.template field<Vec<D>>("wall_normal"), coulomb_normal_stress_};
  const ViscousInput<D> vin{grid_, x, u, particles_.template field<Real>("viscosity"), wall_mask_, kernel_,
                            context_.n0, context_.lambda, coulomb_walls_ ? &friction : nullptr};
  if (implicit_) std::fill(viscous_force_.begin(), viscous_force_.end(), Vec<D>::Zero());
  else viscous_term<D>(viscous_operator_, vin, viscous_force_, stress_);
  if (nu_av_ > 0)
    add_artificial_viscosity<D>(grid_, x, u, rho, phase_mask_, kernel_, context_.n0, context_.lambda, nu_av_, viscous_force_);
  clock = timers_.lap(StepPhase::viscous_term, clock);
  mps::pressure_gradient<D>(grid_, x, kernel_, context_.n0, p, rho, pressure_gradient_, phase_mask_);
  clock = timers_.lap(StepPhase::pressure_gradient, clock);

  last_dt_ = time_step_limit();
  if (dt_cap < last_dt_.dt) last_dt_ = {dt_cap, "t_end"};
  const Real dt = last_dt_.dt;
  const Real alpha = scene_.numerics.alpha;
  const Vec<D> g = context_.gravity;
  if (implicit_) {
    // Backward Euler for the viscous part (operator II): solve
    // rho u* / dt - sum_j c_ij (u*_j - u*_i) = rho b / dt, b = u^t + dt (g + f_av/rho - (1 - alpha) grad p^t),
    // warm-started from u^t; the viscosity is lagged (Picard), re-evaluated picard_iterations times.
    implicit_rhs_.resize(particles_.size());
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      implicit_rhs_[ui] = phase_mask_[ui] ? Vec<D>(u[ui] + dt * (g + viscous_force_[ui] / rho[ui] - (1 - alpha) * pressure_gradient_[ui]))
                                          : u[ui];
    }
    const ImplicitSolverSettings settings{scene_.numerics.implicit.tolerance, scene_.numerics.implicit.max_iterations};
    for (Index k = 0; k <= scene_.numerics.implicit.picard_iterations; ++k) {
      if (k > 0) compute_viscosity();  // from the predicted velocity
      implicit_operator_.assemble(vin, rho, dt);
      last_solve_ = implicit_operator_.solve(implicit_rhs_, u, settings);
      solver_stats_.iterations += last_solve_.iterations;
      ++solver_stats_.solves;
      solver_stats_.max_residual = std::max(solver_stats_.max_residual, last_solve_.relative_residual);
      if (!last_solve_.converged) break;
    }
    clock = timers_.lap(StepPhase::viscous_term, clock);
  }
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    old_position_[ui] = x[ui];
    if (!phase_mask_[ui]) continue;
    // u* = u^t + dt/rho (f + div tau - (1 - alpha) grad p^t), f = rho g; r* = r^t + dt u*.
    if (!implicit_) u[ui] += dt * (g + viscous_force_[ui] / rho[ui] - (1 - alpha) * pressure_gradient_[ui]);
    x[ui] += dt * u[ui];
  }
  clock = timers_.lap(StepPhase::update, clock);

  // Third loop: n* at the predicted positions and the new pressure (Eq. EOS).
  grid_.build(particles_.position());
  clock = timers_.lap(StepPhase::neighbours, clock);
  mps::number_density<D>(grid_, x, kernel_, n_star, phase_mask_);
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (phase_mask_[ui]) p[ui] = eos_.pressure(rho[ui], n_star[ui]);
  }
  clock = timers_.lap(StepPhase::number_density_eos, clock);
  update_ghosts(time_ + dt);
  clock = timers_.lap(StepPhase::boundaries, clock);

  // Fourth loop: correction u' = -alpha dt/rho grad p^{t+dt}; r^{t+dt} = r^t + dt u^{t+dt}.
  mps::pressure_gradient<D>(grid_, x, kernel_, context_.n0, p, rho, pressure_gradient_, phase_mask_);
  clock = timers_.lap(StepPhase::pressure_gradient, clock);
  const bool collide = scene_.numerics.collision_distance > 0;
  if (collide) {
    // DPC collision term on u^{t+dt} at the predicted positions (the grid holds r*).
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (phase_mask_[ui]) u[ui] -= alpha * dt * pressure_gradient_[ui];
    }
    collision_du_.resize(particles_.size());
    const CollisionInput c{scene_.numerics.collision_distance * scene_.spacing, kernel_.type};
    collisions_ += particle_collision<D>(grid_, x, u, rho, phase_mask_,
                                         particles_.template field<Vec<D>>("wall_normal"), c, collision_du_);
  }
  Index crossings = 0;
  Real vmax2 = 0;
#pragma omp parallel for schedule(static) reduction(+ : crossings) reduction(max : vmax2)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!phase_mask_[ui]) continue;
    if (collide) u[ui] += collision_du_[ui];
    else u[ui] -= alpha * dt * pressure_gradient_[ui];
    Vec<D> xi = old_position_[ui] + dt * u[ui];
    for (const auto& b : boundaries_)
      if (!b->constrain(context_, xi, u[ui])) ++crossings;
    grid_.wrap(xi);
    x[ui] = xi;
    vmax2 = std::max(vmax2, u[ui].squaredNorm());
  }
  wall_crossings_ += crossings;
  last_step_crossings_ = crossings;
  time_ += dt;
  ++steps_;
  max_mach_ = std::max(max_mach_, std::sqrt(vmax2) / eos_.sound_speed);
  timers_.lap(StepPhase::update, clock);
}

template <int D>
typename Simulation<D>::SolverStats Simulation<D>::take_solver_stats() {
  const SolverStats out = solver_stats_;
  solver_stats_ = {};
  return out;
}

template <int D>
std::optional<Fault> Simulation<D>::check_guards() const {
  const auto& x = particles_.position();
  const auto& u = particles_.velocity();
  const auto& p = particles_.pressure();
  const auto& n = particles_.number_density();
  const auto& eta = particles_.template field<Real>("viscosity");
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
    return Fault{"NaN or Inf in a particle field", particles_.id()[static_cast<std::size_t>(bad_value)], describe(bad_value)};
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
  Real ke = 0, pe = 0, vmax2 = 0, dn = 0;
  const Vec<D> g = context_.gravity;
#pragma omp parallel for reduction(+ : ke, pe) reduction(max : vmax2, dn)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!phase_mask_[ui]) continue;
    const Real m = rho[ui] * volume;
    ke += 0.5 * m * u[ui].squaredNorm();
    pe -= m * g.dot(x[ui]);
    vmax2 = std::max(vmax2, u[ui].squaredNorm());
    dn = std::max(dn, std::abs(n[ui] / context_.n0 - 1));
  }
  d.kinetic_energy = ke;
  d.potential_energy = pe;
  d.max_speed = std::sqrt(vmax2);
  d.max_density_error = dn;
  d.wall_crossings = wall_crossings_;
  d.collisions = collisions_;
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
  std::vector<std::string> vnames = D == 2 ? std::vector<std::string>{"vx", "vy"} : std::vector<std::string>{"vx", "vy", "vz"};
  output::PointField vel{"velocity", output::ScalarType::Float64, D,
                         particles_.velocity().empty() ? nullptr : particles_.velocity().front().data(), vnames, {}};
  cloud.fields.push_back(vel);
  cloud.fields.push_back(make_field("pressure", particles_.pressure()));
  cloud.fields.push_back(make_field("number_density", particles_.number_density()));
  for (const auto& f : output_fields_) cloud.fields.push_back(make_field(f, particles_.template field<Real>(f)));
  if (need_yielded_) cloud.fields.push_back(make_field("yielded", particles_.template field<std::uint8_t>("yielded")));
  return cloud;
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace wcmps
