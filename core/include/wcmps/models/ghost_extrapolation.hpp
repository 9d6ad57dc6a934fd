#pragma once
// Ghost (dummy) wall particles (Sec. 3.3.3): their pressure is extrapolated from the flow
// hydrostatically, p_g = sum_j W_gj (p_j + rho_j g.(r_g - r_j)) / sum_j W_gj over the phase
// particles j near the ghost g; their velocity has zero normal component and a tangential
// component that is mirrored (no-slip) or copied (free-slip) from the flow, relative to the
// wall's own velocity. Shared by every wall-like boundary plugin.
#include "wcmps/models/boundary_model.hpp"

namespace wcmps {

enum class WallSlip { no_slip, free_slip };

/// Updates pressure and velocity of the ghosts of `ghosts` (gather-only over the ghosts);
/// `wall_velocity` is the prescribed velocity of the wall.
template <int D>
void extrapolate_ghosts(const StepContext<D>& ctx, const GhostAccess<D>& ghosts, WallSlip slip,
                        const Vec<D>& wall_velocity, bool clamp_negative_pressure) noexcept;

extern template void extrapolate_ghosts<2>(const StepContext<2>&, const GhostAccess<2>&, WallSlip, const Vec<2>&,
                                           bool) noexcept;
extern template void extrapolate_ghosts<3>(const StepContext<3>&, const GhostAccess<3>&, WallSlip, const Vec<3>&,
                                           bool) noexcept;

}  // namespace wcmps
