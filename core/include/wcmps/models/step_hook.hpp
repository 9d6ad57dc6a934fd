#pragma once
// Step hooks: optional physics that runs at named points of the step (LAMMPS calls these "fixes").
// A hook says at which points it runs and which fields it reads and writes; the core calls it only
// there, knows no hook by name, and runs a scene's hooks in the order the scene lists them (the
// hooks a boundary asks for first). Artificial viscosity, the DPC collision term, particle
// shifting and the wall plugin's Coulomb friction are hooks; so is any user plugin of this kind.
#include "wcmps/models/field_use.hpp"
#include "wcmps/models/model_context.hpp"
#include "wcmps/models/model_setup.hpp"
#include "wcmps/plugin/parameters.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace wcmps {

/// The points of a step (Algorithm 1) where hooks run.
enum class HookPoint : std::uint8_t {
  after_viscosity,   // eta (and p', ||E'||) of the step are known; before the viscous force
  on_forces,         // the force of the predictor (div tau per unit volume) is known; before the predictor
  after_pressure,    // p^{t+dt} from the number density at r*; before the ghosts take it and the correction
  after_correction,  // u^{t+dt} = u* - alpha dt grad p^{t+dt} / rho; before r^{t+dt} = r^t + dt u^{t+dt}
  after_motion,      // r^{t+dt} moved, kept out of the walls and wrapped, the grid rebuilt at it; the
                     // walls and the wrap apply again after the hooks
};
inline constexpr std::size_t hook_point_count = 5;
/// "after_viscosity", "on_forces", "after_pressure", "after_correction", "after_motion".
std::string_view hook_point_name(HookPoint point) noexcept;

/// What a hook may change at its point (spans over every particle; a hook writes the entries of
/// phase particles only, each particle i only its own):
/// - on_forces: `force`, the force per unit volume of the predictor (zero before the viscous
///   term where the viscosity is implicit);
/// - after_pressure: `pressure`;
/// - after_correction: `velocity`, u^{t+dt};
/// - after_motion: `position`, r^{t+dt} (e.g. a particle shift), and `velocity`.
/// The other spans may be read at any point.
template <int D>
struct HookState {
  std::span<Vec<D>> velocity;
  std::span<Vec<D>> force;
  std::span<Real> pressure;
  std::span<Vec<D>> position;
};

/// A named figure a hook reports in each row of diagnostics.csv.
struct HookDiagnostic {
  std::string name;
  std::variant<Real, Index> value;
};

template <int D>
class StepHook {
 public:
  virtual ~StepHook();
  /// The points the hook runs at.
  virtual std::vector<HookPoint> points() const = 0;
  /// The fields it reads and writes (models/field_use.hpp).
  virtual FieldUse fields() const { return {}; }
  /// Once the particles exist: handles, fields of its own, settings that depend on c0.
  virtual void setup(ModelSetup<D>& setup) { (void)setup; }
  /// Runs the hook at one of its points. Gather-only and noexcept: a run-time fault is written
  /// into the fields (NaN) for the guards to report, never thrown.
  virtual void run(HookPoint point, const StepContext<D>& ctx, const HookState<D>& state) noexcept = 0;
  /// The kinematic viscosity nu [m^2/s] the hook adds explicitly, if any: the time step then keeps
  /// within the viscous limit dt <= C_r dl^2 / (2 D nu) (Eq. CFL).
  virtual Real explicit_kinematic_viscosity() const noexcept { return 0; }
  /// Figures for diagnostics.csv (the same names in every call), e.g. counts since the start.
  virtual std::vector<HookDiagnostic> diagnostics() const { return {}; }
  /// The hook's own state between steps (a counter since the start, the last step's figure), for a
  /// checkpoint; its particle fields are checkpointed with the particles. null: it keeps none.
  virtual Json checkpoint_state() const { return nullptr; }
  /// Takes back checkpoint_state() on a restart (before the first step); InputError if it cannot.
  virtual void restore_checkpoint_state(const Json& state) { (void)state; }
};

extern template class StepHook<2>;
extern template class StepHook<3>;

}  // namespace wcmps
