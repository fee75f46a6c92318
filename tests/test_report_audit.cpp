// audit: the claims against the paper's open choices. The summary logic on
// hand-made verdict tables, and a short real audit's files.
#include <nlohmann/json.hpp>
#include <filesystem>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/analysis/audit.h"
#include "cartpole/analysis/markdown.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cli_runner.h"

namespace cartpole::analysis {
namespace {

namespace fs = std::filesystem;

AuditCell cell(const std::string& variant, const std::string& claim, const std::string& verdict,
               std::optional<double> margin) {
  const Verdict kind = verdict == "reproduced"       ? Verdict::kHolds
                       : verdict == "not reproduced" ? Verdict::kFails
                       : verdict == "tie"            ? Verdict::kTie
                                                     : Verdict::kNotDecidable;
  return {variant, "exact", claim, verdict, margin, "", kind};
}

TEST(Audit, AVariantThatFlipsAClaimIsNamedAndCounted) {
  const std::vector<AuditCell> cells = {
      cell("baseline", "faster convergence", "reproduced", 0.2),
      cell("baseline", "lower control effort", "not reproduced", -0.5),
      cell("afotvsmc.a=10", "faster convergence", "reproduced", 0.1),
      cell("afotvsmc.a=10", "lower control effort", "not reproduced", -0.4),
      cell("lowpass", "faster convergence", "not reproduced", -0.05),
      cell("lowpass", "lower control effort", "tie", 0.01),
      cell("t_f=0.5", "faster convergence", "not decidable", std::nullopt),
      cell("t_f=0.5", "lower control effort", "reproduced", 0.9),
  };
  const std::vector<ClaimSurvival> s = summarize_audit(cells, "baseline");
  ASSERT_EQ(s.size(), 2u);
  EXPECT_EQ(s[0].claim, "faster convergence");
  EXPECT_EQ(s[0].baseline_verdict, "reproduced");
  EXPECT_EQ(s[0].variants, 4u);
  EXPECT_EQ(s[0].decided, 3u);  // "not decidable" is not a verdict
  EXPECT_EQ(s[0].holds, 2u);
  EXPECT_DOUBLE_EQ(s[0].fraction(), 2.0 / 3.0);
  EXPECT_EQ(s[0].flipped_by, (std::vector<std::string>{"lowpass (not reproduced)", "t_f=0.5 (not decidable)"}));
  EXPECT_DOUBLE_EQ(*s[0].min_margin, -0.05);
  EXPECT_DOUBLE_EQ(*s[0].max_margin, 0.2);
  EXPECT_EQ(s[1].holds, 1u);
  EXPECT_EQ(s[1].decided, 4u);  // a tie is decided, and does not hold
  EXPECT_EQ(s[1].flipped_by, (std::vector<std::string>{"lowpass (tie)", "t_f=0.5 (reproduced)"}));
}

TEST(Audit, EveryOpenChoiceHasAVariantAndTheBaselineComesFirst) {
  const std::vector<AuditVariant> v = audit_variants();
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v.front().name, "baseline");
  EXPECT_TRUE(v.front().overrides.empty());
  std::set<std::string> choices;
  for (const AuditVariant& a : v) choices.insert(a.choice);
  for (const char* c : {"AFOTVSMC lambda(t) rate a (8)", "AFOTVSMC fixed time t_f (4)", "AFTSMC-DO observer tau (16)",
                        "AFTSMC-DO sigma estimator (19)", "b(x) floor (regularisation)", "grid"}) {
    EXPECT_EQ(choices.count(c), 1u) << c;
  }
  // Every override is a key the schema knows.
  for (const AuditVariant& a : v) {
    Scenario s = default_scenario();
    for (const std::string& o : a.overrides) EXPECT_NO_THROW(apply_override(s, o)) << o;
  }
}

TEST(Audit, AShortAuditWritesEveryClaimForEveryPlantAndAValidTable) {
  AuditSpec spec;
  Scenario scenario = load_builtin_scenario(::cartpole::testing::kPaperScenario);
  apply_override(scenario, "sim.duration=2");
  spec.base = compile(scenario, "paper.toml");
  spec.scenario_path = "paper.toml";
  spec.plants = {"exact", "paper"};
  spec.claims = read_claims_file(paper_claims_path());
  spec.out_dir = ::cartpole::testing::fresh_dir("audit_short");
  spec.jobs = 2;
  ProgressLine progress("audit", audit_runs(spec), false);
  const nlohmann::ordered_json doc = run_audit(spec, progress);
  EXPECT_EQ(doc["status"], "complete");
  EXPECT_EQ(doc["variants"].size(), audit_variants().size());
  EXPECT_EQ(doc["cells"].size(), audit_variants().size() * 2 * 5);  // variants x plants x claims
  ASSERT_EQ(doc["claims"].size(), 10u);
  for (const auto& c : doc["claims"]) {
    EXPECT_EQ(c["variants"], audit_variants().size());
    EXPECT_LE(c["holds"].get<std::size_t>(), c["decided"].get<std::size_t>());
  }
  EXPECT_TRUE(fs::exists(spec.out_dir + "/audit.json"));
  const std::string md = read_file(spec.out_dir + "/audit.md");
  EXPECT_TRUE(md_table_problems(md).empty());
  EXPECT_NE(md.find("| lower control effort | exact |"), std::string::npos) << md;
}

TEST(Audit, TheCommandRefusesAnUnknownPlantBeforeRunning) {
  const std::string out = ::cartpole::testing::fresh_dir("audit_bad_plant") + "/a";
  const auto r = ::cartpole::testing::run_cli({"audit", ::cartpole::testing::kPaperScenario, "--plants", "exact,nope", "--out", out});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(Audit, AUsersClaimsFileIsAuditedAndABadOneRefusedBeforeRunning) {
  const std::string dir = ::cartpole::testing::fresh_dir("audit_claims");
  fs::create_directories(dir);
  const std::string bad = dir + "/bad.toml";
  write_file_atomically(bad, "[[claim]]\nname = \"x\"\ncontroller = \"lqr\"\nmetric = \"speed\"\nbelow = 1\n");
  auto r = ::cartpole::testing::run_cli({"audit", ::cartpole::testing::kPaperScenario, "--plants", "exact", "--claims",
                                         bad, "--out", dir + "/a"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.toml: claim 1 (\"x\"): metric: \"speed\" is not a metric (allowed: "), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/a"));
  // A plant the audit does not run is refused the same way.
  const std::string elsewhere = dir + "/elsewhere.toml";
  write_file_atomically(elsewhere, "[[claim]]\nname = \"b\"\ncontroller = \"lqr\"\nmetric = \"iae\"\nbelow = 1\n"
                                   "plant = \"bullet\"\n");
  r = ::cartpole::testing::run_cli({"audit", ::cartpole::testing::kPaperScenario, "--plants", "exact", "--claims",
                                    elsewhere, "--out", dir + "/b"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("plant: \"bullet\" is not one of the plants compared (allowed: exact)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/b"));

  const std::string mine = dir + "/mine.toml";
  write_file_atomically(mine, "[[claim]]\nname = \"PID tracks better than SMC\"\nmetric = \"iae\"\n"
                              "better = \"pid\"\nthan = \"smc\"\n");
  r = ::cartpole::testing::run_cli({"audit", ::cartpole::testing::kPaperScenario, "--plants", "exact", "--claims", mine,
                                    "--set", "sim.duration=1", "--jobs", "2", "--out", dir + "/c"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::ordered_json::parse(read_file(dir + "/c/audit.json"));
  EXPECT_EQ(doc["controllers"], (std::vector<std::string>{"pid", "smc"}));
  ASSERT_EQ(doc["claims"].size(), 1u);
  EXPECT_EQ(doc["claims"][0]["claim"], "PID tracks better than SMC");
  EXPECT_EQ(doc["claims"][0]["variants"], audit_variants().size());
  const std::string md = read_file(dir + "/c/audit.md");
  EXPECT_NE(md.find("| PID tracks better than SMC | exact |"), std::string::npos) << md;
}

// The issue's acceptance: three claims of one's own over ten seeds give
// three verdicts with margins in report.md; bad claims or seeds write nothing.
TEST(CompareClaims, ThreeOwnClaimsOverTenSeedsGiveThreeVerdictsWithMargins) {
  const std::string dir = ::cartpole::testing::fresh_dir("compare_claims");
  fs::create_directories(dir);
  const std::string mine = dir + "/mine.toml";
  write_file_atomically(mine, R"(title = "My claims"
[[claim]]
name = "PID settles within 1 s"
controller = "pid"
metric = "settling_time"
below = 1.0
[[claim]]
name = "PID tracks better than SMC"
metric = "iae"
better = "pid"
than = "smc"
[[claim]]
name = "SMC keeps its peak force under 100 N"
controller = "smc"
metric = "max_abs_u"
below = 100
)");
  const std::vector<std::string> base = {"compare", ::cartpole::testing::kPaperScenario, "--controllers", "pid,smc",
                                         "--plants", "exact", "--set", "sim.duration=1.5"};
  auto with = [&base](std::vector<std::string> more) {
    std::vector<std::string> args = base;
    args.insert(args.end(), more.begin(), more.end());
    return ::cartpole::testing::run_cli(args);
  };
  // Refused before any folder: a bad claims file, a controller not compared, a bad seed count.
  const std::string bad = dir + "/bad.toml";
  write_file_atomically(bad, "[[claim]]\nname = \"x\"\nmetric = \"iae\"\nbetter = \"pid\"\nthan = \"pid\"\n");
  auto r = with({"--claims", bad, "--out", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("bad.toml: claim 1 (\"x\"): than: names the same controller as better"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
  write_file_atomically(bad, "[[claim]]\nname = \"x\"\nmetric = \"iae\"\nbetter = \"pid\"\nthan = \"lqr\"\n");
  r = with({"--claims", bad, "--out", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("than: \"lqr\" is not one of the controllers compared (allowed: pid, smc)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bad"));
  r = with({"--seeds", "0", "--out", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--seeds = 0: must be in [1, 1000]"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bad"));

  r = with({"--claims", mine, "--seeds", "10", "--out", dir + "/c"});
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.err;
  const std::string md = read_file(dir + "/c/report.md");
  EXPECT_NE(md.find("## My claims"), std::string::npos) << md;
  EXPECT_NE(md.find("Over 10 seeds"), std::string::npos) << md;
  for (const char* name : {"- PID settles within 1 s: **", "- PID tracks better than SMC: **",
                           "- SMC keeps its peak force under 100 N: **"}) {
    const std::size_t at = md.find(name);
    ASSERT_NE(at, std::string::npos) << name << "\n" << md;
    const std::string line = md.substr(at, md.find('\n', at) - at);
    EXPECT_NE(line.find("95 % interval"), std::string::npos) << line;
    EXPECT_NE(line.find("over 10 seeds"), std::string::npos) << line;
  }
  // Ten seeds per run: seed k's folders under seeds/<k>/, their seeds k apart.
  EXPECT_TRUE(fs::exists(dir + "/c/pid-exact/summary.json"));
  EXPECT_TRUE(fs::exists(dir + "/c/seeds/9/smc-exact/summary.json"));
  const auto doc = nlohmann::ordered_json::parse(read_file(dir + "/c/compare.json"));
  EXPECT_EQ(doc["seeds"], 10);
  ASSERT_EQ(doc["runs"][0]["seeds"].size(), 10u);
  EXPECT_EQ(doc["runs"][0]["seeds"][3]["disturbance_seed"], 3);
  EXPECT_TRUE(doc["runs"][0]["statistics"]["iae"]["ci95_lo"].is_number());
  EXPECT_EQ(doc["claims"]["verdicts"].size(), 3u);
  const std::string compare_md = read_file(dir + "/c/compare.md");
  EXPECT_NE(compare_md.find("## Over 10 seeds"), std::string::npos) << compare_md;
  EXPECT_NE(compare_md.find("| iae [rad s] |"), std::string::npos) << compare_md;
}

}  // namespace
}  // namespace cartpole::analysis
