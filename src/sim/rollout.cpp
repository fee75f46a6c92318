#include "cartpole/sim/rollout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <span>
#include <stdexcept>
#include <vector>

#include "cartpole/control/sliding_math.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/metrics.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/sensor.h"
#include "cartpole/sim/stepper.h"

namespace cartpole {

std::string_view to_string(RolloutStatus status) {
  switch (status) {
    case RolloutStatus::kOk: return "ok";
    case RolloutStatus::kDiverged: return "diverged";
    case RolloutStatus::kTrackLimit: return "track_limit";
    case RolloutStatus::kInterrupted: return "interrupted";
    case RolloutStatus::kControllerError: return "controller_error";
    case RolloutStatus::kFell: return "fell";
  }
  return "?";
}

bool lasted_its_duration(RolloutStatus status) {
  return status == RolloutStatus::kOk || status == RolloutStatus::kFell;
}

bool lasted_its_duration(std::string_view status) {
  return status == to_string(RolloutStatus::kOk) || status == to_string(RolloutStatus::kFell);
}

namespace {

// The run stops where `check` says, for its reason.
void stop_at(RolloutResult& result, const StepCheck& check) {
  result.status = check.status;
  result.stopped_at = check.t;
  result.reason = check.reason;
}

// One row: the loop's columns, then the controller's signals and the
// plant's bending joints. The lumped
// Delta is NaN until RowPipeline finishes the row.
void log_row(Trajectory& tr, double t, const CartPoleState& s, const Observation& obs,
             const ReferenceSample& ref, double u, double u_command, double delta, bool regularized,
             std::span<const double> telemetry) {
  static_assert(kBaseColumnCount == 16, "the row below lists every loop column, in Column order");
  constexpr double kPending = std::numeric_limits<double>::quiet_NaN();
  tr.add_row({t, s.x, s.x_dot, s.theta, s.theta_dot, obs.x, obs.x_dot, obs.theta, obs.theta_dot, ref.value,
              ref.rate, u, u_command, delta, kPending, regularized ? 1.0 : 0.0},
             telemetry);
}

std::vector<std::string> signal_names(const Controller& controller, const Plant& plant) {
  std::vector<std::string> names;
  for (const SignalSpec& signal : controller.signals()) names.emplace_back(signal.name);
  for (std::size_t joint = 0; joint < plant.bending_joints(); ++joint) names.push_back(bending_column_name(joint));
  return names;
}

// Finishes rows one period behind the loop, because the lumped Delta of
// row k needs theta_dot of row k+1:
//   lumped Delta: (1)'s Delta = x2_dot - f - b u with x2_dot the mean over the
//     period, u the controller's command and b its (regularised) nominal
//     gain. On the paper plant with the paper model it is eq. (33)'s Delta;
//     on exact and bullet it adds the model error (e.g. the 1.1x input
//     gain), and with an actuator model the actuator's effect. A controller
//     without a nominal model is measured against the scenario's [nominal]
//     model (config.nominal), unfloored.
//   metrics and constraints: every finished row, at full rate
//     (MetricsAccumulator, ConstraintMonitor);
//   log: every `log_every`-th row and always the last stay in the
//     trajectory; with a sink, each block of `block_rows` kept rows is
//     handed to it and dropped, so memory does not grow with the duration.
// The trajectory holds the kept rows, then at most one pending row. No
// allocation: rows are added within the capacity reserved up front.
class RowPipeline {
 public:
  RowPipeline(const RolloutConfig& config, const Controller& controller, Trajectory& tr,
              const RolloutOptions& options)
      : model_(controller.nominal_model() != nullptr ? *controller.nominal_model() : config.nominal),
        floor_(controller.b_floor()),
        period_(config.control_period),
        tr_(tr),
        options_(options),
        metrics_(MetricsSetup{config.duration, config.settle_band, config.task, config.track_half_length,
                              tr.find("delta_hat")}),
        constraints_(config.constraints) {}

  // After a row was appended: finishes the one before it.
  void on_new_row() {
    if (tr_.rows() < kept_ + 2) return;  // the first row: pending
    const std::size_t row = kept_, newest = kept_ + 1;
    finish_row(row, tr_.get(newest, Column::kT), tr_.get(newest, Column::kThetaDot));
    if (index_ % options_.log_every == 0) {
      ++kept_;
    } else {
      tr_.copy_row(newest, row);
      tr_.truncate(kept_ + 1);
    }
    ++index_;
    if (options_.sink != nullptr && kept_ >= options_.block_rows) flush(true);
  }

  // After the loop: the pending row is the last; it is always kept.
  void finish() {
    if (tr_.rows() == kept_ + 1) {
      finish_row(kept_, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN());
      ++kept_;
    }
    if (options_.sink != nullptr) flush(false);
  }

  [[nodiscard]] Metrics metrics() const { return metrics_.finish(); }
  [[nodiscard]] const ConstraintReport& constraints() const { return constraints_.report(); }
  [[nodiscard]] std::size_t samples() const { return flushed_ + kept_; }

 private:
  void finish_row(std::size_t row, double t_next, double theta_dot_next) {
    if (!std::isnan(theta_dot_next)) {
      const double theta = tr_.get(row, Column::kTheta);
      const double theta_dot = tr_.get(row, Column::kThetaDot);
      const double accel = (theta_dot_next - theta_dot) / period_;
      const NominalTerms nominal = model_.terms(theta, theta_dot);
      bool regularized = false;
      const double b = regularized_gain(nominal.b, floor_, regularized);
      tr_.set(row, Column::kDeltaLumped, accel - nominal.f - b * tr_.get(row, Column::kUCommand));
    }
    metrics_.add(tr_, row, t_next);
    constraints_.add(tr_, row, t_next);
  }

  // Hands the kept rows to the sink; a pending row moves to the front.
  void flush(bool pending) {
    options_.sink->write(tr_, kept_);
    flushed_ += kept_;
    if (pending) tr_.copy_row(kept_, 0);
    tr_.truncate(pending ? 1 : 0);
    kept_ = 0;
  }

  const NominalModel& model_;
  double floor_;
  double period_;
  Trajectory& tr_;
  const RolloutOptions& options_;
  MetricsAccumulator metrics_;
  ConstraintMonitor constraints_;
  std::size_t kept_ = 0;     // finished rows at the front of tr_
  std::size_t index_ = 0;    // period index of the next row to finish
  std::size_t flushed_ = 0;  // rows already handed to the sink
};

}  // namespace

RolloutResult run_rollout(const RolloutConfig& config, Plant& plant, Controller& controller,
                          const Reference& reference, Disturbance& disturbance, const RolloutOptions& options) {
  const double period = config.control_period;
  RolloutResult result;
  result.trajectory = Trajectory(signal_names(controller, plant));
  // The controller's signals, then the plant's bending joints.
  std::vector<double> telemetry(controller.signals().size() + plant.bending_joints());
  const std::span<double> controller_signals = std::span(telemetry).first(controller.signals().size());
  const std::span<double> bending = std::span(telemetry).subspan(controller.signals().size());
  if (options.log_every == 0 || options.block_rows == 0) {
    throw std::invalid_argument("run_rollout: log_every and block_rows must be >= 1");
  }
  Stepper stepper(config, plant, reference, disturbance, options.stop, options.interrupt_at_period);
  const std::size_t logged = stepper.periods() / options.log_every + 2;
  result.trajectory.reserve(options.sink != nullptr ? std::min(logged, options.block_rows + 2) : logged);
  RowPipeline rows(config, controller, result.trajectory, options);

  for (;;) {
    const StepSample& sample = stepper.sample();
    const double t = sample.t;
    if (const StepCheck stop = stepper.check_stop(); stop.stops()) {
      stop_at(result, stop);
      break;
    }
    const CartPoleState& state = sample.state;
    double u_command = 0.0;
    try {
      if (sample.k == 0) controller.reset(sample.obs, sample.ref);
      u_command = controller.update(sample.obs, sample.ref, period);
      controller.telemetry(controller_signals);
    } catch (const ControllerAbort&) {
      throw;
    } catch (const std::exception& e) {
      // The failing sample is logged with its state and no command.
      stop_at(result, StepCheck{RolloutStatus::kControllerError, t, e.what()});
      constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
      std::fill(controller_signals.begin(), controller_signals.end(), kNone);
      plant.bending(bending);
      log_row(result.trajectory, t, state, sample.obs, sample.ref, kNone, kNone, stepper.delta_at_sample(), false,
              telemetry);
      rows.on_new_row();
      break;
    }
    plant.bending(bending);
    const bool regularized = controller.b_regularized();

    if (const StepCheck command = stepper.check_command(u_command); command.stops()) {
      // The failing sample is logged with its state and command; no force
      // was applied (u empty), so nothing after it is simulated.
      stop_at(result, command);
      log_row(result.trajectory, t, state, sample.obs, sample.ref, std::numeric_limits<double>::quiet_NaN(),
              u_command, stepper.delta_at_sample(), regularized, telemetry);
      rows.on_new_row();
      break;
    }
    if (regularized) {
      ++result.regularization.active_samples;
      if (!result.regularization.first_active_at) result.regularization.first_active_at = t;
      result.regularization.last_active_at = t;
    }
    if (!result.first_half_pi_crossing && std::abs(state.theta) >= std::numbers::pi / 2) {
      result.first_half_pi_crossing = t;
    }
    const PeriodRecord record = stepper.apply(u_command);
    log_row(result.trajectory, t, state, sample.obs, sample.ref, record.applied, u_command, record.delta,
            regularized, telemetry);
    rows.on_new_row();
    if (stepper.at_last_sample()) break;

    if (const StepCheck next = stepper.advance(); next.stops()) {
      stop_at(result, next);
      break;
    }
  }
  rows.finish();
  result.metrics = rows.metrics();
  // A run that did not last its duration never settled: |e1| was not seen
  // to stay in the band to the end.
  if (result.status != RolloutStatus::kOk) result.metrics.settling_time.reset();
  if (result.status == RolloutStatus::kOk && pole_fell(config.task, result.metrics)) {
    result.status = RolloutStatus::kFell;
    char why[96];
    if (config.task == Task::kSwingUp) {
      std::snprintf(why, sizeof why, "the pole did not end upright (final |e1| %.3g rad >= pi/2)",
                    result.metrics.final_abs_e1);
    } else {
      std::snprintf(why, sizeof why, "the pole was not held: |e1| reached %.3g rad >= pi/2 at t >= %.4g s",
                    result.metrics.max_abs_e1_tail, 0.5 * config.duration);
    }
    result.reason = why;
  }
  result.constraints = rows.constraints();
  result.samples = rows.samples();
  result.impacts = plant.impacts();
  if (plant.has_end_stops()) {
    result.metrics.end_stop_impacts = static_cast<double>(result.impacts.count);
    result.metrics.max_impact_speed = result.impacts.max_speed;
  }
  return result;
}

}  // namespace cartpole
