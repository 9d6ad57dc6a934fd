// The scene's names of the typed options (see options.hpp).
#include "wcmps/base/options.hpp"

namespace wcmps {

std::string_view option_name(ViscousOperator v) noexcept {
  switch (v) {
    case ViscousOperator::target_viscosity: return "target_viscosity";
    case ViscousOperator::harmonic_mean: return "harmonic_mean";
    case ViscousOperator::stress_divergence: return "stress_divergence";
  }
  return "?";
}

std::string_view option_name(ViscousIntegration v) noexcept {
  switch (v) {
    case ViscousIntegration::automatic: return "auto";
    case ViscousIntegration::explicit_step: return "explicit";
    case ViscousIntegration::implicit_step: return "implicit";
  }
  return "?";
}

std::string_view option_name(StrainRateOperator v) noexcept {
  return v == StrainRateOperator::corrected ? "corrected" : "paper";
}

std::string_view option_name(ViscousLaplacian v) noexcept {
  return v == ViscousLaplacian::corrected ? "corrected" : "paper";
}

std::string_view option_name(PressureGradient v) noexcept {
  return v == PressureGradient::corrected ? "corrected" : "paper";
}

std::string_view option_name(InitialGuess v) noexcept {
  return v == InitialGuess::extrapolated ? "extrapolated" : "last_velocity";
}

std::string_view option_name(ImplicitPreconditioner v) noexcept {
  return v == ImplicitPreconditioner::block_sgs ? "block_sgs" : "jacobi";
}

std::string_view option_name(PhaseKind v) noexcept { return v == PhaseKind::granular ? "granular" : "fluid"; }

std::string_view option_name(BodyShape v) noexcept {
  switch (v) {
    case BodyShape::box: return "box";
    case BodyShape::polygon: return "polygon";
    case BodyShape::sphere: return "sphere";
    case BodyShape::cylinder: return "cylinder";
    case BodyShape::extruded_polygon: return "extruded_polygon";
    case BodyShape::stl: return "stl";
  }
  return "box";
}

}  // namespace wcmps
