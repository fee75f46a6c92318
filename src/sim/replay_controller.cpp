#include "cartpole/sim/replay_controller.h"

#include <algorithm>

#include "cartpole/base/errors.h"

namespace cartpole {

namespace {
// Control instants are k T in floating point: a row's time within this of
// an instant counts as reached.
constexpr double kTimeSlack = 1e-9;  // [s]
}  // namespace

void describe_params(ReplayParams& p, ParamVisitor& v) {
  v.text("recording", p.recording);
  describe_params(p.format, v);
}

double held_command(const std::vector<double>& times, const std::vector<double>& command, double t,
                    std::size_t& cursor) {
  if (times.empty()) return 0.0;
  const double at = times.front() + t + kTimeSlack;
  if (at < times.front() || t > times.back() - times.front() + kTimeSlack) return 0.0;
  if (cursor >= times.size() || times[cursor] > at) cursor = 0;
  while (cursor + 1 < times.size() && times[cursor + 1] <= at) ++cursor;
  return command[cursor];
}

ReplayController::ReplayController(const Recording& recording)
    : times_(recording.t), command_(recording.command) {}

void ReplayController::reset(const Observation&, const ReferenceSample&) { cursor_ = 0; }

double ReplayController::update(const Observation& obs, const ReferenceSample&, double) {
  return held_command(times_, command_, obs.t, cursor_);
}

ControllerEntry replay_entry() {
  ControllerEntry e;
  e.name = "replay";
  e.description = "a recording's command, zero-order hold at its times (controller.replay.recording; none: 0)";
  e.params = ParamSet(ReplayParams{});
  e.make = [](const ParamSet& p, const ControllerContext&) -> std::unique_ptr<Controller> {
    const ReplayParams& r = p.get<ReplayParams>();
    return std::make_unique<ReplayController>(r.recording.empty() ? Recording{} : read_recording(r.recording, r.format));
  };
  return e;
}

}  // namespace cartpole
