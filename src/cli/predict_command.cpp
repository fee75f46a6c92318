// cartpole predict RECORDING... --scenario S [--plant P,...] [--horizons H,...] [--stride N] [--json] [--out DIR]
// From every N-th recorded state, each model simulates open loop with the
// recorded command over each horizon; the RMSE of theta (wrapped) and x
// against the recording, per recording and pooled (app/prediction.h).
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_plan.h"
#include "cartpole/analysis/prediction_report.h"
#include "cartpole/analysis/prediction_study.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

void check_horizons(const std::vector<double>& horizons) {
  for (std::size_t i = 0; i < horizons.size(); ++i) {
    if (!(std::isfinite(horizons[i]) && horizons[i] > 0.0) || (i > 0 && !(horizons[i] > horizons[i - 1]))) {
      throw InputError("--horizons: allowed: finite horizons > 0 s in increasing order (e.g. 0.1,0.2,0.5)");
    }
  }
  if (horizons.empty()) throw InputError("--horizons: allowed: at least one horizon [s]");
}

int predict_command(const PredictOptions& o) {
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  const RunPlan plan = compile(scenario, o.scenario);  // validated, its truth resolved: the one URDF read
  scenario = plan.scenario;
  check_horizons(o.horizons);
  if (o.stride < 1) throw InputError("--stride = " + std::to_string(o.stride) + ": allowed: an integer >= 1");
  if (o.jobs < 1) throw InputError("--jobs = 0: must be at least 1");
  for (const std::string& m : o.plants) analysis::check_model_name(scenario, m, "--plant");
  const std::vector<Recording> recordings = analysis::read_recordings(scenario, o.recordings);

  analysis::PredictionSpec spec{plan, o.plants, o.horizons, static_cast<std::size_t>(o.stride), o.jobs};
  const OutputFolder folder = claim_output_folder(
      {o.out, "renders/" + std::filesystem::path(o.scenario).stem().string() + "/predict", "predict"});
  std::filesystem::create_directories(folder.path);
  analysis::ProgressLine progress("predict", o.plants.size() * recordings.size());
  const analysis::PredictionStudy study = analysis::run_prediction_study(spec, recordings, progress);
  progress.finish(o.plants.size() * recordings.size());

  nlohmann::ordered_json doc = analysis::prediction_json(study, recordings);
  doc["scenario"] = o.scenario;
  doc["stride"] = o.stride;
  write_file_atomically(folder.path + "/predict.json", doc.dump(2) + "\n");
  write_file_atomically(folder.path + "/predict.md", analysis::prediction_report_md(study, o.scenario));
  write_output_marker(folder.path, "predict");
  const bool drawn = analysis::write_prediction_figures(folder.path, spec, study, recordings);
  if (o.json) {
    std::printf("%s\n", analysis::pooled_json(study).dump(2).c_str());
  } else {
    std::printf("%s", analysis::prediction_table(study).c_str());
    std::printf("-> %s/predict.md, predict.json%s\n", folder.path.c_str(),
                drawn ? ", prediction-error.png, window-*.png" : " (figures: gnuplot missing, scripts only)");
  }
  return 0;
}

}  // namespace cartpole::cli
