#pragma once
// Build options of the core (private to core/src). WCMPS_GRANULAR_PASSES=0 (CMake option
// WCMPS_GRANULAR_PASSES=OFF) compiles the granular passes of the step (strain rate, volume
// fraction, effective pressure) out of the core: a build for the benchmark that compares a
// Newtonian scene's cost with and without them (bench/optional_passes.sh); a scene that needs them
// is refused by such a build.
#ifndef WCMPS_GRANULAR_PASSES
#define WCMPS_GRANULAR_PASSES 1
#endif

namespace wcmps {
inline constexpr bool granular_passes = WCMPS_GRANULAR_PASSES != 0;
}  // namespace wcmps
