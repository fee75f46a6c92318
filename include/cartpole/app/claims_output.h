#pragma once
// The claims of a comparison as its files show them, and which claims a
// comparison judges by default.
//
// compare.json "claims": {"title", "seeds", "verdicts": {NAME: [one object
// per plant: plant, verdict, margin, margin_unit, interval (null with one
// seed), evidence]}}, under each claim's name. compare.md and report.md:
// a section with the set's title and description, one list per plant,
// each line "name: **verdict**, margin M (evidence)". A comparison without
// claims has no claims section at all.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cartpole/app/claims.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole {

// The paper's claims file, assets/claims/paper.toml.
[[nodiscard]] std::string paper_claims_path();
// The claims a comparison judges without --claims: the paper's for the
// paper's scenario (its reference (34) and disturbance (33), with both
// AFTSMC-DO and AFOTVSMC compared), else none.
[[nodiscard]] std::optional<ClaimSet> default_claims(const Scenario& scenario,
                                                     const std::vector<std::string>& controllers);

// One seed of a run as the claims read it: its status, metrics and the RMS
// of the injected and lumped Delta over t >= 1 s, read a block at a time
// from its trajectory.csv (none when the file has no such rows).
[[nodiscard]] ClaimSeed claim_seed(const RunOutcome& run, const std::string& trajectory_csv);
// The same without the Delta RMS.
[[nodiscard]] ClaimSeed claim_seed(const RunOutcome& run);

// The floor of the estimation claim for a scenario: rand_scale / sqrt(12),
// the std of the held rand(1) term, for the paper's disturbance (33), else none.
[[nodiscard]] std::optional<double> estimation_floor(const Scenario& scenario);

[[nodiscard]] nlohmann::ordered_json claims_json(const ClaimSet& set, const std::vector<ClaimOutcome>& outcomes);
// A claims section as compare.md and report.md print it: from the claims a
// comparison just judged, or read back from compare.json "claims".
struct ClaimLine {
  std::string claim;  // Claim::name
  std::string plant;
  std::string verdict;                // ClaimOutcome::verdict_text
  std::optional<std::string> margin;  // margin_text; none without a finite margin
  std::string evidence;
};
struct ClaimsSection {
  std::string title = "Claims";
  std::string description;
  std::size_t seeds = 1;
  std::vector<ClaimLine> lines;  // claims in file order, each claim's plants in report order
};
[[nodiscard]] ClaimsSection claims_section(const ClaimSet& set, const std::vector<ClaimOutcome>& outcomes);
// Throws nlohmann::json::exception for a malformed "claims".
[[nodiscard]] ClaimsSection claims_section(const nlohmann::ordered_json& claims);

// `plant_title` names a plant in the per-plant headings ("the exact model").
[[nodiscard]] std::string claims_markdown(const ClaimsSection& section,
                                          const std::function<std::string(const std::string&)>& plant_title);

}  // namespace cartpole
