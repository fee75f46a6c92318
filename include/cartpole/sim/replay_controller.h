#pragma once
// The "replay" controller: applies a recording's command sequence
// (sim/recording.h) open loop, a zero-order hold at the recording's times,
// so that `cartpole run` re-simulates a recording on any plant. Time 0 of
// the run is the recording's first row; after its last row the command is 0
// (the rig's motor off), and without a recording it is 0 throughout.
// Its table [controller.replay] holds the file and
// the column map every recording command (predict, identify) reads.

#include <cstddef>
#include <string>
#include <vector>

#include "cartpole/control/controller.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/sim/recording.h"

namespace cartpole {

struct ReplayParams {
  std::string recording;  // the CSV file; empty: no recording, the command is 0
  RecordingFormat format;
};
void describe_params(ReplayParams& p, ParamVisitor& v);

// The command held at time t [s] from the start of `times`: command[k] for
// times[k] - times[0] <= t < times[k+1] - times[0], 0 outside. `cursor` is
// the last index found (a hint: forward scans are O(1) per call).
[[nodiscard]] double held_command(const std::vector<double>& times, const std::vector<double>& command, double t,
                                  std::size_t& cursor);

class ReplayController final : public Controller {
 public:
  explicit ReplayController(const Recording& recording);
  [[nodiscard]] std::string_view name() const override { return "replay"; }
  void reset(const Observation& first, const ReferenceSample& reference) override;
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample& reference, double dt) override;

 private:
  std::vector<double> times_;
  std::vector<double> command_;
  std::size_t cursor_ = 0;
};

[[nodiscard]] ControllerEntry replay_entry();

}  // namespace cartpole
