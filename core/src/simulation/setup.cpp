// The set-up stage: from a validated scene to a simulation ready for its first step. It builds the
// models and hooks the scene names, lays the particles, allocates exactly the fields the models,
// hooks and output use (and turns on the core passes that compute them), builds the neighbour
// grid, derives c0 and the viscous integration, and lets every model take its field handles.
// Everything that can be wrong with the input is found here, before anything runs or is written.
#include "wcmps/simulation/simulation.hpp"

#include "build_options.hpp"
#include "wcmps/base/errors.hpp"
#include "wcmps/measure/collapse_recorder.hpp"
#include "wcmps/measure/spread_recorder.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/particles/field_names.hpp"
#include "wcmps/simulation/boundary_conflicts.hpp"
#include "wcmps/simulation/scene_context.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace wcmps {

namespace {

void note_plugin(std::vector<PluginInfo>& used, const PluginInfo& p) {
  for (const auto& q : used)
    if (q.path == p.path) return;
  used.push_back(p);
}

bool contains(const std::vector<std::string>& v, std::string_view s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// The fields the core knows that the output may name, in the order they are written.
const std::vector<std::string>& output_field_names() {
  static const std::vector<std::string> names{
      std::string(fields::viscosity.name),          std::string(fields::strain_rate.name),
      std::string(fields::effective_pressure.name), std::string(fields::yield_stress.name),
      std::string(fields::volume_fraction.name),    std::string(fields::yielded.name)};
  return names;
}

// The output's request: "all" writes what the models compute anyway; a field named explicitly is
// computed for it.
struct OutputRequest {
  const std::vector<std::string>& names;
  bool all = contains(names, "all");
  bool named(std::string_view f) const { return contains(names, f); }
  bool wants(std::string_view f) const { return all || named(f); }
};

// Every field the output names exists in this scene, or can be computed for it.
void check_output_fields(const OutputRequest& out, const FieldDemand& demand, bool effective_pressure,
                         const std::string& src) {
  std::vector<std::string> known = output_field_names();
  if (demand.writes(fields::wall_coupling_scale.name)) known.emplace_back(fields::wall_coupling_scale.name);
  for (std::size_t i = 0; i < out.names.size(); ++i) {
    if (out.names[i] == "all" || contains(known, out.names[i])) continue;
    const std::string guess = closest_match(out.names[i], known);
    throw InputError(fmt::format("{}: output.fields[{}]: unknown field \"{}\"{}; fields: all, {}", src, i, out.names[i],
                                 guess.empty() ? "" : fmt::format(" (did you mean '{}'?)", guess), join(known)));
  }
  if (out.named(fields::yield_stress.name) && !demand.rheology_yield_stress)
    throw InputError(
        fmt::format("{}: output.fields: \"yield_stress\" is asked for but no phase's rheology provides it", src));
  if (out.named(fields::yielded.name) && !demand.rheology_yielded)
    throw InputError(
        fmt::format("{}: output.fields: \"yielded\" (||tau|| > tau_y) is asked for but no phase's rheology "
                    "provides it",
                    src));
  if (out.named(fields::effective_pressure.name) && !effective_pressure)
    throw InputError(
        fmt::format("{}: output.fields: \"effective_pressure\" is asked for but the scene has no "
                    "effective_pressure model",
                    src));
}

// Every field read is computed by somebody, or exists (the core's fields, a boundary's ghost fields).
void check_reads(const FieldDemand& demand, bool effective_pressure,
                 const std::vector<std::unique_ptr<FieldBase>>& existing, const std::string& src) {
  for (const auto& [f, who] : demand.reader) {
    if (f == fields::effective_pressure.name && !effective_pressure)
      throw InputError(
          fmt::format("{}: effective_pressure: {} reads the effective pressure p', which only an "
                      "effective_pressure model computes; add an effective_pressure model to the scene",
                      src, who));
    const bool computed = f == fields::strain_rate.name || f == fields::volume_fraction.name ||
                          f == fields::viscosity.name || demand.writes(f) ||
                          (f == fields::yield_stress.name && demand.rheology_yield_stress) ||
                          (f == fields::yielded.name && demand.rheology_yielded);
    const std::string& name = f;  // a structured binding cannot be captured by a lambda in clang 14's C++20
    const bool exists = std::any_of(existing.begin(), existing.end(), [&](const auto& e) { return e->name() == name; });
    if (!computed && !exists)
      throw InputError(
          fmt::format("{}: {} reads the particle field '{}', which nothing in this scene computes", src, who, f));
  }
}

}  // namespace

template <int D>
Simulation<D>::Simulation(const Scene& scene, const Registry& registry)
    : scene_(scene),
      kernel_{scene.numerics.kernel, scene.numerics.re_over_spacing * scene.spacing},
      grid_(to_vec<D>(scene.domain_min), to_vec<D>(scene.domain_max), kernel_.re),
      flow_grid_(grid_) {
  if (scene.dimension != D) throw std::logic_error("Simulation<D> built for a scene of another dimension");
  const std::string src = scene.source.string();
  // Scene constants: n0 and lambda from the initial lattice (docs/paper_notes.md, "Lattice constants").
  context_ = make_scene_context<D>(scene);

  build_models(registry);
  check_boundary_conflicts<D>(scene_, context_, boundaries_);  // rules across two boundaries
  generation_ = generate_particles<D>(scene_, context_, boundaries_, particles_);
  if (generation_.phase_particles == 0)
    throw InputError(fmt::format("{}: bodies: no particle lies inside the bodies (spacing {} m)", src, scene.spacing));
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    const Vec<D>& x = particles_.position()[i];
    if (particles_.is_wall(i)) continue;
    for (int a = 0; a < D; ++a)
      if (x[a] < context_.domain_min[a] || x[a] > context_.domain_max[a])
        throw InputError(fmt::format("{}: bodies: particle at {} lies outside the domain", src,
                                     fmt::join(std::vector<Real>(x.data(), x.data() + D), ", ")));
  }
  resolve_fields();
  build_grid();
  resolve_front_reference<D>(scene_, particles_, context_);  // output.front's l0, h0, ... (measure/)
  if constexpr (D == 3) resolve_spread_reference(scene_, particles_, context_);  // output.spread's centre, r0, ...
  derive_sound_speed();
  choose_viscous_integration();
  if (implicit_ && scene_.numerics.implicit.initial_guess == InitialGuess::extrapolated)
    predictor_acceleration_ = particles_.add(fields::predictor_acceleration<D>);  // zero: u^t at the first step
  keep_pairs_ = scene_.numerics.keep_pairs && scene_.numerics.pressure_gradient == PressureGradient::paper;
  rebuild_index_lists();
  setup_models();

  scene_.resolved["numerics"]["viscous_integration_used"] = implicit_ ? "implicit" : "explicit";
  scene_.resolved["numerics"]["cells_per_re_used"] = scene_.numerics.cells_per_re;
  scene_.resolved["numerics"]["eos"]["sound_speed"] = eos_.sound_speed;
  scene_.resolved["numerics"]["n0"] = context_.n0;
  scene_.resolved["numerics"]["lambda"] = context_.lambda;
  scene_.resolved["numerics"]["re"] = kernel_.re;
  if (!scene.output.interval) scene_.resolved["output"]["interval"] = scene.time.t_end / 100;

  // Initial state: sorted, n and p from the lattice, ghosts from the flow, viscosity.
  reorder();
  mps::number_density<D>(grid_, particles_.position(), kernel_, particles_.number_density(), phase_mask_);
  for (std::size_t i = 0; i < particles_.size(); ++i)
    if (phase_mask_[i])
      particles_.pressure()[i] = eos_.pressure(particles_.density()[i], particles_.number_density()[i]);
  update_ghosts(0);
  compute_viscosity();
}

template <int D>
Simulation<D>::~Simulation() = default;

// The rheology of each phase, the effective pressure, the boundaries (and the periodic axes they
// make), and the step hooks: those the boundaries ask for, once each, then the scene's, in order.
template <int D>
void Simulation<D>::build_models(const Registry& registry) {
  const std::string src = scene_.source.string();
  for (const auto& ph : scene_.phases) {
    const ModelEntry& e = registry.find(ModelKind::rheology, ph.rheology.model);
    rheology_.push_back(
        with_scene_source(src, [&] { return e.create<ModelKind::rheology, D>(ph.rheology.parameters, context_); }));
    note_plugin(plugins_used_, e.plugin);
  }
  if (const auto& ep = scene_.effective_pressure) {
    const ModelEntry& e = registry.find(ModelKind::effective_pressure, ep->model);
    effective_pressure_ =
        with_scene_source(src, [&] { return e.create<ModelKind::effective_pressure, D>(ep->parameters, context_); });
    note_plugin(plugins_used_, e.plugin);
  }
  const Vec<D> extent = context_.domain_max - context_.domain_min;
  for (std::size_t b = 0; b < scene_.boundaries.size(); ++b) {
    const ModelChoice& choice = scene_.boundaries[b];
    const ModelEntry& e = registry.find(ModelKind::boundary, choice.model);
    boundaries_.push_back(
        with_scene_source(src, [&] { return e.create<ModelKind::boundary, D>(choice.parameters, context_); }));
    note_plugin(plugins_used_, e.plugin);
    if (auto axis = boundaries_.back()->periodic_axis()) {
      const Real cells = extent[*axis] / scene_.spacing;
      if (std::abs(cells - std::round(cells)) > 1e-6)
        throw InputError(
            fmt::format("{}: boundaries[{}]: a periodic axis needs a domain length that is a whole "
                        "number of particle spacings; found {} spacings",
                        src, b, cells));
      context_.periodic[static_cast<std::size_t>(*axis)] = true;
    }
    if (boundaries_.back()->moves()) moving_.push_back(b);
    if (boundaries_.back()->constrains()) constraining_.push_back(b);
  }
  auto add_hook = [&](const ModelEntry& e, const ParameterValues& params, std::string path) {
    hooks_.push_back(with_scene_source(src, [&] { return e.create<ModelKind::step_hook, D>(params, context_); }));
    hook_names_.push_back(e.name);
    hook_paths_.push_back(std::move(path));
    note_plugin(plugins_used_, e.plugin);
  };
  for (std::size_t b = 0; b < boundaries_.size(); ++b)
    for (const std::string& name : boundaries_[b]->step_hooks()) {
      if (contains(hook_names_, name)) continue;
      const std::string path = fmt::format("boundaries[{}]", b);
      const ModelEntry& e = registry.find(ModelKind::step_hook, name, fmt::format("{}: {}", src, path));
      add_hook(e, e.parameters.validate(Json::object(), path, src, D), path);
    }
  // A hook runs once a step: listed twice it would act twice (artificial viscosity doubled) or
  // write its diagnostics column twice; one a boundary already asked for is not listed again.
  for (std::size_t k = 0; k < scene_.hooks.size(); ++k) {
    const ModelChoice& choice = scene_.hooks[k];
    const ModelEntry& e = registry.find(ModelKind::step_hook, choice.model);
    for (std::size_t j = 0; j < hook_names_.size(); ++j)
      if (hook_names_[j] == e.name)
        throw InputError(fmt::format(
            "{}: hooks[{}].model: step hook \"{}\" is already in this run ({}{}); a hook runs once a step, so "
            "name it once{}",
            src, k, e.name, hook_paths_[j], hook_paths_[j].starts_with("boundaries") ? " asks for it" : "",
            hook_paths_[j].starts_with("boundaries") ? " (its parameters are the boundary's)" : ""));
    add_hook(e, choice.parameters, fmt::format("hooks[{}]", k));
  }
  for (std::size_t k = 0; k < hooks_.size(); ++k)
    for (const HookPoint point : hooks_[k]->points()) hooks_at_[static_cast<std::size_t>(point)].push_back(k);
  timers_.set_hooks(hook_names_);
}

// Who reads and writes which field: the declarations (FieldUse) of the scene's models and hooks.
template <int D>
FieldDemand Simulation<D>::field_demand() const {
  FieldDemand d;
  auto declare = [&](const FieldUse& use, const std::string& who) {
    for (const auto& f : use.reads) d.reader.emplace(f, who);
    for (const auto& f : use.writes) d.written.insert(f);
  };
  for (std::size_t k = 0; k < rheology_.size(); ++k) {
    const FieldUse use = rheology_[k]->fields();
    declare({use.reads, {}}, fmt::format("phases[{}].rheology", k));  // its writes are asked for, below
    d.rheology_yield_stress = d.rheology_yield_stress || contains(use.writes, fields::yield_stress.name);
    d.rheology_yielded = d.rheology_yielded || contains(use.writes, fields::yielded.name);
  }
  if (effective_pressure_) {
    declare(effective_pressure_->fields(), "effective_pressure");
    d.written.insert(std::string(fields::effective_pressure.name));
  }
  for (std::size_t b = 0; b < boundaries_.size(); ++b)
    declare(boundaries_[b]->fields(), fmt::format("boundaries[{}]", b));
  for (std::size_t k = 0; k < hooks_.size(); ++k)
    declare(hooks_[k]->fields(), fmt::format("{} (step hook {})", hook_paths_[k], hook_names_[k]));
  return d;
}

// The core allocates a field only when somebody names it, runs its own passes (strain rate,
// volume fraction) only for the fields somebody reads, and refuses a field that is read but that
// nothing in the scene computes.
template <int D>
void Simulation<D>::resolve_fields() {
  const std::string src = scene_.source.string();
  const FieldDemand demand = field_demand();
  const OutputRequest out{scene_.output.fields};
  check_output_fields(out, demand, effective_pressure_ != nullptr, src);
  check_reads(demand, effective_pressure_ != nullptr, particles_.fields(), src);

  const bool need_strain = demand.reads(fields::strain_rate.name) || out.named(fields::strain_rate.name);
  const bool need_phi = demand.reads(fields::volume_fraction.name) || out.named(fields::volume_fraction.name);
  const bool need_yield_stress =
      demand.rheology_yield_stress && (out.wants(fields::yield_stress.name) || demand.reads(fields::yield_stress.name));
  const bool need_yielded =
      demand.rheology_yielded && (out.wants(fields::yielded.name) || demand.reads(fields::yielded.name));
  if constexpr (!granular_passes) {
    if (need_strain || need_phi || effective_pressure_)
      throw InputError(
          fmt::format("{}: this build of wcmps has the granular passes compiled out "
                      "(WCMPS_GRANULAR_PASSES=OFF): the scene needs the strain rate, volume fraction or "
                      "effective pressure",
                      src));
  }

  // Allocate exactly those.
  viscosity_ = particles_.add(fields::viscosity);
  if (need_strain) strain_rate_ = particles_.add(fields::strain_rate);
  if (effective_pressure_) effective_pressure_field_ = particles_.add(fields::effective_pressure);
  if (need_yield_stress) yield_stress_ = particles_.add(fields::yield_stress);
  if (need_phi) volume_fraction_ = particles_.add(fields::volume_fraction);
  if (need_yielded) yielded_ = particles_.add(fields::yielded);
  if (demand.writes(fields::wall_coupling_scale.name)) {
    wall_scale_ = particles_.add(fields::wall_coupling_scale);
    wall_scaled_ = particles_.add(fields::wall_coupling_scaled);
  }
  wall_normal_ = particles_.handle(fields::wall_normal<D>);

  // What is written, in the order of output_field_names().
  if (out.wants(fields::viscosity.name)) output_fields_.emplace_back(fields::viscosity.name);
  if (strain_rate_ && out.wants(fields::strain_rate.name)) output_fields_.emplace_back(fields::strain_rate.name);
  if (effective_pressure_field_ && out.wants(fields::effective_pressure.name))
    output_fields_.emplace_back(fields::effective_pressure.name);
  if (yield_stress_ && out.wants(fields::yield_stress.name)) output_fields_.emplace_back(fields::yield_stress.name);
  if (volume_fraction_ && out.wants(fields::volume_fraction.name))
    output_fields_.emplace_back(fields::volume_fraction.name);
  if (wall_scale_ && out.named(fields::wall_coupling_scale.name))
    output_fields_.emplace_back(fields::wall_coupling_scale.name);
}

// The grid covers the domain and the ghost layers outside it (non-periodic axes).
template <int D>
void Simulation<D>::build_grid() {
  Vec<D> lo = context_.domain_min, hi = context_.domain_max;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (!particles_.is_wall(i)) continue;
    for (int a = 0; a < D; ++a) {
      if (context_.periodic[static_cast<std::size_t>(a)]) continue;
      lo[a] = std::min(lo[a], particles_.position()[i][a] - scene_.spacing);
      hi[a] = std::max(hi[a], particles_.position()[i][a] + scene_.spacing);
    }
  }
  typename mps::CellGrid<D>::Periodicity periodic{};
  for (int a = 0; a < D; ++a) periodic[static_cast<std::size_t>(a)] = context_.periodic[static_cast<std::size_t>(a)];
  grid_ = mps::CellGrid<D>(lo, hi, kernel_.re, periodic, scene_.numerics.cells_per_re);
  flow_grid_ = grid_;
}

// Equation of state; c0 derived when unset (docs/paper_notes.md, "Sound speed": c0 = 10 sqrt(2 g H),
// H the height of the bodies; scene validation has checked that gravity is not zero then).
template <int D>
void Simulation<D>::derive_sound_speed() {
  eos_.gamma = scene_.numerics.eos.gamma;
  eos_.n0 = context_.n0;
  eos_.clamp_negative = scene_.numerics.eos.clamp_negative_pressure;
  if (scene_.numerics.eos.sound_speed) {
    eos_.sound_speed = *scene_.numerics.eos.sound_speed;
    return;
  }
  const Real g = context_.gravity.norm();
  const Vec<D> down = context_.gravity / g;
  Real lo = std::numeric_limits<Real>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < particles_.size(); ++i) {
    if (particles_.is_wall(i)) continue;
    const Real h = -particles_.position()[i].dot(down);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  const Real H = std::max(hi - lo + scene_.spacing, scene_.spacing);
  eos_.sound_speed = 10.0 * std::sqrt(2.0 * g * H);
}

// Explicit or implicit viscosity: automatic is implicit where the viscous limit would bind, i.e.
// where the largest viscosity a model can give makes rho dl^2 / (2 D eta) < dl / c0.
template <int D>
void Simulation<D>::choose_viscous_integration() {
  const Real dl = scene_.spacing;
  switch (scene_.numerics.viscous_integration) {
    case ViscousIntegration::implicit_step: implicit_ = true; break;
    case ViscousIntegration::explicit_step: implicit_ = false; break;
    case ViscousIntegration::automatic: {
      Real min_ratio = std::numeric_limits<Real>::infinity();
      for (std::size_t k = 0; k < rheology_.size(); ++k)
        min_ratio = std::min(min_ratio, scene_.phases[k].density / rheology_[k]->viscosity_bound());
      const Real viscous = min_ratio * dl * dl / (2.0 * D), acoustic = dl / eos_.sound_speed;
      implicit_ = viscous < acoustic && scene_.numerics.viscous_operator == ViscousOperator::harmonic_mean;
      break;
    }
  }
}

// Every model and hook takes its field handles (and adds fields of its own) now that the
// particles, the fields of the scene and c0 exist.
template <int D>
void Simulation<D>::setup_models() {
  const std::string src = scene_.source.string();
  const Real c0 = eos_.sound_speed;
  if (effective_pressure_) {
    ModelSetup<D> s(context_, c0, particles_, "effective_pressure");
    with_scene_source(src, [&] {
      effective_pressure_->setup(s);
      return 0;
    });
  }
  for (std::size_t b = 0; b < boundaries_.size(); ++b) {
    ModelSetup<D> s(context_, c0, particles_, fmt::format("boundaries[{}]", b), ghost_members_[b]);
    with_scene_source(src, [&] {
      boundaries_[b]->setup(s);
      return 0;
    });
  }
  for (std::size_t k = 0; k < hooks_.size(); ++k) {
    ModelSetup<D> s(context_, c0, particles_, hook_paths_[k]);
    with_scene_source(src, [&] {
      hooks_[k]->setup(s);
      return 0;
    });
  }
}

// The members defined here, for both dimensions (the class itself is instantiated in simulation.cpp).
#define WCMPS_INSTANTIATE_SETUP(D)                                   \
  template Simulation<D>::Simulation(const Scene&, const Registry&); \
  template Simulation<D>::~Simulation();                             \
  template void Simulation<D>::build_models(const Registry&);        \
  template FieldDemand Simulation<D>::field_demand() const;          \
  template void Simulation<D>::resolve_fields();                     \
  template void Simulation<D>::build_grid();                         \
  template void Simulation<D>::derive_sound_speed();                 \
  template void Simulation<D>::choose_viscous_integration();         \
  template void Simulation<D>::setup_models();
WCMPS_INSTANTIATE_SETUP(2)
WCMPS_INSTANTIATE_SETUP(3)

}  // namespace wcmps
