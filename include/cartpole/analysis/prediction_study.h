#pragma once
// k-step prediction of recordings by several models side by side
// (app/prediction.h): what `cartpole predict` prints and writes, and what
// `cartpole identify` reports before and after its fit.
//
// Models: "nominal" (the controllers' [nominal] body, frictionless, the
// command as the force) or any registered plant with a cart, each with the
// scenario's truth and actuator.

#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/analysis/progress.h"
#include "cartpole/app/prediction.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/sim/recording.h"

namespace cartpole::analysis {

inline constexpr const char* kNominalModelName = "nominal";

// The recordings, read with the scenario's column map ([controller.replay]).
[[nodiscard]] std::vector<Recording> read_recordings(const Scenario& scenario, const std::vector<std::string>& paths);

struct PredictionSpec {
  RunPlan plan;  // compiled (run_plan.h); each model's plan is a variant of it
  std::vector<std::string> models;  // "nominal" or plant names
  std::vector<double> horizons;     // [s], increasing
  std::size_t stride = 1;
  unsigned jobs = 1;
};

struct ModelPrediction {
  std::string model;
  std::string label;
  std::vector<PredictionErrors> errors;  // one per recording
  std::vector<HorizonRmse> by_recording;
  HorizonRmse pooled;
};

struct PredictionStudy {
  std::vector<double> horizons;
  std::vector<PredictionWindows> windows;  // one per recording
  std::vector<ModelPrediction> models;
};

// Checks a model name against the registry; throws InputError naming `option`.
void check_model_name(const Scenario& scenario, const std::string& model, const std::string& option);
// The plan `model` predicts with: the nominal model's, or `base` on plant `model`.
[[nodiscard]] RunPlan model_plan(const RunPlan& base, const std::string& model);
// The windows of every recording, then every model on every recording.
[[nodiscard]] PredictionStudy run_prediction_study(const PredictionSpec& spec, const std::vector<Recording>& recordings,
                                                   ProgressLine& progress);

// The pooled table: one row per model, theta and x RMSE per horizon.
[[nodiscard]] std::string prediction_table(const PredictionStudy& study);
// {"theta_rmse": [...], "x_rmse": [...], "windows": [...]}, null where not finite.
[[nodiscard]] nlohmann::ordered_json rmse_json(const HorizonRmse& r);
// {"horizons": [...], "plants": {model: {"theta_rmse": [...], "x_rmse": [...], "windows": [...]}}}
[[nodiscard]] nlohmann::ordered_json pooled_json(const PredictionStudy& study);
// pooled_json plus each recording's RMSE.
[[nodiscard]] nlohmann::ordered_json prediction_json(const PredictionStudy& study,
                                                     const std::vector<Recording>& recordings);
// Writes <dir>/prediction-error.png (RMSE against horizon, one line per
// model) and <dir>/window-<n>.png (recorded against predicted for a few
// windows of the first recording), with their data and scripts. Returns
// false when gnuplot is missing (scripts and data are still written).
bool write_prediction_figures(const std::string& dir, const PredictionSpec& spec, const PredictionStudy& study,
                              const std::vector<Recording>& recordings);

}  // namespace cartpole::analysis
