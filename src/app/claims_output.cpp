#include "cartpole/app/claims_output.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cartpole/app/claims_file.h"
#include "cartpole/sim/metric_table.h"
#include "cartpole/sim/trajectory_csv_reader.h"

namespace cartpole {

namespace {

nlohmann::ordered_json optional_number(const std::optional<double>& v) {
  return v && std::isfinite(*v) ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

}  // namespace

std::string paper_claims_path() { return std::string(CARTPOLE_ASSET_DIR) + "/claims/paper.toml"; }

std::optional<ClaimSet> default_claims(const Scenario& scenario, const std::vector<std::string>& controllers) {
  const auto has = [&controllers](const char* c) {
    return std::find(controllers.begin(), controllers.end(), c) != controllers.end();
  };
  if (scenario.reference.name != "paper" || scenario.disturbance.name != "paper") return std::nullopt;
  if (!has("aftsmc-do") || !has("afotvsmc")) return std::nullopt;
  return read_claims_file(paper_claims_path());
}

ClaimSeed claim_seed(const RunOutcome& run) {
  ClaimSeed s;
  s.status = std::string(to_string(run.result.status));
  s.stopped_at = run.result.stopped_at;
  s.metrics = RecordedMetrics(run.metrics);
  return s;
}

std::optional<double> estimation_floor(const Scenario& scenario) {
  if (scenario.disturbance.name != "paper") return std::nullopt;
  return std::abs(scenario.selected_disturbance_params().get<PaperDisturbanceParams>().rand_scale) / std::sqrt(12.0);
}

ClaimSeed claim_seed(const RunOutcome& run, const std::string& trajectory_csv) {
  ClaimSeed s = claim_seed(run);
  double injected = 0.0, lumped = 0.0;
  std::size_t n_injected = 0, n_lumped = 0;
  TrajectoryCsvReader reader(trajectory_csv);  // a block at a time: no whole trajectory in memory
  Trajectory block = reader.make_block();
  while (const std::size_t rows = reader.read(block, kCsvBlockRows)) {
    for (std::size_t k = 0; k < rows; ++k) {
      if (block.get(k, Column::kT) < 1.0) continue;  // the window of delta_rms_error
      const double d = block.get(k, Column::kDelta);
      const double l = block.get(k, Column::kDeltaLumped);
      if (!std::isnan(d)) {
        injected += d * d;
        ++n_injected;
      }
      if (!std::isnan(l)) {
        lumped += l * l;
        ++n_lumped;
      }
    }
  }
  if (n_injected > 0) s.delta_rms = std::sqrt(injected / static_cast<double>(n_injected));
  if (n_lumped > 0) s.lumped_rms = std::sqrt(lumped / static_cast<double>(n_lumped));
  return s;
}

nlohmann::ordered_json claims_json(const ClaimSet& set, const std::vector<ClaimOutcome>& outcomes) {
  nlohmann::ordered_json j;
  j["title"] = set.title;
  j["description"] = set.description;
  j["file"] = set.source;
  j["seeds"] = outcomes.empty() ? 0 : outcomes.front().seeds;
  nlohmann::ordered_json verdicts = nlohmann::ordered_json::object();
  for (const ClaimOutcome& o : outcomes) {
    nlohmann::ordered_json one;
    one["plant"] = o.plant;
    one["verdict"] = o.verdict_text;
    one["margin"] = optional_number(o.margin);
    one["margin_unit"] = o.margin_unit;
    one["interval"] = o.margin_interval ? nlohmann::ordered_json{{"level", o.margin_interval->level},
                                                                 {"lo", optional_number(o.margin_interval->lo)},
                                                                 {"hi", optional_number(o.margin_interval->hi)}}
                                        : nlohmann::ordered_json(nullptr);
    one["margin_text"] = margin_text(o);
    one["seeds"] = o.seeds;
    one["evidence"] = o.evidence;
    if (!verdicts.contains(o.claim)) verdicts[o.claim] = nlohmann::ordered_json::array();
    verdicts[o.claim].push_back(std::move(one));
  }
  j["verdicts"] = std::move(verdicts);
  return j;
}

ClaimsSection claims_section(const ClaimSet& set, const std::vector<ClaimOutcome>& outcomes) {
  ClaimsSection section;
  section.title = set.title;
  section.description = set.description;
  section.seeds = outcomes.empty() ? 0 : outcomes.front().seeds;
  for (const ClaimOutcome& o : outcomes) {
    ClaimLine line{o.claim, o.plant, o.verdict_text, std::nullopt, o.evidence};
    if (o.margin && std::isfinite(*o.margin)) line.margin = margin_text(o);
    section.lines.push_back(std::move(line));
  }
  return section;
}

ClaimsSection claims_section(const nlohmann::ordered_json& claims) {
  ClaimsSection section;
  section.title = claims.value("title", std::string("Claims"));
  section.description = claims.value("description", std::string());
  section.seeds = claims.value("seeds", std::size_t{1});
  for (const auto& [name, list] : claims.at("verdicts").items()) {
    for (const auto& v : list) {
      ClaimLine line{name, v.at("plant").get<std::string>(), v.at("verdict").get<std::string>(), std::nullopt,
                     v.at("evidence").get<std::string>()};
      if (v.contains("margin") && v["margin"].is_number()) line.margin = v.at("margin_text").get<std::string>();
      section.lines.push_back(std::move(line));
    }
  }
  return section;
}

std::string claims_markdown(const ClaimsSection& section,
                            const std::function<std::string(const std::string&)>& plant_title) {
  std::ostringstream md;
  md << "## " << section.title << "\n\n";
  if (!section.description.empty()) md << section.description << "\n\n";
  if (section.seeds > 1) {
    md << "Over " << section.seeds << " seeds: each claim is judged on the 95 % Student-t interval of the mean of its "
          "per-seed values (a bound) or advantages (a comparison); it holds only when the whole interval passes "
          "(docs/claims.md).\n\n";
  }
  std::vector<std::string> plants;
  for (const ClaimLine& line : section.lines) {
    if (std::find(plants.begin(), plants.end(), line.plant) == plants.end()) plants.push_back(line.plant);
  }
  for (const std::string& plant : plants) {
    md << "### On the " << plant_title(plant) << "\n\n";
    for (const ClaimLine& line : section.lines) {
      if (line.plant != plant) continue;
      md << "- " << line.claim << ": **" << line.verdict << "**";
      if (line.margin) md << ", margin " << *line.margin;
      md << " (" << line.evidence << ")\n";
    }
    md << '\n';
  }
  return md.str();
}

}  // namespace cartpole
