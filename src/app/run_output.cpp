#include "cartpole/app/run_output.h"

#include <filesystem>

#include "cartpole/app/json_text.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole {

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

nlohmann::ordered_json gains_json(const ParamSet& params) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const KeyInfo& key : describe_keys(params)) {
    // A TOML value is valid JSON for numbers, booleans and quoted strings,
    // except nan and inf, which JSON has no spelling for.
    const nlohmann::ordered_json value = parse_ordered_json(key.value, OnJsonError::kDiscarded);
    j[key.key] = value.is_discarded() ? nlohmann::ordered_json(key.value) : value;
  }
  return j;
}

nlohmann::ordered_json make_summary(const Scenario& s, const RolloutResult& r, const Metrics& m) {
  nlohmann::ordered_json j;
  j["status"] = std::string(to_string(r.status));
  // Settled: the run finished and |e1| entered the settle band for good;
  // metrics.settling_time stays null when it did not.
  j["settled"] = r.status == RolloutStatus::kOk && m.settling_time.has_value();
  const bool diverged = r.status == RolloutStatus::kDiverged;
  j["diverged_at"] = diverged ? optional_number(r.stopped_at) : nlohmann::ordered_json(nullptr);
  if (r.status == RolloutStatus::kTrackLimit) j["track_limit_at"] = optional_number(r.stopped_at);
  if (r.status == RolloutStatus::kInterrupted) j["interrupted_at"] = optional_number(r.stopped_at);
  j["reason"] = r.reason.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.reason);
  j["controller"] = s.controller.name;
  j["gains"] = gains_json(s.selected_controller_params());
  j["nominal_model"] = std::string(to_string(s.nominal.kind));
  j["plant"] = s.plant.name;
  j["seed"] = s.disturbance_seed;
  j["duration"] = s.sim.duration;
  j["samples"] = r.samples;
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const MetricInfo& info : metric_table()) metrics[info.key] = optional_number(info.value(m));
  metrics["settle_band"] = s.metrics.settle_band;  // settings beside the metrics, not outcomes
  metrics["horizon"] = m.horizon;
  j["metrics"] = std::move(metrics);
  j["regularization"] = {
      {"what", "nominal |b(x)| raised to b_floor |b(0)| near |theta| = pi/2"},
      {"active_samples", r.regularization.active_samples},
      {"active_time", static_cast<double>(r.regularization.active_samples) * s.sim.control_period},
      {"first_active_at", optional_number(r.regularization.first_active_at)},
      {"last_active_at", optional_number(r.regularization.last_active_at)},
  };
  j["first_half_pi_crossing"] = optional_number(r.first_half_pi_crossing);
  // Each bound that is set: how often, how long and how far it was exceeded.
  nlohmann::ordered_json constraints = nlohmann::ordered_json::object();
  for (const BoundInfo& b : kBounds) {
    const BoundViolations& v = r.constraints[b.bound];
    if (!(v.bound > 0.0)) continue;
    constraints[b.key] = {{"bound", v.bound}, {"unit", b.unit}, {"violating_periods", v.periods},
                          {"time_in_violation", v.time}, {"largest_violation", v.largest}};
  }
  j["constraints"] = std::move(constraints);
  if (s.track.end_stop == EndStop::kBumper && s.track.half_length > 0.0) {
    j["end_stops"] = {{"impacts", r.impacts.count}, {"max_impact_speed", r.impacts.max_speed}};
  }
  return j;
}

void check_output_dir(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_directory(dir, ec)) {
    throw InputError(option + " " + dir + ": exists and is not a directory");
  }
}

void write_run(const std::string& dir, const RunOutcome& run) {
  StagedDir staged(dir, "--out");
  write_run_files(staged.path(), run);
  staged.publish();
}

void write_run_files(const std::string& dir, const RunOutcome& run) {
  std::string csv;
  write_trajectory_csv(run.result.trajectory, csv);
  write_file_atomically(dir + "/trajectory.csv", csv);
  write_run_metadata(dir, run);
}

void write_run_metadata(const std::string& dir, const RunOutcome& run) {
  write_output_marker(dir, "run");
  write_file_atomically(dir + "/scenario.toml", run.scenario_toml);
  write_file_atomically(dir + "/summary.json", run.summary.dump(2) + "\n");
}

}  // namespace cartpole
