#pragma once
// The particle fields the core knows by name, each with its element type. A model declares the
// fields it reads and writes by these names (models/field_use.hpp); the core allocates a field
// only when a model, a hook or the output asks for it, and computes the ones it owns (strain
// rate, volume fraction) only then. Plugins may add fields of their own (a model's state, such as
// the gate's ghost origins); their names must not collide with these.
#include "wcmps/base/real.hpp"
#include "wcmps/particles/field_handle.hpp"

#include <cstdint>

namespace wcmps::fields {

// Core fields, always present (ParticleSet).
inline constexpr FieldName<Index> id{"id"};
inline constexpr FieldName<std::int32_t> phase{"phase"};  // phase index, or boundary index for ghosts
inline constexpr FieldName<std::uint8_t> kind{"kind"};    // ParticleKind
inline constexpr FieldName<Real> pressure{"pressure"};
inline constexpr FieldName<Real> number_density{"number_density"};
inline constexpr FieldName<Real> density{"density"};
template <int D>
inline constexpr FieldName<Vec<D>> position{"position"};
template <int D>
inline constexpr FieldName<Vec<D>> velocity{"velocity"};

/// The unit wall normal of a ghost, into the flow (zero for phase particles); present when a
/// boundary lays ghosts.
template <int D>
inline constexpr FieldName<Vec<D>> wall_normal{"wall_normal"};

/// The effective viscosity eta_i [Pa s] (Eq. ev), written by the rheology of each phase; always present.
inline constexpr FieldName<Real> viscosity{"viscosity"};
/// ||E'_i|| [1/s] (Eq. srt, docs/paper_notes.md erratum 6): computed by the core when read.
inline constexpr FieldName<Real> strain_rate{"strain_rate"};
/// phi_p,i (Eq. vf): computed by the core when read.
inline constexpr FieldName<Real> volume_fraction{"volume_fraction"};
/// p'_i [Pa] (Sec. 3.2.1): written by the scene's effective-pressure model.
inline constexpr FieldName<Real> effective_pressure{"effective_pressure"};
/// tau_y,i [Pa]: written by a rheology with a yield stress (0 for the other phases).
inline constexpr FieldName<Real> yield_stress{"yield_stress"};
/// 1 where the material has yielded (||tau|| > tau_y): written by a rheology with a yield stress.
inline constexpr FieldName<std::uint8_t> yielded{"yielded"};

/// (u*_i - u_i^t) / dt of the last implicit viscous predictor [m/s^2]: the warm start of the next
/// solve extrapolates from it (numerics.implicit.initial_guess, simulation.cpp predict_implicit);
/// present with implicit viscosity, kept in checkpoints so that a restart is exact.
template <int D>
inline constexpr FieldName<Vec<D>> predictor_acceleration{"predictor_acceleration"};

/// The scale s_i >= 0 of particle i's viscous coupling with the ghosts flagged in
/// wall_coupling_scaled (operator II, stepping/viscous_term.hpp); negative: unscaled. Written by a
/// wall law (a step hook after the viscosity), read by the core's viscous term.
inline constexpr FieldName<Real> wall_coupling_scale{"wall_coupling_scale"};
/// 1 for the ghosts whose couplings wall_coupling_scale scales (set once by the wall law).
inline constexpr FieldName<std::uint8_t> wall_coupling_scaled{"wall_coupling_scaled"};

}  // namespace wcmps::fields
