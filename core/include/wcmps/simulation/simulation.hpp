#pragma once
// One simulation: the scene's models and hooks, the particle set, the neighbour grid and the
// fractional step of Algorithm 1, as a short sequence of named stages (simulation.cpp). The
// set-up stage (setup.cpp) resolves the scene into models, fields and grid before the first step.
// Everything that persists between steps lives in the particle set's registered fields (plus
// time and step count), so the state can be checkpointed.
#include "wcmps/models/boundary_model.hpp"
#include "wcmps/models/effective_pressure_model.hpp"
#include "wcmps/models/rheology_model.hpp"
#include "wcmps/models/step_hook.hpp"
#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/mps/pair_list.hpp"
#include "wcmps/output/point_cloud.hpp"
#include "wcmps/particles/field_handle.hpp"
#include "wcmps/particles/particle_set.hpp"
#include "wcmps/plugin/registry.hpp"
#include "wcmps/scene/scene.hpp"
#include "wcmps/simulation/particle_generator.hpp"
#include "wcmps/simulation/step_timers.hpp"
#include "wcmps/stepping/equation_of_state.hpp"
#include "wcmps/stepping/implicit_viscosity.hpp"
#include "wcmps/stepping/time_step.hpp"
#include "wcmps/stepping/viscous_term.hpp"

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace wcmps {

/// A run-time fault found by the guards: what, which particle, where.
struct Fault {
  std::string cause;  // "NaN or Inf in velocity", "particle left the domain", ...
  Index particle_id = -1;
  std::string detail;  // position and values
};

/// Figures of one output row of diagnostics.csv.
struct Diagnostics {
  std::vector<std::size_t> count_per_phase;
  Real kinetic_energy = 0;            // sum 1/2 m |u|^2 [J] (per metre of depth in 2-D)
  Real potential_energy = 0;          // -sum m g.x [J]
  Real max_speed = 0;                 // [m/s]
  Real max_density_error = 0;         // max |n/n0 - 1| over phase particles
  Index wall_crossings = 0;           // particles pushed back out of a wall so far
  Real max_wall_push = 0;             // the farthest a wall put a particle back so far, in spacings
  std::vector<HookDiagnostic> hooks;  // the hooks' own figures, in the order of the hooks
};

/// Who reads and writes which particle field in a scene, from the FieldUse of its models and
/// hooks (the set-up stage allocates the fields from it).
struct FieldDemand {
  std::map<std::string, std::string> reader;  // field -> the first model that reads it
  std::set<std::string> written;              // fields some model or hook writes
  bool rheology_yield_stress = false;         // some phase's rheology can write the yield stress
  bool rheology_yielded = false;              // ... and the yielded flag
  bool reads(std::string_view f) const { return reader.count(std::string(f)) > 0; }
  bool writes(std::string_view f) const { return written.count(std::string(f)) > 0; }
};

/// A per-particle array the simulation holds, for tests and benchmarks (memory_use()).
struct ArrayUse {
  std::string name;  // a particle field's name, or "scratch: <what>"
  std::size_t bytes = 0;
};

template <int D>
class Simulation {
 public:
  /// The set-up stage (setup.cpp): builds the models and hooks, the particles, the fields the
  /// scene needs and the neighbour grid. InputError on an inconsistent scene, before anything runs.
  Simulation(const Scene& scene, const Registry& registry);
  ~Simulation();

  /// Advances one time step of Algorithm 1 with dt = min(limit, dt_cap).
  void step(Real dt_cap);
  /// The admissible time step now (Eq. CFL), from the current velocities and viscosities.
  TimeStepLimit time_step_limit() const;
  /// The first run-time fault in the current state, if any (NaN/Inf, left the domain, pressure bound).
  std::optional<Fault> check_guards() const;
  Diagnostics diagnostics() const;
  /// The particles as the writers see them: core fields plus the requested model fields.
  output::PointCloud point_cloud() const;

  const Scene& scene() const { return scene_; }
  const SceneContext<D>& context() const { return context_; }
  ParticleSet<D>& particles() { return particles_; }
  const ParticleSet<D>& particles() const { return particles_; }
  const mps::Kernel& kernel() const { return kernel_; }
  const mps::CellGrid<D>& grid() const { return grid_; }
  Real time() const { return time_; }
  Index steps() const { return steps_; }
  Real sound_speed() const { return eos_.sound_speed; }
  const TimeStepLimit& last_time_step() const { return last_dt_; }
  /// The largest Mach number |u| / c0 of a phase particle over the run, and in the last step.
  Real max_mach() const { return max_mach_; }
  Real last_step_mach() const { return last_mach_; }
  /// The density error of the weakly compressible scheme: the largest compression n*/n0 - 1 of a
  /// phase particle (Eq. EOS; an under-dense particle is at a free surface, not in error), over the
  /// run and in the last step.
  Real max_compression() const { return max_compression_; }
  Real last_step_compression() const { return last_compression_; }
  const GenerationReport& generation() const { return generation_; }
  /// Plugins whose models this scene uses.
  std::vector<PluginInfo> plugins_used() const { return plugins_used_; }
  /// The scene's step hooks in the order they run (a boundary's first, then the scene's own), by name.
  const std::vector<std::string>& hook_names() const { return hook_names_; }
  /// Time spent per stage of the step, and per hook, so far.
  const StepTimers& timers() const { return timers_; }
  StepTimers& timers() { return timers_; }
  /// Particles pushed back out of a wall in the last step.
  Index last_step_crossings() const { return last_step_crossings_; }
  /// The farthest a boundary has put a phase particle back out of its wall over the run [m]: a grain
  /// resting on a wall's face is put back by a small fraction of a spacing, one through it by more.
  Real max_wall_push() const { return max_wall_push_; }
  /// Whether the viscous part of the predictor is implicit (numerics.viscous_integration).
  bool implicit_viscosity() const { return implicit_; }
  /// The last implicit solve (iterations, residual, converged); empty report when explicit.
  const ImplicitSolveReport& last_solve() const { return last_solve_; }
  /// CG iterations and solves since the last call, and the largest residual: for diagnostics.csv.
  struct SolverStats {
    Index iterations = 0;
    Index solves = 0;
    Real max_residual = 0;
  };
  SolverStats take_solver_stats();
  /// Names of the particle fields written to the output.
  const std::vector<std::string>& output_fields() const { return output_fields_; }
  /// Every per-particle array held now: the particle fields and the step's scratch.
  std::vector<ArrayUse> memory_use() const;

  /// What a checkpoint keeps besides the particle fields (checkpoint_state.cpp): time, step, the
  /// last time step and its limiter, the run's maxima and counters, the solver's figures since the
  /// last output, and each hook's own state.
  Json checkpoint_state() const;
  /// Takes back checkpoint_state() once the caller has restored the particle fields, and rebuilds
  /// what derives from them (index lists, grid). InputError (naming `source`) on a mismatch.
  void restore_checkpoint_state(const Json& state, const std::string& source);

 private:
  // Set-up (setup.cpp).
  void build_models(const Registry& registry);
  FieldDemand field_demand() const;
  void resolve_fields();
  void build_grid();
  void derive_sound_speed();
  void choose_viscous_integration();
  void setup_models();

  // The stages of one step, in the order step() runs them (simulation.cpp).
  void move_boundaries();
  void find_neighbours();
  void update_ghosts(Real time);
  void compute_viscosity();
  void evaluate_rheology();
  void compute_forces();
  Real choose_time_step(Real dt_cap);
  void predict(Real dt);
  void predict_implicit(Real dt);
  void update_pressure();
  void correct(Real dt);
  void compute_pressure_gradient();  // numerics.pressure_gradient's operator into pressure_gradient_
  void move_particles(Real dt);
  void run_hooks(HookPoint point, Real time, Real dt);
  void run_motion_hooks(Real time, Real dt);
  void constrain_particles(std::optional<Real> dt);  // with dt: advance r first

  void reorder();
  void rebuild_index_lists();
  StepContext<D> step_context(Real time, Real dt) const;
  GhostAccess<D> ghost_access(std::size_t boundary);
  ViscousInput<D> viscous_input();

  Scene scene_;
  SceneContext<D> context_;
  mps::Kernel kernel_;
  TaitEos eos_;
  std::vector<std::unique_ptr<RheologyModel>> rheology_;           // one per phase
  std::unique_ptr<EffectivePressureModel<D>> effective_pressure_;  // may be null
  std::vector<std::unique_ptr<BoundaryModel<D>>> boundaries_;
  std::vector<std::unique_ptr<StepHook<D>>> hooks_;  // in the order they run
  std::vector<std::string> hook_names_;
  std::vector<std::string> hook_paths_;                              // where each hook comes from in the scene
  std::array<std::vector<std::size_t>, hook_point_count> hooks_at_;  // per point, indices into hooks_
  std::vector<PluginInfo> plugins_used_;
  ParticleSet<D> particles_;
  mps::CellGrid<D> grid_;
  GenerationReport generation_;

  // The fields this scene computes (invalid handles for the ones it does not).
  FieldHandle<Real> viscosity_, strain_rate_, volume_fraction_, effective_pressure_field_, yield_stress_;
  FieldHandle<std::uint8_t> yielded_;
  FieldHandle<const Vec<D>> wall_normal_;
  FieldHandle<const Real> wall_scale_;
  FieldHandle<const std::uint8_t> wall_scaled_;
  std::vector<std::string> output_fields_;

  // Index lists rebuilt after every reordering.
  std::vector<std::vector<Index>> phase_members_;   // per phase
  std::vector<Index> flow_members_;                 // every phase particle, ascending
  std::vector<std::vector<Index>> ghost_members_;   // per boundary
  std::vector<std::uint8_t> phase_mask_;            // 1 for phase particles
  mps::CellGrid<D> flow_grid_;                      // grid_'s cells with the phase particles alone (update_ghosts)
  std::vector<std::uint8_t> phase_cells_;           // 1 for the grid's cells holding a phase particle (update_ghosts)
  std::vector<std::uint8_t> cells_near_flow_;       // ... or next to one (3^D cells), for the ghosts' update
  std::vector<std::uint8_t> dilate_scratch_;        // CellGrid::dilate's one-axis-at-a-time pass
  std::vector<std::uint8_t> wall_mask_;             // 1 for ghosts
  std::vector<std::uint8_t> granular_mask_;         // 1 for particles of a granular phase (volume fraction only)
  std::vector<std::size_t> moving_, constraining_;  // the boundaries that move, that constrain

  // Scratch of one step (recomputed every step, never permuted; sized only where used).
  std::vector<Mat<D>> strain_tensor_, stress_;
  std::vector<Mat<D>> laplacian_correction_;  // A_i of mps::laplacian_correction (empty: the paper's Eq. SS2)
  std::vector<Vec<D>> viscous_force_, pressure_gradient_, old_position_;
  std::vector<Real> block_in_, block_p_, block_eta_, block_tau_;
  std::vector<std::uint8_t> block_yielded_;
  mutable std::vector<std::int32_t> output_phase_;  // phase index as written (walls after the phases)

  Real time_ = 0;
  Index steps_ = 0;
  TimeStepLimit last_dt_;
  Real max_mach_ = 0, last_mach_ = 0;
  Real max_compression_ = 0, last_compression_ = 0;
  Index wall_crossings_ = 0;
  Index last_step_crossings_ = 0;
  Real max_wall_push_ = 0;
  StepTimers timers_;
  bool implicit_ = false;
  WallCouplingScale wall_coupling_;  // valid when a wall law writes the scale
  ImplicitViscousOperator<D> implicit_operator_;
  bool keep_pairs_ = false;         // numerics.keep_pairs with the paper's pressure gradient
  mps::PairList<D> pairs_at_star_;  // the number density's pairs at r*, for the correction's pressure gradient
  ImplicitSolveReport last_solve_;
  SolverStats solver_stats_;
  std::vector<Vec<D>> implicit_rhs_;
  FieldHandle<Vec<D>> predictor_acceleration_;  // the warm start's (u* - u^t)/dt (initial_guess: extrapolated)
};

extern template class Simulation<2>;
extern template class Simulation<3>;

}  // namespace wcmps
