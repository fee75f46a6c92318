#include "cartpole/analysis/audit.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <algorithm>
#include <map>
#include <sstream>
#include <utility>

#include "cartpole/analysis/markdown.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/sim/metric_table.h"
#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"

namespace cartpole::analysis {

namespace {

constexpr const char* kBaselineVariant = "baseline";

// RMS of the injected and the lumped Delta over t >= 1 s (the window of
// delta_rms_error), from the rows as they stream by: the rows are dropped.
class DeltaRms final : public TrajectorySink {
 public:
  void write(const Trajectory& block, std::size_t count) override {
    for (std::size_t k = 0; k < count; ++k) {
      if (block.get(k, Column::kT) < 1.0) continue;
      add(injected_, block.get(k, Column::kDelta));
      add(lumped_, block.get(k, Column::kDeltaLumped));
    }
  }
  [[nodiscard]] std::optional<double> rms(bool lumped) const {
    const Sum& s = lumped ? lumped_ : injected_;
    return s.n > 0 ? std::optional<double>(std::sqrt(s.sum / static_cast<double>(s.n))) : std::nullopt;
  }

 private:
  struct Sum {
    double sum = 0.0;
    std::size_t n = 0;
  };
  static void add(Sum& s, double v) {
    if (std::isnan(v)) return;
    s.sum += v * v;
    ++s.n;
  }
  Sum injected_;
  Sum lumped_;
};

struct AuditRun {
  RunPlan plan;
  RecordedMetrics metrics;
  std::string status;
  std::optional<double> stopped_at;
  std::optional<double> delta_rms;
  std::optional<double> lumped_rms;
};

nlohmann::ordered_json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

std::string percent(double fraction) {
  char text[16];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * fraction);
  return text;
}

std::string signed_number(const nlohmann::ordered_json& v) {
  if (!v.is_number()) return "—";
  char text[24];
  std::snprintf(text, sizeof text, "%+.3g", v.get<double>());
  return text;
}

}  // namespace

std::vector<AuditVariant> audit_variants() {
  std::vector<AuditVariant> v;
  v.push_back({"", kBaselineVariant, {}});
  const auto one = [&v](const std::string& choice, const std::string& key, const std::string& value) {
    v.push_back({choice, key + "=" + value, {"controller." + key + "=" + value}});
  };
  // AFOTVSMC's lambda(t) of (8): its rate a (the paper gives none) and the
  // fixed time t_f of (4).
  one("AFOTVSMC lambda(t) rate a (8)", "afotvsmc.a", "10");
  one("AFOTVSMC lambda(t) rate a (8)", "afotvsmc.a", "200");
  one("AFOTVSMC fixed time t_f (4)", "afotvsmc.t_f", "0.5");
  one("AFOTVSMC fixed time t_f (4)", "afotvsmc.t_f", "2");
  // AFTSMC-DO's observer (16): its time constant tau.
  one("AFTSMC-DO observer tau (16)", "aftsmc-do.tau", "0.005");
  one("AFTSMC-DO observer tau (16)", "aftsmc-do.tau", "0.05");
  // How sigma (19) is estimated causally.
  v.push_back({"AFTSMC-DO sigma estimator (19)", "aftsmc-do.sigma_estimator=lowpass (10 ms)",
               {"controller.aftsmc-do.sigma_estimator=lowpass", "controller.aftsmc-do.sigma_tau=0.01"}});
  v.push_back({"AFTSMC-DO sigma estimator (19)", "aftsmc-do.sigma_estimator=lowpass (3 ms)",
               {"controller.aftsmc-do.sigma_estimator=lowpass", "controller.aftsmc-do.sigma_tau=0.003"}});
  // The floor on |b(x)| near pi/2, both controllers alike.
  for (const char* floor : {"0.01", "0.05"}) {
    v.push_back({"b(x) floor (regularisation)", std::string("b_floor=") + floor,
                 {std::string("controller.aftsmc-do.b_floor=") + floor,
                  std::string("controller.afotvsmc.b_floor=") + floor}});
  }
  // Combined: the baseline's lambda rate against the proposed's sigma estimate.
  for (const char* a : {"10", "200"}) {
    for (const char* estimator : {"implicit", "lowpass"}) {
      v.push_back({"grid", std::string("afotvsmc.a=") + a + " + sigma " + estimator,
                   {std::string("controller.afotvsmc.a=") + a,
                    std::string("controller.aftsmc-do.sigma_estimator=") + estimator}});
    }
  }
  return v;
}

std::vector<std::string> claim_controllers(const ClaimSet& claims) {
  std::vector<std::string> out;
  const auto add = [&out](const std::string& c) {
    if (!c.empty() && std::find(out.begin(), out.end(), c) == out.end()) out.push_back(c);
  };
  for (const Claim& c : claims.claims) {
    add(c.better);
    add(c.than);
    add(c.controller);
  }
  return out;
}

std::vector<ClaimSurvival> summarize_audit(const std::vector<AuditCell>& cells, const std::string& baseline) {
  std::vector<ClaimSurvival> out;
  std::map<std::pair<std::string, std::string>, std::size_t> index;
  std::map<std::size_t, Verdict> baseline_kind;
  for (const AuditCell& c : cells) {
    const auto key = std::make_pair(c.claim, c.plant);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, out.size()).first;
      out.push_back({c.claim, c.plant, "", 0, 0, 0, {}, std::nullopt, std::nullopt});
    }
    ClaimSurvival& s = out[it->second];
    ++s.variants;
    if (c.kind != Verdict::kNotDecidable) ++s.decided;
    if (c.kind == Verdict::kHolds) ++s.holds;
    if (c.variant == baseline) {
      s.baseline_verdict = c.verdict;
      baseline_kind[it->second] = c.kind;
    }
    if (c.margin) {
      s.min_margin = s.min_margin ? std::min(*s.min_margin, *c.margin) : *c.margin;
      s.max_margin = s.max_margin ? std::max(*s.max_margin, *c.margin) : *c.margin;
    }
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    ClaimSurvival& s = out[i];
    const auto kind = baseline_kind.find(i);
    for (const AuditCell& c : cells) {
      const bool flips = kind == baseline_kind.end() || c.kind != kind->second;
      if (c.claim == s.claim && c.plant == s.plant && c.variant != baseline && flips) {
        s.flipped_by.push_back(c.variant + " (" + c.verdict + ")");
      }
    }
  }
  return out;
}

void check_audit_spec(const AuditSpec& spec) {
  if (spec.plants.empty()) throw InputError("--plants needs at least one name");
  if (spec.jobs < 1) throw InputError("--jobs = 0: must be at least 1");
  const std::vector<std::string> controllers = claim_controllers(spec.claims);
  if (controllers.empty()) throw InputError(spec.claims.source + ": its claims name no controller");
  std::string named;
  for (const std::string& c : controllers) named += (named.empty() ? "\"" : ", \"") + c + "\"";
  for (const CompareController& c : spec.controllers) {
    if (std::find(controllers.begin(), controllers.end(), c.label) == controllers.end()) {
      throw InputError("controllers " + c.label + ": not a controller the claims of " + spec.claims.source +
                       " name (they name " + named + ")");
    }
  }
  for (const std::string& c : controllers) {
    const bool listed = std::any_of(spec.controllers.begin(), spec.controllers.end(),
                                    [&c](const CompareController& l) { return l.label == c; });
    if (!listed) (void)spec.base.scenario.registry->controllers.at(c, spec.claims.source);
  }
  check_claims_against(spec.claims, controllers, spec.plants);
}

nlohmann::ordered_json run_audit(const AuditSpec& spec, ProgressLine& progress) {
  if (spec.variants.empty() || spec.variants.front().name != kBaselineVariant) {
    throw std::logic_error("run_audit: the first variant must be the baseline");
  }
  check_audit_spec(spec);
  const RunPlan& base = spec.base;
  const std::vector<std::string> controllers = claim_controllers(spec.claims);
  // Every run's scenario, checked before the first runs.
  std::vector<AuditRun> runs;
  for (const AuditVariant& variant : spec.variants) {
    for (const std::string& plant : spec.plants) {
      for (const std::string& controller : controllers) {
        const auto listed = std::find_if(spec.controllers.begin(), spec.controllers.end(),
                                         [&controller](const CompareController& c) { return c.label == controller; });
        const bool outside = listed != spec.controllers.end() && listed->outside;
        Scenario s = outside ? with_controllers(base.scenario, {*listed->outside}) : base.scenario;
        for (const std::string& o : variant.overrides) apply_override(s, o);
        s.select_controller(listed != spec.controllers.end() ? listed->name : controller, spec.claims.source);
        s.select_plant(plant, "--plants");
        runs.push_back({compile(base, s, spec.scenario_path + " (" + variant.name + ")"), {}, "", std::nullopt,
                        std::nullopt, std::nullopt});
      }
    }
  }
  std::filesystem::create_directories(spec.out_dir);
  write_output_marker(spec.out_dir, "audit");
  run_parallel(
      runs.size(), spec.jobs,
      [&](std::size_t i) {
        DeltaRms delta;
        const RunOutcome outcome = run_plan(runs[i].plan, spec.stop, &delta);
        runs[i].metrics = RecordedMetrics(outcome.metrics);
        runs[i].status = std::string(to_string(outcome.result.status));
        runs[i].stopped_at = outcome.result.stopped_at;
        runs[i].delta_rms = delta.rms(false);
        runs[i].lumped_rms = delta.rms(true);
      },
      progress);
  bool interrupted = false;
  for (const AuditRun& r : runs) interrupted = interrupted || r.status == "interrupted";

  const std::optional<double> floor = cartpole::estimation_floor(base.scenario);
  std::vector<AuditCell> cells;
  nlohmann::ordered_json doc;
  doc["scenario"] = spec.scenario_path;
  doc["claims_file"] = spec.claims.source;
  doc["title"] = spec.claims.title;
  doc["controllers"] = controllers;
  doc["plants"] = spec.plants;
  doc["status"] = interrupted ? "interrupted" : "complete";
  doc["variants"] = nlohmann::ordered_json::array();
  for (const AuditVariant& v : spec.variants) {
    doc["variants"].push_back({{"name", v.name}, {"choice", v.choice}, {"overrides", v.overrides}});
  }
  std::size_t r = 0;
  for (const AuditVariant& variant : spec.variants) {
    for (const std::string& plant : spec.plants) {
      ClaimEvidence evidence;
      evidence.plants = {plant};
      evidence.estimation_floor = floor;
      for (const std::string& controller : controllers) {
        const AuditRun& run = runs[r++];
        ClaimSeed seed;
        seed.status = run.status;
        seed.stopped_at = run.stopped_at;
        seed.metrics = run.metrics;
        seed.delta_rms = run.delta_rms;
        seed.lumped_rms = run.lumped_rms;
        evidence.runs.push_back({controller, plant, {std::move(seed)}});
      }
      for (const ClaimOutcome& o : evaluate_claims(spec.claims, evidence)) {
        cells.push_back({variant.name, plant, o.claim, o.verdict_text, o.margin, o.evidence, o.verdict});
      }
    }
  }
  doc["cells"] = nlohmann::ordered_json::array();
  for (const AuditCell& c : cells) {
    doc["cells"].push_back({{"variant", c.variant},
                            {"plant", c.plant},
                            {"claim", c.claim},
                            {"verdict", c.verdict},
                            {"margin", optional_json(c.margin)},
                            {"evidence", c.evidence}});
  }
  doc["claims"] = nlohmann::ordered_json::array();
  for (const ClaimSurvival& s : summarize_audit(cells, kBaselineVariant)) {
    doc["claims"].push_back({{"claim", s.claim},
                             {"plant", s.plant},
                             {"baseline", s.baseline_verdict},
                             {"holds", s.holds},
                             {"decided", s.decided},
                             {"variants", s.variants},
                             {"fraction_holding", s.fraction()},
                             {"flipped_by", s.flipped_by},
                             {"min_margin", optional_json(s.min_margin)},
                             {"max_margin", optional_json(s.max_margin)}});
  }
  write_file_atomically(spec.out_dir + "/audit.json", doc.dump(2) + "\n");
  write_file_atomically(spec.out_dir + "/audit.md", audit_markdown(doc));
  return doc;
}

std::string audit_markdown(const nlohmann::ordered_json& doc) {
  std::ostringstream md;
  md << "# Audit: " << doc["title"].get<std::string>() << ", " << doc["scenario"].get<std::string>() << "\n\n";
  if (doc["status"] == "interrupted") md << "**Interrupted**: runs that did not finish count as such.\n\n";
  std::string controllers;
  for (const auto& c : doc["controllers"]) controllers += (controllers.empty() ? "" : ", ") + c.get<std::string>();
  md << "The claims of `" << doc["claims_file"].get<std::string>() << "` (" << controllers << ") under "
     << doc["variants"].size()
     << " variants of the choices the paper leaves open (docs/paper-notes.md). *Holds* is the share of "
        "variants with a verdict in which the claim holds; *margin* is the claim's margin (> 0: it passes; "
        "docs/claims.md), its range over the variants.\n\n";
  md << "| claim | plant | baseline | holds | margin min .. max | flipped by |\n|---|---|---|---|---|---|\n";
  for (const auto& c : doc["claims"]) {
    std::string flips;
    for (const auto& f : c["flipped_by"]) flips += (flips.empty() ? "" : "; ") + f.get<std::string>();
    md << "| " << md_cell(c["claim"].get<std::string>()) << " | " << md_cell(c["plant"].get<std::string>()) << " | "
       << md_cell(c["baseline"].get<std::string>()) << " | " << c["holds"] << " / " << c["decided"] << " ("
       << percent(c["fraction_holding"].get<double>()) << ") | " << signed_number(c["min_margin"]) << " .. "
       << signed_number(c["max_margin"]) << " | " << md_cell(flips.empty() ? "none" : flips) << " |\n";
  }
  md << "\n## Variants\n\n| variant | open choice | --set |\n|---|---|---|\n";
  for (const auto& v : doc["variants"]) {
    std::string sets;
    for (const auto& o : v["overrides"]) {
      if (!sets.empty()) sets += ' ';
      sets += o.get<std::string>();
    }
    md << "| " << md_cell(v["name"].get<std::string>()) << " | "
       << md_cell(v["choice"].get<std::string>().empty() ? "(the project's defaults)" : v["choice"].get<std::string>())
       << " | " << md_cell(sets.empty() ? "—" : sets) << " |\n";
  }
  return md.str();
}

}  // namespace cartpole::analysis
