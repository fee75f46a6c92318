#include "cartpole/analysis/prediction_report.h"

#include <cmath>

#include "cartpole/base/number_format.h"

namespace cartpole::analysis {

namespace {

std::string table_head(const std::vector<double>& horizons, const std::string& first) {
  std::string t = "| " + first + " |";
  for (double h : horizons) t += " θ @" + format_number(h) + " s [rad] |";
  for (double h : horizons) t += " x @" + format_number(h) + " s [mm] |";
  t += "\n|---|";
  for (std::size_t i = 0; i < 2 * horizons.size(); ++i) t += "---:|";
  return t + "\n";
}

std::string table_row(const std::string& label, const HorizonRmse& r) {
  std::string line = "| " + label + " |";
  for (double v : r.theta) line += format_printf(" %.4f |", v);
  for (double v : r.x) line += format_printf(" %.1f |", 1000.0 * v);
  return line + "\n";
}

}  // namespace

std::vector<ModelGap> model_gaps(const PredictionStudy& study) {
  std::vector<ModelGap> gaps;
  const std::size_t nh = study.horizons.size();
  for (std::size_t i = 0; i < study.models.size(); ++i) {
    for (std::size_t j = i + 1; j < study.models.size(); ++j) {
      std::vector<PredictionErrors> differences;
      for (std::size_t r = 0; r < study.windows.size(); ++r) {
        const PredictionErrors& a = study.models[i].errors[r];
        const PredictionErrors& b = study.models[j].errors[r];
        PredictionErrors d;
        for (std::size_t k = 0; k < a.theta.size(); ++k) {
          d.theta.push_back(wrap_angle(a.theta[k] - b.theta[k]));  // NaN stays NaN: no row there
          d.x.push_back(a.x[k] - b.x[k]);
        }
        differences.push_back(std::move(d));
      }
      std::vector<const PredictionErrors*> all;
      for (const PredictionErrors& d : differences) all.push_back(&d);
      gaps.push_back({study.models[i].model, study.models[j].model, pooled_rmse(all, nh)});
    }
  }
  return gaps;
}

std::string prediction_report_md(const PredictionStudy& study, const std::string& scenario) {
  std::size_t windows = 0;
  for (const PredictionWindows& w : study.windows) windows += w.count();
  std::string md = "# Model, engine and reality: k-step prediction of " + std::to_string(study.windows.size()) +
                   " recordings\n\nScenario `" + scenario + "`; " + std::to_string(windows) +
                   " windows, each model open loop from the recorded state with the recorded command; RMSE "
                   "pooled over all windows (θ wrapped).\n\n## Each model against the recording (reality)\n\n";
  md += table_head(study.horizons, "model");
  for (const ModelPrediction& m : study.models) md += table_row(m.label + " (`" + m.model + "`)", m.pooled);
  const std::vector<ModelGap> gaps = model_gaps(study);
  if (!gaps.empty()) {
    md += "\n## Each model against each other (model vs engine), on the same windows\n\n";
    md += table_head(study.horizons, "models");
    for (const ModelGap& g : gaps) md += table_row("`" + g.a + "` vs `" + g.b + "`", g.rmse);
    md += "\nA gap well below both models' errors against the recording means the two agree and the rig "
          "differs from both; a gap near them means the models differ as much as either differs from the rig.\n";
  }
  return md;
}

}  // namespace cartpole::analysis
