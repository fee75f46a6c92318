#pragma once
// audit: which claims (app/claims.h; by default the paper's,
// assets/claims/paper.toml) survive the choices the paper leaves open
// (docs/paper-notes.md, "What the paper leaves open").
//
// Every controller the claims name (for the paper's: AFTSMC-DO and
// AFOTVSMC) is re-run on each plant under a
// documented set of plausible variants (audit_variants): the baseline (the
// project's defaults), each open choice moved one at a time to a lower and a
// higher plausible value, and a small combined grid of the two choices that
// move the verdicts most. For each claim and plant the audit reports the
// fraction of decided variants in which the claim holds, the variants that
// flip the baseline's verdict, and the claim's margin (ClaimOutcome::margin)
// across the variants.
//
// Out: OUT/audit.json (every cell and the summary) and OUT/audit.md.

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "cartpole/app/claims.h"
#include "cartpole/app/compare.h"
#include "cartpole/app/run_plan.h"

#include "cartpole/analysis/progress.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

struct AuditVariant {
  std::string choice;                  // the open choice it moves ("" for the baseline, "grid" for combined)
  std::string name;                    // e.g. "afotvsmc.a=10"
  std::vector<std::string> overrides;  // --set assignments
};

// The baseline first, then the one-at-a-time variants, then the grid.
[[nodiscard]] std::vector<AuditVariant> audit_variants();

// One claim on one plant under one variant.
struct AuditCell {
  std::string variant;
  std::string plant;
  std::string claim;
  std::string verdict;            // ClaimOutcome::verdict_text: the set's words, tie, not decidable, stopped ...
  std::optional<double> margin;   // ClaimOutcome::margin
  std::string evidence;
  Verdict kind = Verdict::kNotDecidable;
};

// A claim on a plant across the variants.
struct ClaimSurvival {
  std::string claim;
  std::string plant;
  std::string baseline_verdict;
  std::size_t holds = 0;    // variants where it is reproduced
  std::size_t decided = 0;  // variants with a verdict (a tie counts as decided, not holding)
  std::size_t variants = 0;
  std::vector<std::string> flipped_by;  // variants whose verdict differs from the baseline's
  std::optional<double> min_margin;
  std::optional<double> max_margin;
  [[nodiscard]] double fraction() const { return decided > 0 ? static_cast<double>(holds) / decided : 0.0; }
};

// Groups cells by (claim, plant) in first-seen order; `baseline` names the
// variant the flips are measured against.
[[nodiscard]] std::vector<ClaimSurvival> summarize_audit(const std::vector<AuditCell>& cells,
                                                         const std::string& baseline);

struct AuditSpec {
  RunPlan base;  // the scenario with --set applied, compiled
  std::string scenario_path;
  std::vector<std::string> plants;
  std::vector<AuditVariant> variants = audit_variants();
  ClaimSet claims;  // e.g. read_claims_file(paper_claims_path())
  // What runs under a label the claims name (app/compare.h): a registered
  // controller (`name`) or one built outside the registry (`outside`, e.g.
  // written in Python). A label not listed runs the registered controller of
  // that name, as the CLI's audit does. The variants move the paper's
  // controllers' open choices (controller.<name>.<key>): any other
  // controller runs the same in every variant.
  std::vector<CompareController> controllers;
  std::string out_dir;
  unsigned jobs = 1;
  const std::atomic<bool>* stop = nullptr;
};

// The controllers the claims name, in the order they first appear.
[[nodiscard]] std::vector<std::string> claim_controllers(const ClaimSet& claims);

// Throws InputError, before any folder exists, for what run_audit refuses:
// no plant, jobs 0, claims that name no controller, a label the claims name
// that is neither listed nor registered, a listed label the claims do not
// name, a claim on a plant not audited.
void check_audit_spec(const AuditSpec& spec);

// The number of runs run_audit makes (for its progress line).
[[nodiscard]] inline std::size_t audit_runs(const AuditSpec& spec) {
  return spec.variants.size() * spec.plants.size() * claim_controllers(spec.claims).size();
}

// Runs every variant on every plant (one run per claimed controller,
// metrics only: no trajectory is kept), writes audit.json and audit.md, returns audit.json's
// document. Throws InputError (check_audit_spec, a bad variant) before any run.
nlohmann::ordered_json run_audit(const AuditSpec& spec, ProgressLine& progress);

[[nodiscard]] std::string audit_markdown(const nlohmann::ordered_json& doc);

}  // namespace cartpole::analysis
