#include "cartpole/app/run_output.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <filesystem>

#include "cartpole/base/number_format.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole {

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::vector<GainValue> gain_values(const ParamSet& params) {
  class GainsWriter final : public ParamVisitor {
   public:
    std::vector<GainValue> values;
    void real(const std::string& k, double& v, const Range&, std::string_view) override {
      // JSON has no spelling for nan and inf, which stay text, as TOML writes them.
      if (std::isfinite(v)) {
        values.push_back({k, v});
      } else {
        values.push_back({k, format_toml_float(v)});
      }
    }
    void integer(const std::string& k, std::uint64_t& v, std::uint64_t, std::uint64_t) override {
      values.push_back({k, v});
    }
    void choice(const std::string& k, int& index, const std::vector<std::string_view>& names) override {
      values.push_back({k, std::string(names.at(static_cast<std::size_t>(index)))});
    }
    void text(const std::string& k, std::string& v) override { values.push_back({k, v}); }
    void boolean(const std::string& k, bool& v) override { values.push_back({k, v}); }
  };
  ParamSet copy = params;
  GainsWriter writer;
  copy.visit(writer);
  return writer.values;
}

nlohmann::ordered_json gains_json(const ParamSet& params) {
  nlohmann::ordered_json json = nlohmann::ordered_json::object();
  for (const GainValue& g : gain_values(params)) {
    std::visit([&](const auto& v) { json[g.key] = v; }, g.value);
  }
  return json;
}

nlohmann::ordered_json metrics_json(const RunOutcome& run) {
  const RecordedMetrics values(run.metrics);
  nlohmann::ordered_json metrics = nlohmann::ordered_json::object();
  for (const MetricInfo& info : metric_table()) metrics[info.key] = optional_number(values[info.id]);
  metrics["settle_band"] = run.scenario.metrics.settle_band;  // settings beside the metrics, not outcomes
  metrics["horizon"] = run.metrics.horizon;
  return metrics;
}

nlohmann::ordered_json summary_json(const RunOutcome& run) {
  const Scenario& s = run.scenario;
  const RolloutResult& r = run.result;
  nlohmann::ordered_json j;
  j["status"] = std::string(to_string(r.status));
  // Settled: the run lasted its duration and |e1| entered the settle band
  // for good (a run that fell and was caught again can settle);
  // metrics.settling_time stays null when it did not, and for every run that
  // stopped early.
  j["settled"] = run.metrics.settling_time.has_value();
  const bool diverged = r.status == RolloutStatus::kDiverged;
  j["diverged_at"] = diverged ? optional_number(r.stopped_at) : nlohmann::ordered_json(nullptr);
  if (r.status == RolloutStatus::kTrackLimit) j["track_limit_at"] = optional_number(r.stopped_at);
  if (r.status == RolloutStatus::kInterrupted) j["interrupted_at"] = optional_number(r.stopped_at);
  j["reason"] = r.reason.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(r.reason);
  j["controller"] = run.controller;
  j["gains"] = gains_json(run.gains);
  j["nominal_model"] = std::string(to_string(s.nominal.kind));
  j["plant"] = s.plant.name;
  j["seed"] = s.disturbance_seed;
  j["duration"] = s.sim.duration;
  j["samples"] = r.samples;
  j["metrics"] = metrics_json(run);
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
  const Provenance& p = run.provenance;
  j["provenance"] = {{"version", p.version},   {"scenario_hash", p.scenario_hash}, {"bullet", p.bullet},
                     {"compiler", p.compiler}, {"platform", p.platform}};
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

std::string run_file_text(RunFile file, const RunOutcome& run) {
  switch (file) {
    case RunFile::kScenario: return run.scenario_toml;
    case RunFile::kSummary: return summary_json(run).dump(2) + "\n";
    case RunFile::kTrajectory: break;
  }
  std::string csv;
  write_trajectory_csv(run.result.trajectory, csv);
  return csv;
}

void write_run_files(const std::string& dir, const RunOutcome& run) {
  write_file_atomically(run_file_path(dir, RunFile::kTrajectory), run_file_text(RunFile::kTrajectory, run));
  write_run_metadata(dir, run);
}

void write_run_metadata(const std::string& dir, const RunOutcome& run) {
  write_output_marker(dir, "run");
  for (const RunFileInfo& f : run_files()) {
    if (f.id != RunFile::kTrajectory) write_file_atomically(run_file_path(dir, f.id), run_file_text(f.id, run));
  }
}

}  // namespace cartpole
