#include "cartpole/app/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cartpole/app/controller_label.h"
#include "cartpole/sim/stopped_text.h"

namespace cartpole {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string num(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string with_unit(double v, const char* unit) {
  const std::string u = unit;
  return num(v) + (u.empty() || u == "1" ? "" : " " + u);
}

std::optional<double> metric_value(const ClaimSeed& s, MetricId id) {
  return s.metrics[id];
}

// Why a seed's run scores nothing: "stopped at 0.85 s (track_limit)",
// "fell at 1.2 s"; empty for a run that lasted its duration with the pole.
std::string failure(const ClaimSeed& s) {
  if (s.stopped_at && s.status != "ok") return stopped_text(s.status, *s.stopped_at);
  if (s.status == "fell") {
    const auto t = metric_value(s, MetricId::kTimeToFall);
    return t ? "fell at " + num(*t) + " s" : std::string("fell");
  }
  if (s.status != "ok") return s.status;
  return {};
}

// A seed's value of a metric: +inf for a run that scores nothing or never
// settled; empty where the metric does not apply.
std::optional<double> score(const ClaimSeed& s, MetricId id) {
  if (!failure(s).empty()) return kInf;
  const auto v = metric_value(s, id);
  if (!v && id == MetricId::kSettlingTime) return kInf;
  return v;
}

std::string shown(const ClaimSeed& s, MetricId id) {
  if (const std::string f = failure(s); !f.empty()) return f;
  const auto v = score(s, id);
  if (!v) return "n/a";
  if (std::isinf(*v)) return "never";
  return with_unit(*v, metric_info(id).unit);
}

// (b - a) / max(|a|, |b|), lower being better; an infinite value loses to
// any finite one.
double relative_advantage(double a, double b) {
  if (std::isinf(a) || std::isinf(b)) return std::isinf(a) && std::isinf(b) ? 0.0 : std::isinf(a) ? -1.0 : 1.0;
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0.0 ? (b - a) / scale : 0.0;
}

const ClaimRun* find_run(const ClaimEvidence& e, const std::string& controller, const std::string& plant) {
  for (const ClaimRun& r : e.runs) {
    if (r.controller == controller && r.plant == plant) return &r;
  }
  return nullptr;
}

// The first seed of `run` that scores nothing, as the verdict says it.
std::optional<std::string> stopped_verdict(const ClaimRun& run) {
  for (std::size_t k = 0; k < run.seeds.size(); ++k) {
    const std::string f = failure(run.seeds[k]);
    if (f.empty()) continue;
    if (run.seeds.size() == 1) return f;
    return f + " on seed " + std::to_string(k) + " of " + std::to_string(run.seeds.size());
  }
  return std::nullopt;
}

std::string interval_text(const MeanInterval& m, const std::string& unit) {
  const auto signed_num = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%+.3g", v);
    return std::string(text);
  };
  char level[16];
  std::snprintf(level, sizeof level, "%.0f %%", 100.0 * m.level);
  return std::string(level) + " interval " + signed_num(m.lo) + " .. " + signed_num(m.hi) +
         (unit.empty() ? "" : " " + unit);
}

// The mean of a sample with its interval (one value: the value itself).
std::string sample_text(const std::vector<double>& v, const char* unit) {
  const MeanInterval m = mean_interval(v);
  if (v.size() == 1 || std::isinf(m.mean)) return std::isinf(m.mean) ? "never (on some seed)" : with_unit(m.mean, unit);
  return "mean " + with_unit(m.mean, unit) + " (sd " + num(m.sd) + ")";
}

struct Judged {
  Verdict verdict = Verdict::kNotDecidable;
  std::optional<double> margin;
  std::optional<MeanInterval> interval;
  std::string evidence;
};

// A comparison on one metric over the seeds of both runs.
Judged compare_on(const Claim& c, MetricId id, const ClaimRun& a, const ClaimRun& b) {
  Judged j;
  const MetricInfo& info = metric_info(id);
  const std::size_t n = std::min(a.seeds.size(), b.seeds.size());
  std::vector<double> adv, va, vb;
  bool missing = false;
  for (std::size_t k = 0; k < n; ++k) {
    const auto x = score(a.seeds[k], id);
    const auto y = score(b.seeds[k], id);
    if (!x || !y) {
      missing = true;
      continue;
    }
    double d = relative_advantage(*x, *y);
    // A run that scores nothing loses whichever way the metric points.
    const bool stopped = !failure(a.seeds[k]).empty() || !failure(b.seeds[k]).empty();
    if (!info.lower_is_better && !stopped) d = -d;
    adv.push_back(d);
    va.push_back(*x);
    vb.push_back(*y);
  }
  if (n == 1) {
    j.evidence = std::string(info.key) + ": " + controller_label(a.controller) + " " + shown(a.seeds[0], id) + " vs " +
                 controller_label(b.controller) + " " + shown(b.seeds[0], id);
  } else {
    j.evidence = std::string(info.key) + " over " + std::to_string(n) + " seeds: " + controller_label(a.controller) +
                 " " + (va.empty() ? "n/a" : sample_text(va, info.unit)) + " vs " + controller_label(b.controller) +
                 " " + (vb.empty() ? "n/a" : sample_text(vb, info.unit));
  }
  if (missing || adv.empty()) {
    j.evidence += " (not in both runs)";
    return j;
  }
  const MeanInterval m = mean_interval(adv);
  j.margin = m.mean - c.by;
  if (n > 1) {
    MeanInterval shifted = m;
    shifted.mean -= c.by;
    shifted.lo -= c.by;
    shifted.hi -= c.by;
    j.interval = shifted;
  }
  const double pass = std::max(c.by, c.tie);
  if (m.lo > pass) {
    j.verdict = Verdict::kHolds;
  } else if (m.lo >= -c.tie && m.hi <= c.tie) {
    j.verdict = Verdict::kTie;
    char tol[32];
    std::snprintf(tol, sizeof tol, "%.3g %%", 100.0 * c.tie);
    j.evidence += std::isinf(va.front()) && std::isinf(vb.front()) && n == 1 ? " (neither settled: a tie)"
                                                                             : " (within " + std::string(tol) + ": a tie)";
  } else if (m.hi <= c.by && (m.hi < -c.tie || m.lo > c.tie)) {
    j.verdict = Verdict::kFails;
  }
  return j;
}

Judged comparison(const Claim& c, const ClaimRun& a, const ClaimRun& b) {
  if (c.metrics.size() == 1) return compare_on(c, c.metrics.front(), a, b);
  Judged all;
  bool any_fails = false, any_undecided = false, any_holds = false;
  for (MetricId id : c.metrics) {
    const Judged p = compare_on(c, id, a, b);
    if (p.margin) all.margin = all.margin ? std::min(*all.margin, *p.margin) : *p.margin;
    if (p.interval && (!all.interval || p.interval->mean < all.interval->mean)) all.interval = p.interval;
    all.evidence += (all.evidence.empty() ? "" : "; ") + p.evidence;
    any_fails = any_fails || p.verdict == Verdict::kFails;
    any_undecided = any_undecided || p.verdict == Verdict::kNotDecidable;
    any_holds = any_holds || p.verdict == Verdict::kHolds;
  }
  all.verdict = any_fails       ? Verdict::kFails
                : any_undecided ? Verdict::kNotDecidable
                : any_holds     ? Verdict::kHolds
                                : Verdict::kTie;
  all.evidence += any_fails   ? " (worse on at least one)"
                  : any_holds ? " (better on at least one, worse on none)"
                              : "";
  return all;
}

Judged bound(const Claim& c, const ClaimRun& run) {
  Judged j;
  const MetricId id = c.metrics.front();
  const MetricInfo& info = metric_info(id);
  std::vector<double> v;
  for (const ClaimSeed& s : run.seeds) {
    const auto x = score(s, id);
    if (!x) {
      j.evidence = std::string(info.key) + ": n/a for " + controller_label(run.controller) + " on this plant";
      return j;
    }
    v.push_back(*x);
  }
  const double limit = c.below ? *c.below : *c.above;
  const std::string criterion = std::string(c.below ? "< " : "> ") + with_unit(limit, info.unit);
  j.evidence = std::string(info.key) + " of " + controller_label(run.controller) +
               (v.size() > 1 ? " over " + std::to_string(v.size()) + " seeds" : "") + ": " +
               (v.size() == 1 ? shown(run.seeds[0], id) : sample_text(v, info.unit)) + ", criterion " + criterion;
  const MeanInterval m = mean_interval(v);
  const double sign = c.below ? 1.0 : -1.0;  // margin = sign (limit - value)
  if (std::isfinite(m.mean)) {
    j.margin = sign * (limit - m.mean);
    if (v.size() > 1) {
      MeanInterval margin = m;
      margin.mean = *j.margin;
      margin.lo = std::min(sign * (limit - m.lo), sign * (limit - m.hi));
      margin.hi = std::max(sign * (limit - m.lo), sign * (limit - m.hi));
      j.interval = margin;
    }
  }
  const bool all_pass = c.below ? m.hi < limit : m.lo > limit;
  const bool all_fail = c.below ? m.lo >= limit : m.hi <= limit;
  j.verdict = all_pass ? Verdict::kHolds : all_fail ? Verdict::kFails : Verdict::kNotDecidable;
  if (j.verdict == Verdict::kNotDecidable) j.evidence += " (the interval straddles it)";
  return j;
}

// The accurate-estimation test on one seed: the error of the estimate
// against the RMS of what it estimates, and against the floor that no
// causal observer gets below (the std of the held rand(1) term of (33))
// where the disturbance has one. Empty margin: not decidable.
Judged estimation_on(const Claim& c, const ClaimSeed& s, std::optional<double> floor) {
  Judged j;
  const bool lumped = metric_value(s, MetricId::kLumpedDeltaRmsError).has_value();
  const auto err = metric_value(s, lumped ? MetricId::kLumpedDeltaRmsError : MetricId::kDeltaRmsError);
  const auto rms = lumped ? s.lumped_rms : s.delta_rms;
  if (!err || !rms || *rms <= 0.0) {
    j.evidence = "no disturbance estimate or no disturbance in this run";
    return j;
  }
  const char* what = lumped ? "lumped Delta" : "Delta";
  char text[400];
  const double ratio = *err / *rms;
  std::snprintf(text, sizeof text, "RMS(%s - estimate) %.4g rad/s^2 = %.3g x RMS(%s) %.4g rad/s^2", what, *err,
                ratio, what, *rms);
  j.evidence = text;
  if (floor && *floor > 0.0) {
    const double to_floor = *err / *floor;
    std::snprintf(text, sizeof text,
                  "; the held rand(1) term of (33), which no causal observer can predict, sets a floor of "
                  "%.4g rad/s^2 (its std, rand_scale/sqrt(12)): error = %.3g x floor, criterion <= %.2g x floor "
                  "and below RMS(%s)",
                  *floor, to_floor, c.floor_factor, what);
    j.evidence += text;
    j.verdict = to_floor <= c.floor_factor && ratio < 1.0 ? Verdict::kHolds : Verdict::kFails;
    j.margin = std::min(1.0 - to_floor / c.floor_factor, 1.0 - ratio);
  } else {
    std::snprintf(text, sizeof text, ", criterion <= %.2g (no unpredictable term in Delta)", c.ratio);
    j.evidence += text;
    j.verdict = ratio <= c.ratio ? Verdict::kHolds : Verdict::kFails;
    j.margin = 1.0 - ratio / c.ratio;
  }
  return j;
}

// Over two seeds or more: judged on the interval of the per-seed margins.
Judged estimation(const Claim& c, const ClaimRun& run, std::optional<double> floor) {
  if (run.seeds.size() == 1) return estimation_on(c, run.seeds.front(), floor);
  std::vector<double> margins;
  Judged first;
  for (const ClaimSeed& s : run.seeds) {
    Judged one = estimation_on(c, s, floor);
    if (!one.margin) return one;
    if (margins.empty()) first = one;
    margins.push_back(*one.margin);
  }
  Judged j;
  const MeanInterval m = mean_interval(margins);
  j.margin = m.mean;
  j.interval = m;
  j.evidence = "over " + std::to_string(margins.size()) + " seeds; seed 0: " + first.evidence;
  j.verdict = m.lo >= 0.0 ? Verdict::kHolds : m.hi < 0.0 ? Verdict::kFails : Verdict::kNotDecidable;
  return j;
}

std::string word(const ClaimSet& set, Verdict v) {
  switch (v) {
    case Verdict::kHolds: return set.holds;
    case Verdict::kFails: return set.fails;
    case Verdict::kTie: return "tie";
    case Verdict::kNotDecidable: return "not decidable";
    case Verdict::kStopped: return "stopped";
  }
  return "?";
}

ClaimOutcome on_plant(const ClaimSet& set, const Claim& c, const ClaimEvidence& e, const std::string& plant) {
  ClaimOutcome out;
  out.claim = c.name;
  out.plant = plant;
  const std::string& subject = c.kind == ClaimKind::kComparison ? c.better : c.controller;
  const ClaimRun* a = find_run(e, subject, plant);
  const ClaimRun* b = c.kind == ClaimKind::kComparison ? find_run(e, c.than, plant) : nullptr;
  const auto missing = [&](const std::string& controller) {
    out.verdict = Verdict::kNotDecidable;
    out.verdict_text = word(set, out.verdict);
    out.evidence = "no " + controller + " run on the " + plant + " plant";
    return out;
  };
  if (a == nullptr) return missing(subject);
  if (c.kind == ClaimKind::kComparison && b == nullptr) return missing(c.than);
  out.seeds = a->seeds.size();
  if (const auto stopped = stopped_verdict(*a)) {
    out.verdict = Verdict::kStopped;
    out.verdict_text = *stopped;
    out.evidence = controller_label(subject) + " " + *stopped + ": its metrics are not scored";
    return out;
  }
  Judged j = c.kind == ClaimKind::kBound        ? bound(c, *a)
             : c.kind == ClaimKind::kComparison ? comparison(c, *a, *b)
                                                : estimation(c, *a, e.estimation_floor);
  out.verdict = j.verdict;
  out.verdict_text = word(set, j.verdict);
  out.margin = j.margin;
  out.margin_interval = j.interval;
  if (c.kind == ClaimKind::kBound) out.margin_unit = metric_info(c.metrics.front()).unit;
  out.evidence = std::move(j.evidence);
  return out;
}

}  // namespace

std::vector<ClaimOutcome> evaluate_claims(const ClaimSet& set, const ClaimEvidence& evidence) {
  std::vector<ClaimOutcome> out;
  for (const Claim& c : set.claims) {
    if (!c.plant.empty()) {
      if (std::find(evidence.plants.begin(), evidence.plants.end(), c.plant) == evidence.plants.end()) {
        out.push_back({c.name, c.plant, Verdict::kNotDecidable, "not decidable", std::nullopt, std::nullopt, "", 0,
                       "the comparison has no " + c.plant + " plant"});
        continue;
      }
      out.push_back(on_plant(set, c, evidence, c.plant));
      continue;
    }
    for (const std::string& plant : evidence.plants) out.push_back(on_plant(set, c, evidence, plant));
  }
  return out;
}

std::string margin_text(const ClaimOutcome& o) {
  if (!o.margin) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%+.3g", *o.margin);
  const std::string unit = o.margin_unit == "1" ? std::string() : o.margin_unit;
  std::string s = text + (unit.empty() ? "" : " " + unit);
  if (o.margin_interval) s += " (" + interval_text(*o.margin_interval, unit) + ")";
  return s;
}

}  // namespace cartpole
