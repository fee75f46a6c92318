// The paper-claim verdicts on hand-made metric tables: ties, effort on three
// measures, estimation against the noise floor.
#include <cmath>

#include <gtest/gtest.h>

#include "cartpole/analysis/paper_claims.h"

namespace cartpole::analysis {
namespace {

// A run's recorded metrics with these values (the others none).
RecordedMetrics metrics(std::initializer_list<std::pair<MetricId, double>> values) {
  RecordedMetrics m;
  for (const auto& [id, v] : values) m.set(id, v);
  return m;
}

ClaimInput input(const RecordedMetrics& proposed, const RecordedMetrics& baseline) {
  ClaimInput in;
  in.proposed = proposed;
  in.proposed_status = "ok";
  in.baseline = baseline;
  in.baseline_status = "ok";
  return in;
}

TEST(ReportVerdicts, WithinTheToleranceIsATie) {
  ClaimInput in = input(metrics({{MetricId::kSettlingTime, 1.00}, {MetricId::kRmsE1Tail, 1.0e-3}, {MetricId::kIae, 0.40}}),
                        metrics({{MetricId::kSettlingTime, 1.03}, {MetricId::kRmsE1Tail, 2.0e-3}, {MetricId::kIae, 0.50}}));
  const auto v = evaluate_paper_claims(in);
  EXPECT_TRUE(v[0].tie);  // 3 % apart
  EXPECT_FALSE(v[0].reproduced.has_value());
  EXPECT_EQ(verdict_word(v[0]), "tie");
  EXPECT_NE(v[0].evidence.find("a tie"), std::string::npos) << v[0].evidence;
  EXPECT_EQ(verdict_word(v[1]), "reproduced");
  EXPECT_EQ(verdict_word(v[2]), "reproduced");
  // 10 % apart: a win.
  in.baseline.set(MetricId::kSettlingTime, 1.1);
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[0]), "reproduced");
  // Neither settled: a tie, not a loss.
  in.proposed.set(MetricId::kSettlingTime, std::nullopt);
  in.baseline.set(MetricId::kSettlingTime, std::nullopt);
  const auto never = evaluate_paper_claims(in)[0];
  EXPECT_EQ(verdict_word(never), "tie");
  EXPECT_NE(never.evidence.find("neither settled"), std::string::npos);
}

TEST(ReportVerdicts, EffortIsEnergyTotalVariationAndPeak) {
  const RecordedMetrics baseline = metrics({{MetricId::kUEnergy, 100.0}, {MetricId::kUTotalVariation, 50.0}, {MetricId::kMaxAbsU, 20.0}});
  // Lower energy and peak but 4.7x rougher: not lower effort.
  ClaimInput in = input(metrics({{MetricId::kUEnergy, 80.0}, {MetricId::kUTotalVariation, 235.0}, {MetricId::kMaxAbsU, 15.0}}), baseline);
  ClaimVerdict e = evaluate_paper_claims(in)[3];
  EXPECT_EQ(verdict_word(e), "not reproduced") << e.evidence;
  EXPECT_NE(e.evidence.find("u total variation: AFTSMC-DO 235 N vs AFOTVSMC 50 N"), std::string::npos) << e.evidence;
  // Lower on all three.
  in.proposed.set(MetricId::kUTotalVariation, 40.0);
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[3]), "reproduced");
  // Lower energy, the rest tied: lower effort.
  in.proposed = metrics({{MetricId::kUEnergy, 80.0}, {MetricId::kUTotalVariation, 51.0}, {MetricId::kMaxAbsU, 20.0}});
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[3]), "reproduced");
  // All tied: a tie.
  in.proposed = metrics({{MetricId::kUEnergy, 101.0}, {MetricId::kUTotalVariation, 49.0}, {MetricId::kMaxAbsU, 20.5}});
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[3]), "tie");
}

TEST(ReportVerdicts, EstimationIsJudgedAgainstTheNoiseFloor) {
  const double floor = 1.0 / std::sqrt(12.0);  // rand_scale 1
  ClaimInput in = input(metrics({{MetricId::kLumpedDeltaRmsError, 0.33}}), {});
  in.estimation = MetricId::kLumpedDeltaRmsError;
  in.disturbance_rms = 1.2;
  in.estimation_floor = floor;
  // 0.33 / 1.2 = 0.275 > 0.2, but 0.33 / 0.2887 = 1.14 x the floor: as good as a causal observer gets.
  ClaimVerdict e = evaluate_paper_claims(in)[4];
  EXPECT_EQ(verdict_word(e), "reproduced") << e.evidence;
  EXPECT_NE(e.evidence.find("error = 1.14 x floor"), std::string::npos) << e.evidence;
  EXPECT_NE(e.evidence.find("0.2887 rad/s^2"), std::string::npos) << e.evidence;
  // 3x the floor: not accurate.
  in.proposed.set(MetricId::kLumpedDeltaRmsError, 3.0 * floor);
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[4]), "not reproduced");
  // An estimate of zero on a pure-noise Delta is not an estimate.
  in.disturbance_rms = floor;
  in.proposed.set(MetricId::kLumpedDeltaRmsError, floor);
  EXPECT_EQ(verdict_word(evaluate_paper_claims(in)[4]), "not reproduced");
  // No unpredictable term: the ratio to RMS(Delta) decides.
  in.estimation_floor.reset();
  in.disturbance_rms = 1.0;
  in.proposed.set(MetricId::kLumpedDeltaRmsError, 0.15);
  e = evaluate_paper_claims(in)[4];
  EXPECT_EQ(verdict_word(e), "reproduced") << e.evidence;
  EXPECT_NE(e.evidence.find("criterion <= 0.2"), std::string::npos) << e.evidence;
}

}  // namespace
}  // namespace cartpole::analysis
