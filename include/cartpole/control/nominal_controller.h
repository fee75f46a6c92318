#pragma once
// The skeleton every law that designs on the nominal model shares: the
// model x2_dot = f(x) + b(x) u (eq. 1, 32), the absolute floor on |b| (the
// params' b_floor, a fraction of |b(0)|) and, at each update, f and b at
// the observation with b regularised (regularized_gain, sliding_math.h).
// A law derives from it, calls model_inputs() once per update and uses the
// b it returns; nominal_model(), b_floor() and b_regularized() follow.

#include "cartpole/control/controller.h"
#include "cartpole/model/nominal_model.h"

namespace cartpole {

// f [rad/s^2] and the regularised b [rad/(s^2 N)] at one observation.
struct ModelInputs {
  double f = 0.0;
  double b = 0.0;
};

class NominalController : public Controller {
 public:
  [[nodiscard]] const NominalModel* nominal_model() const final { return &model_; }
  [[nodiscard]] double b_floor() const final { return b_floor_; }
  [[nodiscard]] bool b_regularized() const final { return regularized_; }

 protected:
  // b_floor_fraction: the floor as a fraction of |b(0)|, in (0, 1).
  NominalController(const NominalModel& model, double b_floor_fraction);

  // f and b of (32) at (theta, theta_dot) of `obs`, b floored; records
  // whether the floor was used.
  [[nodiscard]] ModelInputs model_inputs(const Observation& obs);
  // For reset(): no command has used the floor yet.
  void clear_regularized() { regularized_ = false; }
  [[nodiscard]] const NominalModel& model() const { return model_; }

 private:
  NominalModel model_;
  double b_floor_;  // absolute |b| floor [rad/(s^2 N)]
  bool regularized_ = false;
};

}  // namespace cartpole
