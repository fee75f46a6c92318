#include "cartpole/analysis/paper_claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace cartpole::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A metric of a run: +inf for a run that did not finish or (settling time)
// never settled; empty when the value is absent.
std::optional<double> value(const RecordedMetrics& metrics, const std::string& status, MetricId id) {
  if (status != "ok") return kInf;
  if (const std::optional<double> v = metrics[id]) return v;
  if (id == MetricId::kSettlingTime) return kInf;
  return std::nullopt;
}

std::string show(std::optional<double> v, const std::string& status, const char* unit) {
  if (!v) return "n/a";
  if (std::isinf(*v)) return status != "ok" ? status : "never";
  char text[48];
  std::snprintf(text, sizeof text, "%.4g %s", *v, unit);
  return text;
}

// (b - a) / max(|a|, |b|), with a value of +inf losing to any finite one.
double relative_advantage(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return std::isinf(a) && std::isinf(b) ? 0.0 : std::isinf(a) ? -1.0 : 1.0;
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0.0 ? (b - a) / scale : 0.0;
}

ClaimVerdict lower(const ClaimInput& in, const char* claim, const char* measure, MetricId id) {
  ClaimVerdict v{claim, measure, std::nullopt, "", false, std::nullopt};
  const auto a = value(in.proposed, in.proposed_status, id);
  const auto b = value(in.baseline, in.baseline_status, id);
  const char* unit = metric_info(id).unit;
  v.evidence = std::string(measure) + ": AFTSMC-DO " + show(a, in.proposed_status, unit) + " vs AFOTVSMC " +
               show(b, in.baseline_status, unit);
  // Neither run finished (diverged, track_limit): neither is better.
  const bool both_stopped = in.proposed_status != "ok" && in.baseline_status != "ok";
  if (!a || !b || both_stopped) return v;
  v.margin = relative_advantage(*a, *b);
  // One run stopped: it loses, whatever the other's value.
  if (in.proposed_status != "ok" || in.baseline_status != "ok") {
    v.reproduced = in.proposed_status == "ok";
    return v;
  }
  if (is_tie(*a, *b)) {
    v.tie = true;
    v.evidence += std::isinf(*a) ? " (neither settled: a tie)" : " (within " + tolerance_text() + ": a tie)";
    return v;
  }
  v.reproduced = *a < *b;
  return v;
}

// Lower effort: no measure worse beyond the tolerance and at least one better.
ClaimVerdict effort(const ClaimInput& in) {
  const ClaimVerdict parts[] = {lower(in, "", "u energy", MetricId::kUEnergy),
                                lower(in, "", "u total variation", MetricId::kUTotalVariation),
                                lower(in, "", "max |u|", MetricId::kMaxAbsU)};
  ClaimVerdict v{"lower control effort", "u energy, total variation and max |u|", std::nullopt, "", false, std::nullopt};
  bool decidable = true, worse = false, better = false;
  for (const ClaimVerdict& p : parts) {
    if (p.margin) v.margin = v.margin ? std::min(*v.margin, *p.margin) : *p.margin;
    v.evidence += (v.evidence.empty() ? "" : "; ") + p.evidence;
    if (p.tie) continue;
    if (!p.reproduced) decidable = false;
    else if (*p.reproduced) better = true;
    else worse = true;
  }
  if (worse) {
    v.reproduced = false;
  } else if (!decidable) {
    v.reproduced.reset();
  } else if (better) {
    v.reproduced = true;
  } else {
    v.tie = true;
  }
  v.evidence += worse ? " (higher on at least one)" : better ? " (lower on at least one, higher on none)" : "";
  return v;
}

ClaimVerdict estimation(const ClaimInput& in) {
  const bool lumped = in.estimation == MetricId::kLumpedDeltaRmsError;
  const char* what = lumped ? "lumped Delta" : "Delta";
  ClaimVerdict est{"accurate disturbance estimation", std::string(metric_key(in.estimation)) + " / RMS(" + what + ")",
                   std::nullopt, "", false, std::nullopt};
  const auto err = in.proposed_status == "ok" ? value(in.proposed, "ok", in.estimation)
                                              : std::optional<double>(kInf);
  if (in.proposed_status != "ok") {
    est.evidence = "the AFTSMC-DO run " + in.proposed_status;
    est.reproduced = false;
    return est;
  }
  if (!err || !in.disturbance_rms || *in.disturbance_rms <= 0.0) {
    est.evidence = "no disturbance estimate or no disturbance in this run";
    return est;
  }
  char text[400];
  const double ratio = *err / *in.disturbance_rms;
  std::snprintf(text, sizeof text, "RMS(%s - estimate) %.4g rad/s^2 = %.3g x RMS(%s) %.4g rad/s^2", what, *err,
                ratio, what, *in.disturbance_rms);
  est.evidence = text;
  if (in.estimation_floor && *in.estimation_floor > 0.0) {
    const double to_floor = *err / *in.estimation_floor;
    std::snprintf(text, sizeof text,
                  "; the held rand(1) term of (33), which no causal observer can predict, sets a floor of "
                  "%.4g rad/s^2 (its std, rand_scale/sqrt(12)): error = %.3g x floor, criterion <= %.2g x floor "
                  "and below RMS(%s)",
                  *in.estimation_floor, to_floor, kFloorFactor, what);
    est.evidence += text;
    est.reproduced = to_floor <= kFloorFactor && ratio < 1.0;
    est.margin = std::min(1.0 - to_floor / kFloorFactor, 1.0 - ratio);
  } else {
    std::snprintf(text, sizeof text, ", criterion <= %.2g (no unpredictable term in Delta)", kEstimationRatio);
    est.evidence += text;
    est.reproduced = ratio <= kEstimationRatio;
    est.margin = 1.0 - ratio / kEstimationRatio;
  }
  return est;
}

}  // namespace

bool is_tie(double a, double b) {
  if (std::isinf(a) && std::isinf(b)) return true;
  if (std::isinf(a) || std::isinf(b)) return false;
  return std::abs(a - b) <= kTieTolerance * std::max(std::abs(a), std::abs(b)) + kTieAbsolute;
}

std::string tolerance_text() {
  char text[64];
  std::snprintf(text, sizeof text, "%.3g %%", 100.0 * kTieTolerance);
  return text;
}

std::string verdict_word(const ClaimVerdict& v) {
  if (v.tie) return "tie";
  if (!v.reproduced) return "not decidable";
  return *v.reproduced ? "reproduced" : "not reproduced";
}

std::optional<double> estimation_floor(const toml::table* scenario) {
  if (scenario == nullptr) return std::nullopt;
  const auto kind = scenario->at_path("disturbance.kind").value<std::string>();
  auto scale = scenario->at_path("disturbance.paper.rand_scale").value<double>();  // [disturbance.paper]
  if (!scale) scale = scenario->at_path("disturbance.rand_scale").value<double>();  // before the registries
  if (!kind || *kind != "paper" || !scale) return std::nullopt;
  return std::abs(*scale) / std::sqrt(12.0);
}

std::optional<double> estimation_floor(const Scenario& scenario) {
  if (scenario.disturbance.name != "paper") return std::nullopt;
  return std::abs(scenario.selected_disturbance_params().get<PaperDisturbanceParams>().rand_scale) / std::sqrt(12.0);
}

MetricId estimation_metric(const RecordedMetrics& proposed_metrics) {
  return proposed_metrics[MetricId::kLumpedDeltaRmsError] ? MetricId::kLumpedDeltaRmsError : MetricId::kDeltaRmsError;
}

std::vector<ClaimVerdict> evaluate_paper_claims(const ClaimInput& in) {
  std::vector<ClaimVerdict> out;
  out.push_back(lower(in, "faster convergence", "settling time", MetricId::kSettlingTime));
  out.push_back(lower(in, "lower steady-state error", "tail RMS of e1", MetricId::kRmsE1Tail));
  out.push_back(lower(in, "better tracking under disturbance", "IAE", MetricId::kIae));
  out.push_back(effort(in));
  out.push_back(estimation(in));
  return out;
}

}  // namespace cartpole::analysis
