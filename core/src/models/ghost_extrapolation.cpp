// Ghost pressure and velocity from the flow (see ghost_extrapolation.hpp).
#include "wcmps/models/ghost_extrapolation.hpp"

#include "wcmps/mps/cell_grid.hpp"
#include "wcmps/mps/kernel.hpp"
#include "wcmps/particles/particle_set.hpp"

namespace wcmps {

template <int D>
void extrapolate_ghosts(const StepContext<D>& ctx, const GhostAccess<D>& ghosts, WallSlip slip,
                        const Vec<D>& wall_velocity, bool clamp_negative_pressure) noexcept {
  const ParticleSet<D>& ps = ctx.particles;
  std::span<const Vec<D>> x(ps.position());
  const auto& kind = ps.kind();
  const auto& p = ps.pressure();
  const auto& rho = ps.density();
  const auto& u = ps.velocity();
  const auto normal = ghosts.normal;
  const auto p_out = ghosts.pressure;
  const auto u_out = ghosts.velocity;
  const auto n = static_cast<Index>(ghosts.ghosts.size());
  // The phase particles' grid where the core built one: the same neighbours in the same order,
  // without the ghosts among the candidates.
  const mps::CellGrid<D>& grid = ctx.flow_grid != nullptr ? *ctx.flow_grid : ctx.grid;
#pragma omp parallel for schedule(static)
  for (Index k = 0; k < n; ++k) {
    const auto g = static_cast<std::size_t>(ghosts.ghosts[static_cast<std::size_t>(k)]);
    Real wsum = 0, psum = 0;
    Vec<D> usum = Vec<D>::Zero();
    // No phase particle in the cells around: wsum stays 0 (the same result, without the walk).
    const bool near_flow = ctx.cells_near_flow.empty() ||
                           ctx.cells_near_flow[static_cast<std::size_t>(ctx.grid.cell_of(static_cast<Index>(g)))];
    // From the ghost's position: a ghost has no cell in the flow grid (and is never its own neighbour there).
    if (near_flow)
      grid.for_each_neighbour_of_point(x, x[g], ctx.kernel.re, [&](Index j, const Vec<D>& d, Real r) {
        const auto uj = static_cast<std::size_t>(j);
        if (kind[uj] != static_cast<std::uint8_t>(ParticleKind::phase)) return;
        const Real w = ctx.kernel(r);
        wsum += w;
        // d = r_j - r_g, so r_g - r_j = -d.
        psum += w * (p[uj] - rho[uj] * ctx.scene.gravity.dot(d));
        usum += w * u[uj];
      });
    if (wsum > 0) {
      Real pg = psum / wsum;
      if (clamp_negative_pressure && pg < 0) pg = 0;
      p_out[g] = pg;
      const Vec<D> rel = usum / wsum - wall_velocity;
      const Vec<D>& nrm = normal[g];
      const Vec<D> tangential = rel - rel.dot(nrm) * nrm;
      u_out[g] = wall_velocity + (slip == WallSlip::no_slip ? Vec<D>(-tangential) : tangential);
    } else {
      p_out[g] = 0;
      u_out[g] = wall_velocity;
    }
  }
}

template void extrapolate_ghosts<2>(const StepContext<2>&, const GhostAccess<2>&, WallSlip, const Vec<2>&,
                                    bool) noexcept;
template void extrapolate_ghosts<3>(const StepContext<3>&, const GhostAccess<3>&, WallSlip, const Vec<3>&,
                                    bool) noexcept;

}  // namespace wcmps
