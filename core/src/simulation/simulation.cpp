// One time step of Algorithm 1 (the paper's fractional step), stage by stage. step() is the
// algorithm; each stage below is one of its lines (docs/architecture.md, "One time step").
#include "wcmps/simulation/simulation.hpp"

#include "build_options.hpp"
#include "wcmps/mps/operators.hpp"
#include "wcmps/stepping/fused_forces.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace wcmps {

namespace {
constexpr std::size_t rheology_block = 1024;   // particles per rheology call
constexpr std::size_t constrain_block = 1024;  // particles per boundary constrain call
}  // namespace

template <int D>
void Simulation<D>::step(Real dt_cap) {
  move_boundaries();     // prescribed motion of moving walls, at t
  find_neighbours();     // the cell grid at r^t
  update_ghosts(time_);  // ghost pressure and velocity from the flow
  compute_viscosity();   // ||E'||, phi_p, p', tau_y, eta (Eq. srt, vf, ep, ev)
  run_hooks(HookPoint::after_viscosity, time_, last_dt_.dt);
  compute_forces();  // div tau (Eq. SS1-3) and grad p^t (Eq. p_grad)
  run_hooks(HookPoint::on_forces, time_, last_dt_.dt);
  const Real dt = choose_time_step(dt_cap);  // Eq. (CFL)
  predict(dt);                               // u*, r* (Eq. u*)
  update_pressure();                         // n* at r*, p^{t+dt} (Eq. n, EOS)
  run_hooks(HookPoint::after_pressure, time_ + dt, dt);
  update_ghosts(time_ + dt);  // ghosts from the new pressure
  correct(dt);                // u^{t+dt} = u* - alpha dt/rho grad p^{t+dt} (Eq. u')
  run_hooks(HookPoint::after_correction, time_ + dt, dt);
  move_particles(dt);                // r^{t+dt} = r^t + dt u^{t+dt}, walls, periodic wrap
  run_motion_hooks(time_ + dt, dt);  // e.g. a particle shift; walls and wrap again
  time_ += dt;
  ++steps_;
}

template <int D>
void Simulation<D>::move_boundaries() {
  if (moving_.empty()) return;
  ScopedStageTimer timer(timers_, Stage::boundaries);
  const StepContext<D> ctx = step_context(time_, last_dt_.dt);
  for (const std::size_t b : moving_) boundaries_[b]->move(ctx, ghost_access(b));
}

template <int D>
void Simulation<D>::find_neighbours() {
  ScopedStageTimer timer(timers_, Stage::neighbours);
  if (steps_ % scene_.numerics.sort_interval == 0)
    reorder();
  else
    grid_.build(particles_.position());
}

template <int D>
void Simulation<D>::update_ghosts(Real time) {
  ScopedStageTimer timer(timers_, Stage::ghosts);
  // The phase particles alone in grid_'s cells, at the positions grid_ was built on: a ghost's
  // walk then skips the other ghosts (models/ghost_extrapolation.cpp). The cells holding one, then
  // those near them: ghosts far from the flow skip their walk on one look-up each. In 3-D most
  // ghosts are such.
  flow_grid_.build(particles_.position(), flow_members_);
  phase_cells_.resize(static_cast<std::size_t>(flow_grid_.num_cells()));
  const auto start = flow_grid_.cell_start();
  const Index cells = flow_grid_.num_cells();
#pragma omp parallel for schedule(static)
  for (Index c = 0; c < cells; ++c)
    phase_cells_[static_cast<std::size_t>(c)] =
        start[static_cast<std::size_t>(c + 1)] > start[static_cast<std::size_t>(c)] ? 1 : 0;
  flow_grid_.dilate(phase_cells_, cells_near_flow_, dilate_scratch_);
  StepContext<D> ctx = step_context(time, last_dt_.dt);
  ctx.cells_near_flow = cells_near_flow_;
  ctx.flow_grid = &flow_grid_;
  for (std::size_t b = 0; b < boundaries_.size(); ++b) boundaries_[b]->update_ghosts(ctx, ghost_access(b));
}

template <int D>
void Simulation<D>::compute_viscosity() {
  ScopedStageTimer timer(timers_, Stage::viscosity);
  const auto& x = particles_.position();
  if constexpr (granular_passes) {
    if (strain_rate_) {  // Eq. (srt, erratum 6): E_i, then ||E'_i||
      ScopedPassTimer pass(timers_, Pass::strain_rate);
      if (scene_.numerics.strain_rate == StrainRateOperator::corrected)
        mps::corrected_strain_rate<D>(grid_, x, kernel_, context_.n0, particles_.velocity(), strain_tensor_,
                                      phase_mask_);
      else
        mps::strain_rate<D>(grid_, x, kernel_, context_.n0, particles_.velocity(), strain_tensor_, phase_mask_);
      mps::strain_rate_norm<D>(strain_tensor_, strain_rate_.span(), phase_mask_);
    }
    if (volume_fraction_) {  // Eq. (vf), before the effective pressure that may read it
      ScopedPassTimer pass(timers_, Pass::volume_fraction);
      mps::volume_fraction<D>(grid_, x, kernel_, context_.n0, granular_mask_, wall_mask_, volume_fraction_.span(),
                              phase_mask_);
    }
    if (effective_pressure_) {
      ScopedPassTimer pass(timers_, Pass::effective_pressure);
      effective_pressure_->evaluate(step_context(time_, last_dt_.dt), effective_pressure_field_.span());
    }
  }
  evaluate_rheology();
}

// Eq. (ev): the rheology of each phase, per block of its particles, the inputs gathered
// contiguously, one call per block.
template <int D>
void Simulation<D>::evaluate_rheology() {
  ScopedPassTimer pass(timers_, Pass::rheology);
  const Real* strain = strain_rate_ ? strain_rate_.span().data() : nullptr;
  const Real* p_eff = effective_pressure_field_ ? effective_pressure_field_.span().data() : nullptr;
  Real* eta = viscosity_.span().data();
  Real* tau_y = yield_stress_ ? yield_stress_.span().data() : nullptr;
  std::uint8_t* yielded = yielded_ ? yielded_.span().data() : nullptr;
  for (std::size_t k = 0; k < phase_members_.size(); ++k) {
    const auto& members = phase_members_[k];
    const std::size_t n = members.size();
    block_in_.resize(n);
    block_p_.resize(n);
    block_eta_.resize(n);
    if (tau_y) block_tau_.resize(n);
    if (yielded) block_yielded_.resize(n);
    const RheologyModel& model = *rheology_[k];
    const auto blocks = static_cast<Index>((n + rheology_block - 1) / rheology_block);
#pragma omp parallel for schedule(static)
    for (Index b = 0; b < blocks; ++b) {
      const std::size_t lo = static_cast<std::size_t>(b) * rheology_block, hi = std::min(n, lo + rheology_block);
      for (std::size_t m = lo; m < hi; ++m) {
        const auto i = static_cast<std::size_t>(members[m]);
        block_in_[m] = strain ? strain[i] : 0.0;
        block_p_[m] = p_eff ? p_eff[i] : 0.0;
        if (tau_y) block_tau_[m] = 0;  // a phase without a yield stress reports 0
        if (yielded) block_yielded_[m] = 0;
      }
      const RheologyBlock blk{hi - lo,
                              block_in_.data() + lo,
                              p_eff ? block_p_.data() + lo : nullptr,
                              block_eta_.data() + lo,
                              tau_y ? block_tau_.data() + lo : nullptr,
                              yielded ? block_yielded_.data() + lo : nullptr};
      model.evaluate(blk);
      for (std::size_t m = lo; m < hi; ++m) {
        const auto i = static_cast<std::size_t>(members[m]);
        eta[i] = block_eta_[m];
        if (tau_y) tau_y[i] = block_tau_[m];
        if (yielded) yielded[i] = block_yielded_[m];
      }
    }
  }
}

template <int D>
void Simulation<D>::compute_forces() {
  ScopedStageTimer timer(timers_, Stage::forces);
  // The corrected Laplacian's A_i at r^t (numerics.viscous_laplacian: corrected), for the explicit
  // term here and the implicit predictor.
  if (!laplacian_correction_.empty())
    mps::laplacian_correction<D>(grid_, particles_.position(), kernel_, context_.n0, context_.lambda,
                                 laplacian_correction_, phase_mask_);
  // Operator II and the paper's pressure gradient: both from one neighbour walk (the same bits).
  if (!implicit_ && scene_.numerics.viscous_operator == ViscousOperator::harmonic_mean &&
      scene_.numerics.pressure_gradient == PressureGradient::paper) {
    harmonic_mean_term_and_pressure_gradient<D>(viscous_input(), particles_.pressure(), particles_.density(),
                                                viscous_force_, pressure_gradient_);
    return;
  }
  // div tau by operator I, II or III (Eq. SS1-3); zero where the viscosity is integrated implicitly.
  if (implicit_)
    std::fill(viscous_force_.begin(), viscous_force_.end(), Vec<D>::Zero());
  else
    viscous_term<D>(scene_.numerics.viscous_operator, viscous_input(), viscous_force_, stress_);
  // Eq. (p_grad, erratum 3): grad p^t / rho at r^t.
  compute_pressure_gradient();
}

template <int D>
Real Simulation<D>::choose_time_step(Real dt_cap) {
  last_dt_ = time_step_limit();
  if (dt_cap < last_dt_.dt) last_dt_ = {dt_cap, "t_end"};
  return last_dt_.dt;
}

template <int D>
void Simulation<D>::predict(Real dt) {
  if (implicit_) predict_implicit(dt);
  ScopedStageTimer timer(timers_, Stage::predictor);
  auto& x = particles_.position();
  auto& u = particles_.velocity();
  const auto& rho = particles_.density();
  const Real alpha = scene_.numerics.alpha;
  const Vec<D> g = context_.gravity;
  const auto N = static_cast<Index>(particles_.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    old_position_[ui] = x[ui];
    if (!phase_mask_[ui]) continue;
    // Eq. (u*): u* = u^t + dt/rho (f + div tau - (1 - alpha) grad p^t), f = rho g; r* = r^t + dt u*.
    if (!implicit_) u[ui] += dt * (g + viscous_force_[ui] / rho[ui] - (1 - alpha) * pressure_gradient_[ui]);
    x[ui] += dt * u[ui];
  }
}

template <int D>
void Simulation<D>::predict_implicit(Real dt) {
  // Backward Euler for the viscous part (operator II, Eq. SS2): solve
  // rho u* / dt - sum_j c_ij (u*_j - u*_i) = rho b / dt, b = u^t + dt (g + f/rho - (1 - alpha) grad p^t),
  // warm-started from u^t, or from u^t + dt a with a = (u* - u^t)/dt of the last step
  // (numerics.implicit.initial_guess); the viscosity is lagged (Picard), re-evaluated
  // picard_iterations times.
  auto& u = particles_.velocity();
  const auto& rho = particles_.density();
  const Real alpha = scene_.numerics.alpha;
  const Vec<D> g = context_.gravity;
  const auto N = static_cast<Index>(particles_.size());
  implicit_rhs_.resize(particles_.size());
  {
    ScopedStageTimer timer(timers_, Stage::predictor);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      implicit_rhs_[ui] =
          phase_mask_[ui]
              ? Vec<D>(u[ui] + dt * (g + viscous_force_[ui] / rho[ui] - (1 - alpha) * pressure_gradient_[ui]))
              : u[ui];
    }
  }
  // The extrapolated guess; a keeps u^t meanwhile, so that a = (u* - u^t)/dt after the solves.
  std::span<Vec<D>> a = predictor_acceleration_ ? predictor_acceleration_.span() : std::span<Vec<D>>{};
  if (!a.empty()) {
    ScopedStageTimer timer(timers_, Stage::predictor);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (!phase_mask_[ui]) continue;
      const Vec<D> last = a[ui];
      a[ui] = u[ui];
      u[ui] += dt * last;
    }
  }
  const ImplicitSolverSettings settings{scene_.numerics.implicit.tolerance, scene_.numerics.implicit.max_iterations,
                                        scene_.numerics.implicit.preconditioner};
  for (Index k = 0; k <= scene_.numerics.implicit.picard_iterations; ++k) {
    if (k > 0) {  // the viscosity (and what the hooks derive from it) from the predicted velocity
      compute_viscosity();
      run_hooks(HookPoint::after_viscosity, time_, dt);
    }
    ScopedStageTimer timer(timers_, Stage::predictor);
    implicit_operator_.assemble(viscous_input(), rho, dt);
    last_solve_ = implicit_operator_.solve(implicit_rhs_, u, settings);
    solver_stats_.iterations += last_solve_.iterations;
    ++solver_stats_.solves;
    solver_stats_.max_residual = std::max(solver_stats_.max_residual, last_solve_.relative_residual);
    if (!last_solve_.converged) break;
  }
  if (!a.empty()) {
    ScopedStageTimer timer(timers_, Stage::predictor);
#pragma omp parallel for schedule(static)
    for (Index i = 0; i < N; ++i) {
      const auto ui = static_cast<std::size_t>(i);
      if (phase_mask_[ui]) a[ui] = (u[ui] - a[ui]) / dt;
    }
  }
}

template <int D>
void Simulation<D>::update_pressure() {
  {
    ScopedStageTimer timer(timers_, Stage::neighbours);
    grid_.build(particles_.position());  // the grid at r*
  }
  ScopedStageTimer timer(timers_, Stage::pressure);
  auto& p = particles_.pressure();
  auto& n_star = particles_.number_density();
  const auto& rho = particles_.density();
  if (keep_pairs_)  // Eq. (n), the pairs kept for the correction
    pairs_at_star_.number_density_keeping_pairs(grid_, particles_.position(), kernel_, n_star, phase_mask_);
  else
    mps::number_density<D>(grid_, particles_.position(), kernel_, n_star, phase_mask_);  // Eq. (n)
  const auto N = static_cast<Index>(particles_.size());
  const Real n0 = context_.n0;
  Real compression = 0;
#pragma omp parallel for schedule(static) reduction(max : compression)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (!phase_mask_[ui]) continue;
    p[ui] = eos_.pressure(rho[ui], n_star[ui]);  // Eq. (EOS)
    compression = std::max(compression, n_star[ui] / n0 - 1);
  }
  last_compression_ = compression;
  max_compression_ = std::max(max_compression_, compression);
}

template <int D>
void Simulation<D>::compute_pressure_gradient() {
  // Eq. (p_grad, erratum 3), or its corrected form (numerics.pressure_gradient, docs/validation.md section 8)
  if (scene_.numerics.pressure_gradient == PressureGradient::corrected)
    mps::corrected_pressure_gradient<D>(grid_, particles_.position(), kernel_, context_.n0, particles_.pressure(),
                                        particles_.density(), pressure_gradient_, phase_mask_);
  else
    mps::pressure_gradient<D>(grid_, particles_.position(), kernel_, context_.n0, particles_.pressure(),
                              particles_.density(), pressure_gradient_, phase_mask_);
}

template <int D>
void Simulation<D>::correct(Real dt) {
  ScopedStageTimer timer(timers_, Stage::correction);
  // Eq. (p_grad) at r* with p^{t+dt} (over the number density's pairs where they are kept);
  // Eq. (u'): u^{t+dt} = u* - alpha dt grad p^{t+dt} / rho.
  if (keep_pairs_)
    pairs_at_star_.pressure_gradient(grid_, particles_.position(), context_.n0, particles_.pressure(),
                                     particles_.density(), pressure_gradient_);
  else
    compute_pressure_gradient();
  auto& u = particles_.velocity();
  const Real alpha = scene_.numerics.alpha;
  const auto N = static_cast<Index>(particles_.size());
#pragma omp parallel for schedule(static)
  for (Index i = 0; i < N; ++i) {
    const auto ui = static_cast<std::size_t>(i);
    if (phase_mask_[ui]) u[ui] -= alpha * dt * pressure_gradient_[ui];
  }
}

template <int D>
void Simulation<D>::move_particles(Real dt) {
  ScopedStageTimer timer(timers_, Stage::constraints);
  last_step_crossings_ = 0;
  constrain_particles(dt);
}

// The hooks of after_motion, on the grid at r^{t+dt}; the particles they moved are kept out of the
// walls and wrapped again.
template <int D>
void Simulation<D>::run_motion_hooks(Real time, Real dt) {
  if (hooks_at_[static_cast<std::size_t>(HookPoint::after_motion)].empty()) return;
  {
    ScopedStageTimer timer(timers_, Stage::neighbours);
    grid_.build(particles_.position());
  }
  run_hooks(HookPoint::after_motion, time, dt);
  ScopedStageTimer timer(timers_, Stage::constraints);
  constrain_particles(std::nullopt);
}

// Per block: with dt, r^{t+dt} = r^t + dt u^{t+dt} (erratum 2); then the boundaries keep the
// particles out of the walls, periodic axes wrap; wall crossings, how far they were put back and the
// Mach number counted.
template <int D>
void Simulation<D>::constrain_particles(std::optional<Real> dt) {
  auto& x = particles_.position();
  auto& u = particles_.velocity();
  const std::size_t n = particles_.size();
  const auto blocks = static_cast<Index>((n + constrain_block - 1) / constrain_block);
  Index crossings = 0;
  Real vmax2 = 0, push2 = 0;
#pragma omp parallel for schedule(static) reduction(+ : crossings) reduction(max : vmax2, push2)
  for (Index b = 0; b < blocks; ++b) {
    const std::size_t lo = static_cast<std::size_t>(b) * constrain_block, hi = std::min(n, lo + constrain_block);
    if (dt)
      for (std::size_t i = lo; i < hi; ++i)
        if (phase_mask_[i]) x[i] = old_position_[i] + *dt * u[i];  // erratum 2: r^{t+dt} = r^t + dt u^{t+dt}
    if (!constraining_.empty()) {
      std::array<Vec<D>, constrain_block> before;  // the block's positions before the walls act
      std::copy(x.begin() + static_cast<std::ptrdiff_t>(lo), x.begin() + static_cast<std::ptrdiff_t>(hi),
                before.begin());
      const ConstrainBlock<D> block{lo, hi, phase_mask_, x, u};
      Index crossed = 0;
      for (const std::size_t k : constraining_) crossed += boundaries_[k]->constrain(context_, block);
      if (crossed > 0)
        for (std::size_t i = lo; i < hi; ++i) push2 = std::max(push2, (x[i] - before[i - lo]).squaredNorm());
      crossings += crossed;
    }
    for (std::size_t i = lo; i < hi; ++i) {
      if (!phase_mask_[i]) continue;
      grid_.wrap(x[i]);
      vmax2 = std::max(vmax2, u[i].squaredNorm());
    }
  }
  wall_crossings_ += crossings;
  last_step_crossings_ += crossings;
  max_wall_push_ = std::max(max_wall_push_, std::sqrt(push2));
  last_mach_ = std::sqrt(vmax2) / eos_.sound_speed;
  max_mach_ = std::max(max_mach_, last_mach_);
}

template <int D>
void Simulation<D>::run_hooks(HookPoint point, Real time, Real dt) {
  const auto& at = hooks_at_[static_cast<std::size_t>(point)];
  if (at.empty()) return;
  const StepContext<D> ctx = step_context(time, dt);
  const HookState<D> state{particles_.velocity(), viscous_force_, particles_.pressure(), particles_.position()};
  for (const std::size_t k : at) {
    const auto start = StepTimers::Clock::now();
    hooks_[k]->run(point, ctx, state);
    timers_.add_hook(k, std::chrono::duration<Real>(StepTimers::Clock::now() - start).count());
  }
}

template <int D>
TimeStepLimit Simulation<D>::time_step_limit() const {
  const auto& u = particles_.velocity();
  const auto& rho = particles_.density();
  const auto eta = FieldHandle<const Real>(viscosity_).span();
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
  for (const auto& hook : hooks_)                                    // a hook's explicit viscosity keeps its own limit
    if (const Real nu = hook->explicit_kinematic_viscosity(); nu > 0) min_ratio = std::min(min_ratio, 1.0 / nu);
  return wcmps::time_step_limit(scene_.time.cfl, scene_.spacing, D, eos_.sound_speed, std::sqrt(max_speed2), min_ratio,
                                scene_.time.dt_max);
}

template <int D>
typename Simulation<D>::SolverStats Simulation<D>::take_solver_stats() {
  const SolverStats out = solver_stats_;
  solver_stats_ = {};
  return out;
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
void Simulation<D>::rebuild_index_lists() {
  const std::size_t n = particles_.size();
  phase_members_.assign(scene_.phases.size(), {});
  flow_members_.clear();
  ghost_members_.assign(boundaries_.size(), {});
  phase_mask_.assign(n, 0);
  wall_mask_.assign(n, 0);
  if (volume_fraction_) granular_mask_.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto owner = static_cast<std::size_t>(particles_.phase()[i]);
    if (particles_.is_wall(i)) {
      wall_mask_[i] = 1;
      ghost_members_[owner].push_back(static_cast<Index>(i));
    } else {
      phase_mask_[i] = 1;
      if (volume_fraction_) granular_mask_[i] = context_.phases[owner].granular() ? 1 : 0;
      phase_members_[owner].push_back(static_cast<Index>(i));
      flow_members_.push_back(static_cast<Index>(i));
    }
  }
  if (strain_rate_) strain_tensor_.resize(n);
  if (scene_.numerics.viscous_laplacian == ViscousLaplacian::corrected)
    laplacian_correction_.assign(n, Mat<D>::Identity());
  if (scene_.numerics.viscous_operator == ViscousOperator::stress_divergence && !implicit_) stress_.resize(n);
  viscous_force_.resize(n);
  pressure_gradient_.resize(n);
  old_position_.resize(n);
}

template <int D>
StepContext<D> Simulation<D>::step_context(Real time, Real dt) const {
  return StepContext<D>{context_, particles_, grid_, kernel_, time, dt, phase_mask_};
}

template <int D>
GhostAccess<D> Simulation<D>::ghost_access(std::size_t boundary) {
  return GhostAccess<D>{ghost_members_[boundary], particles_.position(), particles_.velocity(), particles_.pressure(),
                        wall_normal_.span()};
}

template <int D>
ViscousInput<D> Simulation<D>::viscous_input() {
  if (wall_scale_) wall_coupling_ = WallCouplingScale{wall_scale_.span(), wall_scaled_.span()};
  return ViscousInput<D>{grid_,
                         particles_.position(),
                         particles_.velocity(),
                         viscosity_.span(),
                         wall_mask_,
                         kernel_,
                         context_.n0,
                         context_.lambda,
                         wall_scale_ ? &wall_coupling_ : nullptr,
                         laplacian_correction_};
}

template class Simulation<2>;
template class Simulation<3>;

}  // namespace wcmps
