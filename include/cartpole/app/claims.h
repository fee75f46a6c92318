#pragma once
// Claims on the metrics of a comparison (metric_table.h), each judged with a
// verdict, a margin and the numbers behind it. A claims file holds them
// (claims_file.h); compare and audit evaluate them on their runs.
//
// Criteria, on the runs of one plant (claim.plant, else every plant that has
// the runs the claim names):
//   bound       controller's metric below (or above) a value:
//               holds when v < below (v > above); margin below - v (v - above),
//               in the metric's unit
//   comparison  better's metric better than than's: with a = better's value,
//               b = than's, the relative advantage adv = (b - a) / max(|a|, |b|)
//               (its negative for a metric where higher is better), +1 / -1
//               when only one value is infinite, 0 when both are:
//               |adv| <= tie is a tie; else it holds when adv > by
//               (by = 0.1: better by more than 10 % of the larger value);
//               margin adv - by. With several metrics it holds when none
//               fails and at least one holds (a tie on the others), and its
//               margin is the least of theirs.
//   estimation  the paper's accurate-estimation claim (docs/paper-notes.md §5), the
//               only special evaluation, because its measure is a ratio to
//               the disturbance and its floor, not one metric: on
//               lumped_delta_rms_error where the run has it, else
//               delta_rms_error, against the RMS of what that metric
//               compares with: it holds when error <= floor_factor x the
//               floor (the std of the held rand(1) term of (33),
//               rand_scale / sqrt(12), which no causal observer predicts)
//               and below RMS(Delta), where Delta has that term, else when
//               error <= ratio x RMS(Delta); margin 1 - error / criterion
//               (the lesser of the two with a floor).
//
// A settling time of null on a run that lasted its duration (never
// settled) counts as infinite. A run that did not last its duration, or
// fell (status "fell"), scores nothing: a claim on it (the bound's or the
// estimation's controller, the comparison's `better`) has the verdict
// "stopped at t s (reason)" or "fell at t s", never a pass; a comparison
// whose `than` run stopped or fell and whose `better` run did not holds
// (adv = +1): a completed run ranks above a stopped one.
//
// Over seeds (compare --seeds N): each seed gives a value (a bound) or an
// advantage (a comparison), and the verdict is judged on the 95 %
// Student-t interval of their mean (base/mean_interval.h): it
// holds only when the whole interval passes, fails only when the whole
// interval fails, is a tie only when the whole interval is within the tie,
// and is "not decidable" when the interval straddles. With one seed the
// interval is the value, so the rules above are the same rules.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/base/mean_interval.h"
#include "cartpole/sim/metric_table.h"

namespace cartpole {

// The estimation claim's defaults (the paper's): the error at most
// kClaimFloorFactor x the floor where Delta has an unpredictable part, else at
// most kClaimEstimationRatio x RMS(Delta) (96 % of its mean square removed).
inline constexpr double kClaimFloorFactor = 1.5;
inline constexpr double kClaimEstimationRatio = 0.2;

enum class ClaimKind { kBound, kComparison, kEstimation };

struct Claim {
  std::string name;
  ClaimKind kind = ClaimKind::kBound;
  std::string plant;              // empty: every plant with the runs it names
  std::vector<MetricId> metrics;  // a bound: one; a comparison: one or more; estimation: none
  std::string controller;         // a bound's and the estimation's
  std::optional<double> below;    // a bound: exactly one of below / above
  std::optional<double> above;
  std::string better;             // a comparison's
  std::string than;
  double by = 0.0;   // a comparison: the relative advantage it needs
  double tie = 0.0;  // a comparison: |adv| <= tie is a tie
  double floor_factor = kClaimFloorFactor;  // estimation: error <= floor_factor x floor
  double ratio = kClaimEstimationRatio;    // estimation without a floor: error <= ratio x RMS(Delta)
};

struct ClaimSet {
  std::string source;        // the claims file, for messages
  std::string title = "Claims";
  std::string description;   // a paragraph under the title; may be empty
  std::string holds = "holds";         // the verdict words
  std::string fails = "does not hold";
  std::vector<Claim> claims;
};

// One seed of one (controller, plant) run.
struct ClaimSeed {
  std::string status;                 // to_string(RolloutStatus): "ok", "fell", "diverged", ...
  std::optional<double> stopped_at;   // [s], a run that did not last its duration
  RecordedMetrics metrics;            // none where a metric does not apply
  std::optional<double> delta_rms;    // RMS of the injected Delta over t >= 1 s [rad/s^2]
  std::optional<double> lumped_rms;   // RMS of delta_lumped over t >= 1 s [rad/s^2]
};

struct ClaimRun {
  std::string controller;
  std::string plant;
  std::vector<ClaimSeed> seeds;  // in seed order, as many for every run
};

struct ClaimEvidence {
  std::vector<std::string> plants;  // in report order
  std::vector<ClaimRun> runs;
  std::optional<double> estimation_floor;  // estimation_floor(scenario)
};

enum class Verdict { kHolds, kFails, kTie, kNotDecidable, kStopped };

struct ClaimOutcome {
  std::string claim;     // Claim::name
  std::string plant;
  Verdict verdict = Verdict::kNotDecidable;
  std::string verdict_text;   // the set's word, "tie", "not decidable", or "stopped at 0.85 s (track_limit)"
  std::optional<double> margin;  // > 0 passes; over seeds, the mean's
  std::optional<MeanInterval> margin_interval;  // over two seeds or more
  std::string margin_unit;    // the metric's unit for a bound; empty (relative) otherwise
  std::size_t seeds = 0;
  std::string evidence;
};

// Every claim on every plant it applies to, claims in file order, each
// claim's plants in evidence.plants order. A claim naming a controller or
// a plant that the evidence lacks gets one outcome, "not decidable", saying so.
[[nodiscard]] std::vector<ClaimOutcome> evaluate_claims(const ClaimSet& set, const ClaimEvidence& evidence);

// "+0.23", "+1.51 s", with " (95 % interval -0.1 .. +0.5)" over seeds.
[[nodiscard]] std::string margin_text(const ClaimOutcome& outcome);

}  // namespace cartpole
