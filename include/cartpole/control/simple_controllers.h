#pragma once
// Controllers for validating plants:
//   passive:   u = 0
//   open-loop: u = amplitude sin(omega t)

#include <string_view>

#include "cartpole/control/controller.h"
#include "cartpole/control/controller_entry.h"

namespace cartpole {

class PassiveController final : public Controller {
 public:
  [[nodiscard]] std::string_view name() const override { return "passive"; }
  void reset(const Observation&, const ReferenceSample&) override {}
  [[nodiscard]] double update(const Observation&, const ReferenceSample&, double) override {
    return 0.0;
  }
};

struct OpenLoopParams {
  double amplitude = 1.0;  // [N]
  double omega = 2.0;      // [rad/s]
};

void describe_params(OpenLoopParams& p, ParamVisitor& v);

class OpenLoopController final : public Controller {
 public:
  explicit OpenLoopController(const OpenLoopParams& params) : params_(params) {}
  [[nodiscard]] std::string_view name() const override { return "open-loop"; }
  void reset(const Observation&, const ReferenceSample&) override {}
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample&, double) override;

 private:
  OpenLoopParams params_;
};

// Registry entries "passive" and "open-loop".
[[nodiscard]] ControllerEntry passive_entry();
[[nodiscard]] ControllerEntry open_loop_entry();

}  // namespace cartpole
