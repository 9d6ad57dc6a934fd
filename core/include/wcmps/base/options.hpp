#pragma once
// The typed options of a scene: every choice the scene makes by name is turned into one of these
// enums once, when the scene is validated (scene.cpp), so the set-up and the step compare enums,
// never strings.
#include <string_view>

namespace wcmps {

/// The divergence of the shear stress (Sec. 3.3.2): I target_viscosity (Eq. SS1), II harmonic_mean
/// (Eq. SS2), III stress_divergence (Eq. SS3).
enum class ViscousOperator { target_viscosity, harmonic_mean, stress_divergence };

/// The strain-rate operator: the paper's Eq. (srt), normalised by n0, or the corrected one that
/// normalises by the particle's own moment matrix and is exact for any linear velocity field on
/// any neighbourhood (docs/validation.md, "Beyond the paper's parameters").
enum class StrainRateOperator { paper, corrected };

/// The pair weighting of operator II (Eq. SS2): the paper's W_ij normalised by lambda n0, or the
/// corrected one, W_ij (e_ij . A e_ij) with each particle's tensor A (mps::laplacian_correction),
/// exact for quadratic fields on a sheared lattice (docs/validation.md, "Beyond the paper's parameters").
enum class ViscousLaplacian { paper, corrected };

/// The pressure gradient: the paper's Eq. (p_grad) with p_hat, or the corrected one
/// (mps::corrected_pressure_gradient), exact for a linear pressure field on a sheared lattice
/// (docs/validation.md, "Beyond the paper's parameters").
enum class PressureGradient { paper, corrected };

/// The viscous part of the predictor: explicit (the paper's forward step), implicit (backward
/// Euler with operator II), or automatic: implicit where the explicit viscous limit would bind.
enum class ViscousIntegration { automatic, explicit_step, implicit_step };

/// Where the implicit viscous solve starts: u^t, or extrapolated, u^t + dt (u* - u^t)/dt of the
/// last step (simulation.cpp predict_implicit).
enum class InitialGuess { last_velocity, extrapolated };

/// The preconditioner of the implicit solve's conjugate gradients: the diagonal (Jacobi), or
/// symmetric Gauss-Seidel within fixed blocks of rows applied by Eisenstat's trick
/// (implicit_block_sgs.cpp).
enum class ImplicitPreconditioner { jacobi, block_sgs };

/// A phase is a fluid (Omega^f) or a granular material (Omega^g), Sec. 3.2.
enum class PhaseKind { fluid, granular };

/// The shape of a body of particles.
enum class BodyShape { box, polygon, sphere, cylinder, extruded_polygon, stl };

/// The scene's name of each option (what the validation reads back).
std::string_view option_name(ViscousOperator v) noexcept;
std::string_view option_name(ViscousIntegration v) noexcept;
std::string_view option_name(StrainRateOperator v) noexcept;
std::string_view option_name(ViscousLaplacian v) noexcept;
std::string_view option_name(PressureGradient v) noexcept;
std::string_view option_name(InitialGuess v) noexcept;
std::string_view option_name(ImplicitPreconditioner v) noexcept;
std::string_view option_name(PhaseKind v) noexcept;
std::string_view option_name(BodyShape v) noexcept;

}  // namespace wcmps
