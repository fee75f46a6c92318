#pragma once
// Model, engine and reality side by side on recordings: what `cartpole
// predict` writes as predict.md. Each model's k-step prediction against
// the recording (reality), and each pair of models against each other (the
// model-vs-engine gap, e.g. the exact rigid-body plant against Bullet), on
// the same windows, so the gap between two models can be read beside how
// far each is from the rig.
//
// The gap needs no new simulation: both models' errors are predicted minus
// recorded at the same rows, so their difference is one prediction minus
// the other (theta wrapped to (-pi, pi]).

#include <string>
#include <vector>

#include "cartpole/analysis/prediction_study.h"

namespace cartpole::analysis {

struct ModelGap {
  std::string a;     // model names, a before b in the study
  std::string b;
  HorizonRmse rmse;  // of prediction a minus prediction b, pooled over the windows both count
};

// Every pair of the study's models.
[[nodiscard]] std::vector<ModelGap> model_gaps(const PredictionStudy& study);
// predict.md: the two tables, with `scenario` and the recordings' count named.
[[nodiscard]] std::string prediction_report_md(const PredictionStudy& study, const std::string& scenario);

}  // namespace cartpole::analysis
