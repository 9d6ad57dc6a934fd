#pragma once
// The velocity-profile recorder of output.profile: the phase's velocity binned across the channel,
// with the analytic velocity and the yielded share where known, at every output into
// profile_history.csv (and, with a reference, the RMSE of u/u0 and the plug widths into
// profile_error.csv); at the end into profile.csv, and profile_summary.json with the RMSE at the
// end and its largest value over the last half of the run.
#include "wcmps/measure/herschel_bulkley_poiseuille.hpp"
#include "wcmps/measure/recorder.hpp"
#include "wcmps/measure/velocity_profile.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace wcmps {

template <int D>
class VelocityProfileRecorder final : public Recorder<D> {
 public:
  VelocityProfileRecorder(const ProfileOutputSpec& spec, Real spacing);
  void record(const RecordInput<D>& in, output::RunOutput& out) override;
  void finish(const RecordInput<D>& in, output::RunOutput& out) override;
  Json checkpoint_state() const override;
  void restore_checkpoint_state(const Json& state) override;

 private:
  struct Measured {
    std::vector<ProfileBin> profile;
    bool have_yielded = false;
    std::optional<ProfileError> error;  // with a reference
  };
  Measured measure(const RecordInput<D>& in) const;
  std::vector<std::string> columns(bool have_yielded) const;
  std::vector<output::CsvValue> row(const ProfileBin& b, bool have_yielded) const;

  ProfileOutputSpec spec_;
  Real width_ = 0;                             // bin width [m]
  HerschelBulkleyPoiseuille exact_;            // the analytic profile, when the scene gives one
  std::vector<std::pair<Real, Real>> errors_;  // (t, RMSE of u/u0) at every output
  std::optional<Measured> last_;               // the last output's measurement, at last_time_
  Real last_time_ = 0;
};

extern template class VelocityProfileRecorder<2>;
extern template class VelocityProfileRecorder<3>;

}  // namespace wcmps
