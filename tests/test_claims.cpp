// Claims files: parsing and every refusal; bound, comparison and estimation
// verdicts against hand-computed metric values; intervals over seeds;
// stopped and fallen runs; the paper's claims as the shipped file.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/app/claims.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/base/errors.h"

namespace cartpole {
namespace {

const std::string kPaperClaims = std::string(CARTPOLE_ASSET_DIR) + "/claims/paper.toml";

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The one-line message a claims text is refused with ("" if accepted).
std::string refusal(const std::string& text) {
  try {
    (void)parse_claims(text, "mine.toml");
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_EQ(m.rfind("mine.toml", 0), 0u) << m;
    return m;
  }
  return {};
}

ClaimSeed seed(std::vector<std::pair<MetricId, double>> values, const std::string& status = "ok") {
  ClaimSeed s;
  s.status = status;
  for (const auto& [id, v] : values) s.metrics.set(id, v);
  return s;
}

ClaimRun run(const std::string& controller, std::vector<ClaimSeed> seeds, const std::string& plant = "exact") {
  return {controller, plant, std::move(seeds)};
}

ClaimOutcome one(const std::string& claims_text, const std::vector<ClaimRun>& runs) {
  ClaimEvidence e;
  e.plants = {"exact"};
  e.runs = runs;
  const std::vector<ClaimOutcome> out = evaluate_claims(parse_claims(claims_text, "mine.toml"), e);
  EXPECT_EQ(out.size(), 1u);
  return out.front();
}

constexpr const char* kThreeClaims = R"(
title = "My claims"
[[claim]]
name = "LQR settles within 2 s"
controller = "lqr"
metric = "settling_time"
below = 2.0

[[claim]]
name = "LQR tracks 10 % better than SMC"
metric = "iae"
better = "lqr"
than = "smc"
by = 0.1
plant = "exact"

[[claim]]
name = "SMC keeps a track margin"
controller = "smc"
metric = "track_margin"
above = 0
)";

TEST(ClaimsFile, ReadsBoundsComparisonsAndTheEstimationCheck) {
  const ClaimSet set = parse_claims(kThreeClaims, "mine.toml");
  EXPECT_EQ(set.title, "My claims");
  EXPECT_EQ(set.holds, "holds");
  ASSERT_EQ(set.claims.size(), 3u);
  EXPECT_EQ(set.claims[0].kind, ClaimKind::kBound);
  EXPECT_EQ(set.claims[0].metrics, std::vector<MetricId>{MetricId::kSettlingTime});
  EXPECT_EQ(set.claims[0].below, 2.0);
  EXPECT_FALSE(set.claims[0].above.has_value());
  EXPECT_EQ(set.claims[1].kind, ClaimKind::kComparison);
  EXPECT_EQ(set.claims[1].better, "lqr");
  EXPECT_EQ(set.claims[1].than, "smc");
  EXPECT_DOUBLE_EQ(set.claims[1].by, 0.1);
  EXPECT_EQ(set.claims[1].plant, "exact");
  EXPECT_EQ(set.claims[2].above, 0.0);  // an integer is a number

  const ClaimSet paper = read_claims_file(kPaperClaims);
  ASSERT_EQ(paper.claims.size(), 5u);
  EXPECT_EQ(paper.holds, "reproduced");
  EXPECT_EQ(paper.claims[3].metrics.size(), 3u);  // effort: energy, total variation, peak
  EXPECT_EQ(paper.claims[4].kind, ClaimKind::kEstimation);
  EXPECT_DOUBLE_EQ(paper.claims[4].floor_factor, 1.5);
}

TEST(ClaimsFile, RefusesEveryBadFileWithOneLineNamingClaimAndKey) {
  const std::string bound = "[[claim]]\nname = \"b\"\ncontroller = \"lqr\"\nmetric = \"iae\"\n";
  EXPECT_TRUE(contains(refusal("[[claim]\n"), "TOML syntax error"));
  EXPECT_TRUE(contains(refusal("title = \"x\"\n"), "no [[claim]] tables"));
  EXPECT_TRUE(contains(refusal("colour = 1\n" + bound + "below = 1\n"), "colour: not a key of a claims file"));
  EXPECT_TRUE(contains(refusal("title = 3\n" + bound + "below = 1\n"), "title: must be a string"));
  EXPECT_TRUE(contains(refusal("claim = [1]\n"), "claim 1: must be a [[claim]] table"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nmetric = \"iae\"\n"), "claim 1: name: missing"));
  EXPECT_TRUE(contains(refusal(bound + "below = 1\n" + bound + "below = 2\n"), "claim 2: name: \"b\" is used twice"));
  // An unknown metric: the allowed keys, all of them.
  const std::string metric = refusal("[[claim]]\nname = \"m\"\ncontroller = \"lqr\"\nmetric = \"speed\"\nbelow = 1\n");
  EXPECT_TRUE(contains(metric, "claim 1 (\"m\"): metric: \"speed\" is not a metric (allowed: iae, ise, itae,")) << metric;
  EXPECT_TRUE(contains(metric, "upright_fraction)")) << metric;
  EXPECT_TRUE(contains(refusal(bound), "a bound takes exactly one of below and above"));
  EXPECT_TRUE(contains(refusal(bound + "below = 1\nabove = 0\n"), "exactly one of below and above"));
  EXPECT_TRUE(contains(refusal(bound + "below = \"low\"\n"), "below: must be a number"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nname = \"l\"\ncontroller = \"lqr\"\nmetric = [\"iae\"]\nbelow = 1\n"),
                       "a bound takes one metric, not a list"));
  EXPECT_TRUE(contains(refusal(bound + "below = 1\nby = 0.1\n"),
                       "claim 1 (\"b\"): by: not a key of a bound claim (allowed: name, plant, controller, metric, "
                       "below, above)"));
  const std::string cmp = "[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\n";
  EXPECT_TRUE(contains(refusal(cmp), "claim 1 (\"c\"): than: missing"));
  EXPECT_TRUE(contains(refusal(cmp + "than = \"lqr\"\n"), "than: names the same controller as better"));
  EXPECT_TRUE(contains(refusal(cmp + "than = \"smc\"\nby = 1.5\n"), "by: must be a number in [0, 1)"));
  EXPECT_TRUE(contains(refusal(cmp + "than = \"smc\"\ntie = -0.1\n"), "tie: must be a number in [0, 1)"));
  EXPECT_TRUE(contains(refusal(cmp + "than = \"smc\"\nbelow = 1\n"), "below: not a key of a comparison claim"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nname = \"c\"\nmetric = []\nbetter = \"a\"\nthan = \"b\"\n"), "an empty list"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nname = \"e\"\ncheck = \"speed\"\ncontroller = \"x\"\n"),
                       "check: \"speed\" is not a check (allowed: estimation)"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nname = \"n\"\nmetric = \"iae\"\n"), "controller: missing: a claim is a bound"));
  EXPECT_TRUE(contains(refusal("[[claim]]\nname = \"\"\n"), "name: must be a non-empty string"));

  // Against the comparison: every name it uses must be compared.
  const ClaimSet set = parse_claims(kThreeClaims, "mine.toml");
  EXPECT_NO_THROW(check_claims_against(set, {"lqr", "smc"}, {"exact", "bullet"}));
  try {
    check_claims_against(set, {"lqr", "pid"}, {"exact"});
    ADD_FAILURE() << "smc is not compared";
  } catch (const InputError& e) {
    EXPECT_TRUE(contains(e.what(), "mine.toml: claim 2 (\"LQR tracks 10 % better than SMC\"): than: \"smc\" is not one "
                                   "of the controllers compared (allowed: lqr, pid)")) << e.what();
  }
  EXPECT_THROW(check_claims_against(set, {"lqr", "smc"}, {"bullet"}), InputError);  // plant = "exact"
}

TEST(Claims, ABoundAgainstHandComputedValues) {
  const std::string text = "[[claim]]\nname = \"b\"\ncontroller = \"lqr\"\nmetric = \"settling_time\"\nbelow = 2.0\n";
  ClaimOutcome o = one(text, {run("lqr", {seed({{MetricId::kSettlingTime, 0.49}})})});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_EQ(o.verdict_text, "holds");
  EXPECT_DOUBLE_EQ(*o.margin, 2.0 - 0.49);  // in the metric's unit
  EXPECT_EQ(o.margin_unit, "s");
  EXPECT_EQ(margin_text(o), "+1.51 s");
  EXPECT_TRUE(contains(o.evidence, "settling_time of LQR: 0.49 s, criterion < 2 s")) << o.evidence;
  o = one(text, {run("lqr", {seed({{MetricId::kSettlingTime, 2.5}})})});
  EXPECT_EQ(o.verdict, Verdict::kFails);
  EXPECT_DOUBLE_EQ(*o.margin, -0.5);
  // Never settled (null on a run that lasted its duration): infinitely late.
  o = one(text, {run("lqr", {seed({})})});
  EXPECT_EQ(o.verdict, Verdict::kFails);
  EXPECT_TRUE(contains(o.evidence, "never")) << o.evidence;
  // above: higher passes.
  o = one("[[claim]]\nname = \"u\"\ncontroller = \"lqr\"\nmetric = \"upright_fraction\"\nabove = 0.9\n",
          {run("lqr", {seed({{MetricId::kUprightFraction, 0.95}})})});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_NEAR(*o.margin, 0.05, 1e-12);
  // A metric that does not apply: not decidable.
  o = one("[[claim]]\nname = \"x\"\ncontroller = \"lqr\"\nmetric = \"max_abs_x\"\nbelow = 1\n", {run("lqr", {seed({})})});
  EXPECT_EQ(o.verdict, Verdict::kNotDecidable);
}

TEST(Claims, AComparisonAgainstHandComputedValues) {
  const std::string text = "[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\nthan = \"smc\"\nby = 0.1\n";
  // IAE 0.4 vs 0.5: advantage (0.5 - 0.4) / 0.5 = 0.2, 0.1 beyond the 10 % asked.
  const std::vector<ClaimRun> runs = {run("lqr", {seed({{MetricId::kIae, 0.4}})}),
                                      run("smc", {seed({{MetricId::kIae, 0.5}})})};
  ClaimOutcome o = one(text, runs);
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_NEAR(*o.margin, 0.1, 1e-12);
  EXPECT_EQ(o.margin_unit, "");
  EXPECT_TRUE(contains(o.evidence, "iae: LQR 0.4 rad s vs SMC 0.5 rad s")) << o.evidence;
  // Asking for 25 %: fails by 0.05.
  o = one("[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\nthan = \"smc\"\nby = 0.25\n", runs);
  EXPECT_EQ(o.verdict, Verdict::kFails);
  EXPECT_NEAR(*o.margin, -0.05, 1e-12);
  // Higher is better for the upright fraction: 0.9 vs 0.6 is an advantage of 0.3 / 0.9.
  o = one("[[claim]]\nname = \"u\"\nmetric = \"upright_fraction\"\nbetter = \"lqr\"\nthan = \"smc\"\n",
          {run("lqr", {seed({{MetricId::kUprightFraction, 0.9}})}), run("smc", {seed({{MetricId::kUprightFraction, 0.6}})})});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_NEAR(*o.margin, 0.3 / 0.9, 1e-12);
}

TEST(Claims, AStoppedOrFallenRunNeverPasses) {
  const std::string bound = "[[claim]]\nname = \"b\"\ncontroller = \"lqr\"\nmetric = \"iae\"\nbelow = 10\n";
  ClaimSeed stopped = seed({{MetricId::kIae, 0.01}}, "track_limit");  // a tiny IAE over the 0.85 s it ran
  stopped.stopped_at = 0.85;
  ClaimOutcome o = one(bound, {run("lqr", {stopped})});
  EXPECT_EQ(o.verdict, Verdict::kStopped);
  EXPECT_EQ(o.verdict_text, "stopped at 0.85 s (track_limit)");
  EXPECT_FALSE(o.margin.has_value());
  const ClaimSeed fell = seed({{MetricId::kIae, 0.01}, {MetricId::kTimeToFall, 1.25}}, "fell");
  o = one(bound, {run("lqr", {fell})});
  EXPECT_EQ(o.verdict, Verdict::kStopped);
  EXPECT_EQ(o.verdict_text, "fell at 1.25 s");
  // A comparison: the stopped run as `better` is not a pass; as `than` it loses to a completed run.
  const std::string cmp = "[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\nthan = \"smc\"\n";
  const ClaimSeed done = seed({{MetricId::kIae, 3.0}});
  EXPECT_EQ(one(cmp, {run("lqr", {stopped}), run("smc", {done})}).verdict, Verdict::kStopped);
  o = one(cmp, {run("lqr", {done}), run("smc", {stopped})});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_DOUBLE_EQ(*o.margin, 1.0);
  EXPECT_TRUE(contains(o.evidence, "SMC stopped at 0.85 s (track_limit)")) << o.evidence;
  // Over seeds: one stopped seed is enough, and the verdict says which.
  o = one(bound, {run("lqr", {done, stopped, done})});
  EXPECT_EQ(o.verdict_text, "stopped at 0.85 s (track_limit) on seed 1 of 3");
}

TEST(Claims, OverSeedsAClaimHoldsOnlyWhenItsIntervalSupportsIt) {
  const std::string bound = "[[claim]]\nname = \"b\"\ncontroller = \"lqr\"\nmetric = \"settling_time\"\nbelow = 2.0\n";
  // {1.5, 1.6, 1.7, 1.8, 1.9}: mean 1.7, s = 0.1581, t(0.975, 4) = 2.7764: 95 % interval 1.7 -/+ 0.1963.
  std::vector<ClaimSeed> tight;
  for (double v : {1.5, 1.6, 1.7, 1.8, 1.9}) tight.push_back(seed({{MetricId::kSettlingTime, v}}));
  ClaimOutcome o = one(bound, {run("lqr", tight)});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_EQ(o.seeds, 5u);
  EXPECT_NEAR(*o.margin, 0.3, 1e-12);
  ASSERT_TRUE(o.margin_interval.has_value());
  EXPECT_NEAR(o.margin_interval->lo, 0.3 - 0.19632, 1e-4);
  EXPECT_NEAR(o.margin_interval->hi, 0.3 + 0.19632, 1e-4);
  EXPECT_TRUE(contains(margin_text(o), "95 % interval")) << margin_text(o);
  // The same mean with a wide spread: every seed but one under 2 s, yet the interval straddles 2 s.
  std::vector<ClaimSeed> wide;
  for (double v : {0.5, 1.0, 1.5, 1.7, 3.8}) wide.push_back(seed({{MetricId::kSettlingTime, v}}));
  o = one(bound, {run("lqr", wide)});
  EXPECT_EQ(o.verdict, Verdict::kNotDecidable);
  EXPECT_NEAR(*o.margin, 2.0 - 1.7, 1e-12);
  EXPECT_TRUE(contains(o.evidence, "straddles")) << o.evidence;
  // A comparison on the per-seed advantages (paired by seed): 0.2, 0.25, 0.3 -> mean 0.25, s 0.05,
  // t(0.975, 2) = 4.3027: interval 0.25 -/+ 0.1242, above by = 0.1: holds.
  const std::string cmp = "[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\nthan = \"smc\"\nby = 0.1\n";
  std::vector<ClaimSeed> a, b;
  for (double adv : {0.2, 0.25, 0.3}) {
    a.push_back(seed({{MetricId::kIae, 1.0 - adv}}));
    b.push_back(seed({{MetricId::kIae, 1.0}}));
  }
  o = one(cmp, {run("lqr", a), run("smc", b)});
  EXPECT_EQ(o.verdict, Verdict::kHolds);
  EXPECT_NEAR(*o.margin, 0.15, 1e-12);
  EXPECT_NEAR(o.margin_interval->lo, 0.15 - 0.12421, 1e-4);
  // Asking for 20 %: the mean passes (0.25) but the interval (0.126 .. 0.374) does not: not decidable.
  o = one("[[claim]]\nname = \"c\"\nmetric = \"iae\"\nbetter = \"lqr\"\nthan = \"smc\"\nby = 0.2\n",
          {run("lqr", a), run("smc", b)});
  EXPECT_EQ(o.verdict, Verdict::kNotDecidable);
  EXPECT_GT(*o.margin, 0.0);
}

// The paper's claims (the shipped file) keep the checks of their own tests:
// the 5 % tie, neither settled a tie, effort on three measures, estimation
// against the noise floor, a stopped run losing.
TEST(Claims, ThePaperClaimsFileKeepsThePaperRules) {
  const ClaimSet paper = read_claims_file(kPaperClaims);
  const auto evaluate = [&paper](const ClaimSeed& a, const ClaimSeed& b, std::optional<double> floor = std::nullopt) {
    ClaimEvidence e;
    e.plants = {"exact"};
    e.runs = {run("aftsmc-do", {a}), run("afotvsmc", {b})};
    e.estimation_floor = floor;
    return evaluate_claims(paper, e);
  };
  using M = MetricId;
  // 3 % apart on the settling time: a tie; 50 % on the tail error, 20 % on IAE: reproduced.
  auto v = evaluate(seed({{M::kSettlingTime, 1.00}, {M::kRmsE1Tail, 1e-3}, {M::kIae, 0.4}}),
                    seed({{M::kSettlingTime, 1.03}, {M::kRmsE1Tail, 2e-3}, {M::kIae, 0.5}}));
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0].verdict_text, "tie");
  EXPECT_TRUE(contains(v[0].evidence, "within 5 %: a tie")) << v[0].evidence;
  EXPECT_EQ(v[1].verdict_text, "reproduced");
  EXPECT_EQ(v[2].verdict_text, "reproduced");
  // Neither settled: a tie, not a loss.
  v = evaluate(seed({}), seed({}));
  EXPECT_EQ(v[0].verdict_text, "tie");
  EXPECT_TRUE(contains(v[0].evidence, "neither settled")) << v[0].evidence;
  // Effort: lower energy and peak but 4.7x rougher is not lower effort.
  const ClaimSeed base = seed({{M::kUEnergy, 100.0}, {M::kUTotalVariation, 50.0}, {M::kMaxAbsU, 20.0}});
  v = evaluate(seed({{M::kUEnergy, 80.0}, {M::kUTotalVariation, 235.0}, {M::kMaxAbsU, 15.0}}), base);
  EXPECT_EQ(v[3].verdict_text, "not reproduced") << v[3].evidence;
  EXPECT_TRUE(contains(v[3].evidence, "u_total_variation: AFTSMC-DO 235 N vs AFOTVSMC 50 N")) << v[3].evidence;
  EXPECT_NEAR(*v[3].margin, (50.0 - 235.0) / 235.0, 1e-12);  // the least of the three
  // Lower energy, the rest tied: lower effort; all tied: a tie.
  EXPECT_EQ(evaluate(seed({{M::kUEnergy, 80.0}, {M::kUTotalVariation, 51.0}, {M::kMaxAbsU, 20.0}}), base)[3].verdict_text,
            "reproduced");
  EXPECT_EQ(evaluate(seed({{M::kUEnergy, 101.0}, {M::kUTotalVariation, 49.0}, {M::kMaxAbsU, 20.5}}), base)[3].verdict_text,
            "tie");
  // Estimation against the lumped Delta and the noise floor 1/sqrt(12) = 0.2887:
  // 0.33 / 1.2 = 0.275 > 0.2, but 0.33 / 0.2887 = 1.14 x the floor: reproduced.
  const double floor = 1.0 / std::sqrt(12.0);
  ClaimSeed est = seed({{M::kLumpedDeltaRmsError, 0.33}});
  est.lumped_rms = 1.2;
  v = evaluate(est, base, floor);
  EXPECT_EQ(v[4].verdict_text, "reproduced") << v[4].evidence;
  EXPECT_TRUE(contains(v[4].evidence, "error = 1.14 x floor")) << v[4].evidence;
  EXPECT_NEAR(*v[4].margin, std::min(1.0 - 0.33 / floor / 1.5, 1.0 - 0.275), 1e-12);
  est.metrics.set(M::kLumpedDeltaRmsError, 3.0 * floor);  // 3x the floor
  EXPECT_EQ(evaluate(est, base, floor)[4].verdict_text, "not reproduced");
  // An estimate of zero on a pure-noise Delta is not an estimate.
  est.lumped_rms = floor;
  est.metrics.set(M::kLumpedDeltaRmsError, floor);
  EXPECT_EQ(evaluate(est, base, floor)[4].verdict_text, "not reproduced");
  // No unpredictable term: the ratio to RMS(Delta) decides, 0.15 <= 0.2.
  est.lumped_rms = 1.0;
  est.metrics.set(M::kLumpedDeltaRmsError, 0.15);
  v = evaluate(est, base);
  EXPECT_EQ(v[4].verdict_text, "reproduced") << v[4].evidence;
  EXPECT_TRUE(contains(v[4].evidence, "criterion <= 0.2")) << v[4].evidence;
  EXPECT_NEAR(*v[4].margin, 1.0 - 0.15 / 0.2, 1e-12);
  // Without a lumped error the injected Delta's is used.
  ClaimSeed injected = seed({{M::kDeltaRmsError, 0.05}});
  injected.delta_rms = 0.5;
  EXPECT_EQ(evaluate(injected, base)[4].verdict_text, "reproduced");
  // AFTSMC-DO diverged: nothing of it is reproduced.
  ClaimSeed diverged = seed({{M::kIae, 0.1}, {M::kLumpedDeltaRmsError, 0.01}}, "diverged");
  diverged.stopped_at = 1.5;
  diverged.lumped_rms = 1.0;
  for (const ClaimOutcome& o : evaluate(diverged, base)) {
    EXPECT_EQ(o.verdict, Verdict::kStopped) << o.claim;
    EXPECT_EQ(o.verdict_text, "stopped at 1.5 s (diverged)");
  }
}

}  // namespace
}  // namespace cartpole
