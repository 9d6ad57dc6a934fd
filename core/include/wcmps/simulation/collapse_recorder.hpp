#pragma once
// The collapse measurements of output.front (issue "Granular collapse"): at every output a row of
// front.csv (t, T = t / sqrt(h0/g), the main body's extent L from the column's back, (L - l0)/l0,
// its height H, its particle count, the phase's kinetic energy) and the surface profile
// profiles/surface_NNNNNN.csv (listed in profiles/index.csv); at the end deposit.csv (L, runout,
// H, area against the column's, and when the kinetic energy fell below stop_fraction of its peak).
#include "wcmps/measure/surface_profile.hpp"
#include "wcmps/output/run_output.hpp"
#include "wcmps/simulation/simulation.hpp"

#include <optional>
#include <utility>
#include <vector>

namespace wcmps {

template <int D>
class CollapseRecorder {
 public:
  explicit CollapseRecorder(const Simulation<D>& sim);
  /// One output: a row of front.csv and a surface profile (nothing without output.front).
  void record(const Simulation<D>& sim, output::RunOutput& out);
  /// deposit.csv from the last profile and the kinetic-energy history.
  void finish(const Simulation<D>& sim, output::RunOutput& out) const;

 private:
  std::optional<FrontSpec> spec_;
  Real time_scale_ = 1;                          // sqrt(h0 / g)
  std::vector<std::pair<Real, Real>> history_;   // (t, kinetic energy of the phase)
  std::vector<SurfacePoint> last_profile_;
  std::pair<Real, Real> last_{0, 0};             // L, H
  Index profiles_written_ = 0;
};

extern template class CollapseRecorder<2>;
extern template class CollapseRecorder<3>;

}  // namespace wcmps
