#pragma once
// The velocity-profile recorder of output.profile: at the end of the run, profile.csv (the phase's
// velocity binned across the channel, with the analytic velocity and the yielded share where
// known) and, with a reference, profile_summary.json (the RMSE of u/u0, the plug widths).
#include "wcmps/measure/recorder.hpp"

namespace wcmps {

template <int D>
class VelocityProfileRecorder final : public Recorder<D> {
 public:
  VelocityProfileRecorder(const ProfileOutputSpec& spec, Real spacing);
  void record(const RecordInput<D>& in, output::RunOutput& out) override;
  void finish(const RecordInput<D>& in, output::RunOutput& out) override;

 private:
  ProfileOutputSpec spec_;
  Real spacing_ = 0;
};

extern template class VelocityProfileRecorder<2>;
extern template class VelocityProfileRecorder<3>;

}  // namespace wcmps
