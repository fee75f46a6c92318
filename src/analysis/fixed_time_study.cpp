#include "cartpole/analysis/fixed_time_study.h"

#include <charconv>
#include <cmath>
#include <span>

#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/sweep.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"

namespace cartpole::analysis {

namespace {

bool parse_positive(std::string_view text, double& out) {
  while (!text.empty() && text.front() == ' ') text.remove_prefix(1);
  while (!text.empty() && text.back() == ' ') text.remove_suffix(1);
  const auto r = std::from_chars(text.data(), text.data() + text.size(), out);
  return !text.empty() && r.ec == std::errc() && r.ptr == text.data() + text.size() && std::isfinite(out) && out > 0.0;
}

// The rows' sink that finds the first time after which |column| stays <=
// band (none if the run ends outside it or lacks the column): the start of
// the last streak of rows inside, kept as the rows stream past.
class TimeInsideBand final : public TrajectorySink {
 public:
  TimeInsideBand(std::string_view column, double band) : column_(column), band_(band) {}
  void write(const Trajectory& block, std::size_t count) override {
    const std::optional<std::size_t> c = block.find(column_);
    if (!c) return;
    const std::span<const double> v = block.column(*c);
    const std::span<const double> t = block.column(Column::kT);
    for (std::size_t k = 0; k < count; ++k) {
      if (!(std::abs(v[k]) <= band_)) {
        since_.reset();
      } else if (!since_) {
        since_ = t[k];
      }
    }
  }
  [[nodiscard]] std::optional<double> since() const { return since_; }

 private:
  std::string column_;
  double band_;
  std::optional<double> since_;
};

// Point i of `points` spanning [-half_width, half_width], as a sweep's grid axis.
double grid_value(double half_width, std::size_t i, std::size_t points) {
  return GridAxis{"", -half_width, half_width, points}.value(i);
}

}  // namespace

Box parse_box(std::string_view text) {
  const std::size_t comma = text.find(',');
  Box box;
  if (comma == std::string_view::npos || !parse_positive(text.substr(0, comma), box.theta) ||
      !parse_positive(text.substr(comma + 1), box.theta_dot)) {
    throw InputError("--box " + std::string(text) +
                     ": expected THETA,THETA_DOT, two finite numbers > 0 (rad, rad/s), e.g. 0.5,1");
  }
  return box;
}

FixedTimeStudy run_fixed_time_study(const FixedTimeOptions& o, ProgressLine& progress) {
  FixedTimeStudy study;
  study.options = o;
  study.base = load_builtin_scenario(o.scenario_path);
  for (const std::string& assignment : o.overrides) apply_override(study.base, assignment);
  if (!o.plant.empty()) study.base.select_plant(o.plant);
  const RunPlan base = compile(study.base, o.scenario_path);  // the URDF read once, not in every rollout
  study.base = base.scenario;
  const std::vector<std::string> kinds = parse_controller_list(*study.base.registry, o.controllers);
  study.controllers = kinds;
  if (o.points < 2) throw InputError("--points " + std::to_string(o.points) + ": must be an integer >= 2");
  const std::size_t boxes = o.boxes.empty() ? kDefaultBoxes.size() : o.boxes.size();
  if (o.points > kMaxRollouts || o.points * o.points > kMaxRollouts / (boxes * kinds.size())) {
    throw InputError("--points " + std::to_string(o.points) + ": " + std::to_string(boxes) + " boxes x " +
                     std::to_string(kinds.size()) + " controllers x points^2 must be at most " +
                     std::to_string(kMaxRollouts) + " rollouts");
  }
  if (!(o.s_band > 0.0) || !std::isfinite(o.s_band)) throw InputError("--s-band: must be a finite number > 0 (rad/s)");
  study.boxes = o.boxes.empty() ? kDefaultBoxes : o.boxes;
  // The study is of the paper's proposal: its bound comes from AFTSMC-DO's gains.
  const AftsmcDoParams& gains = study.base.controller_params("aftsmc-do").get<AftsmcDoParams>();
  study.bound = fixed_time_bound(gains, study.base.metrics.settle_band);

  const ReferenceSample ref0 =
      study.base.reference_entry().make(study.base.selected_reference_params())->evaluate(0.0);
  const std::size_t per_box = kinds.size() * o.points * o.points;
  const std::size_t count = study.boxes.size() * per_box;
  study.runs.resize(count);
  const double ideal_band = reaching_time(gains, o.s_band);
  run_parallel(
      count, o.jobs,
      [&](std::size_t i) {
        FixedTimeRun& run = study.runs[i];
        run.box = i / per_box;
        const std::size_t rest = i % per_box;
        const std::size_t c = rest / (o.points * o.points);
        const std::size_t cell = rest % (o.points * o.points);
        const Box& box = study.boxes[run.box];
        run.controller = study.controllers[c];
        run.e1_0 = grid_value(box.theta, cell / o.points, o.points);
        run.e2_0 = grid_value(box.theta_dot, cell % o.points, o.points);
        Scenario s = study.base;
        s.select_controller(kinds[c]);
        s.initial.theta = ref0.value + run.e1_0;
        s.initial.theta_dot = ref0.rate + run.e2_0;
        if (o.stop != nullptr && o.stop->load()) return;
        TimeInsideBand s_inside("s", o.s_band);  // the rows stream past: memory does not grow with the duration
        const RunOutcome out = run_plan(compile(base, s, o.scenario_path), o.stop, &s_inside);
        if (out.result.status == RolloutStatus::kInterrupted) return;
        run.status = std::string(to_string(out.result.status));
        run.settling_time = out.result.status == RolloutStatus::kOk ? out.metrics.settling_time : std::nullopt;
        run.s_time = out.result.status == RolloutStatus::kOk ? s_inside.since() : std::nullopt;
        if (kinds[c] == "aftsmc-do") {
          const double s0 = aftsmc_surface(gains, TrackingError{run.e1_0, run.e2_0});
          run.ideal_s_time = std::max(0.0, reaching_time(gains, s0) - ideal_band);
        }
        run.max_abs_u = out.metrics.max_abs_u;
        run.stopped_at = out.result.stopped_at;
      },
      progress);
  if (o.stop != nullptr && o.stop->load()) {
    study.interrupted = true;
    std::erase_if(study.runs, [](const FixedTimeRun& r) { return r.status.empty(); });
  }
  return study;
}

}  // namespace cartpole::analysis
