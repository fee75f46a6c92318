#include "cartpole/analysis/paper_claims.h"

#include <cmath>
#include <cstdio>
#include <limits>

namespace cartpole::analysis {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A metric of a run: +inf for a run that did not finish or (settling time)
// never settled; empty when the value is absent.
std::optional<double> value(const nlohmann::ordered_json& metrics, const std::string& status, const char* key) {
  if (status != "ok") return kInf;
  if (!metrics.is_object() || !metrics.contains(key)) return std::nullopt;
  const auto& v = metrics[key];
  if (v.is_number()) return v.get<double>();
  if (v.is_null() && std::string(key) == "settling_time") return kInf;
  return std::nullopt;
}

std::string show(std::optional<double> v, const std::string& status, const char* unit) {
  if (!v) return "n/a";
  if (std::isinf(*v)) return status != "ok" ? status : "never";
  char text[48];
  std::snprintf(text, sizeof text, "%.4g %s", *v, unit);
  return text;
}

ClaimVerdict lower(const ClaimInput& in, const char* claim, const char* measure, const char* key, const char* unit) {
  ClaimVerdict v{claim, measure, std::nullopt, ""};
  const auto a = value(in.proposed, in.proposed_status, key);
  const auto b = value(in.baseline, in.baseline_status, key);
  v.evidence = std::string(measure) + ": AFTSMC-DO " + show(a, in.proposed_status, unit) + " vs AFOTVSMC " +
               show(b, in.baseline_status, unit);
  // Neither run finished (diverged, track_limit): neither is better.
  const bool both_stopped = in.proposed_status != "ok" && in.baseline_status != "ok";
  if (a && b && !both_stopped) v.reproduced = *a < *b;
  return v;
}

}  // namespace

std::vector<ClaimVerdict> evaluate_paper_claims(const ClaimInput& in) {
  std::vector<ClaimVerdict> out;
  out.push_back(lower(in, "faster convergence", "settling time", "settling_time", "s"));
  out.push_back(lower(in, "lower steady-state error", "tail RMS of e1", "rms_e1_tail", "rad"));
  out.push_back(lower(in, "better tracking under disturbance", "IAE", "iae", "rad s"));

  const ClaimVerdict energy = lower(in, "", "u energy", "u_energy", "N^2 s");
  const ClaimVerdict peak = lower(in, "", "max |u|", "max_abs_u", "N");
  ClaimVerdict effort{"lower control effort", "u energy and max |u|", std::nullopt,
                      energy.evidence + "; " + peak.evidence};
  if (energy.reproduced && peak.reproduced) effort.reproduced = *energy.reproduced && *peak.reproduced;
  out.push_back(effort);

  const bool lumped = in.estimation_key == "lumped_delta_rms_error";
  const char* what = lumped ? "lumped Delta" : "Delta";
  ClaimVerdict est{"accurate disturbance estimation", in.estimation_key + " / RMS(" + what + ")", std::nullopt, ""};
  const auto err = in.proposed_status == "ok" ? value(in.proposed, "ok", in.estimation_key.c_str())
                                              : std::optional<double>(kInf);
  char text[320];
  if (err && in.disturbance_rms && *in.disturbance_rms > 0.0) {
    const double ratio = *err / *in.disturbance_rms;
    std::snprintf(text, sizeof text,
                  "RMS(%s - estimate) %.4g rad/s^2 = %.3g x RMS(%s) %.4g rad/s^2, criterion <= %.2g", what, *err,
                  ratio, what, *in.disturbance_rms, kEstimationRatio);
    est.evidence = text;
    est.reproduced = ratio <= kEstimationRatio;
    if (in.estimation_floor && std::isfinite(*err)) {
      std::snprintf(text, sizeof text,
                    "; the held rand(1) term of (33), which no causal observer can predict, sets a floor of "
                    "%.4g rad/s^2 (error = %.3g x floor)",
                    *in.estimation_floor, *err / *in.estimation_floor);
      est.evidence += text;
    }
  } else if (in.proposed_status != "ok") {
    est.evidence = "the AFTSMC-DO run " + in.proposed_status;
    est.reproduced = false;
  } else {
    est.evidence = "no disturbance estimate or no disturbance in this run";
  }
  out.push_back(est);
  return out;
}

}  // namespace cartpole::analysis
