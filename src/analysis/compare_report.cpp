#include "cartpole/analysis/compare_report.h"

#include <nlohmann/json.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include <toml++/toml.h>

#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/analysis/markdown.h"
#include "cartpole/analysis/scenario_diff.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/json_text.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/seed_statistics.h"
#include "cartpole/analysis/sweep_spec.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/toml_nesting.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/sim/stopped_text.h"
#include "cartpole/sim/trajectory.h"
#include "cartpole/sim/trajectory_csv_reader.h"
#include "cartpole/base/number_format.h"

namespace cartpole::analysis {

namespace {

namespace fs = std::filesystem;

std::string number(const std::optional<double>& v) {
  if (!v) return "—";
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", *v);
  return text;
}

// A gain as summary.json records it, as the report prints it: numbers to 4 significant digits.
std::string recorded_gain_text(const GainValue& g) {
  if (const auto* b = std::get_if<bool>(&g.value)) return *b ? "true" : "false";
  if (const auto* t = std::get_if<std::string>(&g.value)) return *t;
  if (const auto* i = std::get_if<std::uint64_t>(&g.value)) return number(static_cast<double>(*i));
  return number(std::get<double>(g.value));
}

// A parameter's value as the report prints it from a scenario, numbers in their shortest form.
std::string gain_text(const GainValue& g) {
  if (const auto* b = std::get_if<bool>(&g.value)) return *b ? "true" : "false";
  if (const auto* t = std::get_if<std::string>(&g.value)) return *t;
  if (const auto* i = std::get_if<std::uint64_t>(&g.value)) return std::to_string(*i);
  return format_number(std::get<double>(g.value));
}

std::string toml_value(const toml::node& node) {
  if (const auto* f = node.as_floating_point()) return format_number(f->get());
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* s = node.as_string()) return s->get();
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  return "?";
}

// The run whose scenario.toml describes the set-up: the first that has one.
const CompareRunEntry* setup_run(const CompareSet& set) {
  for (const CompareRunEntry& r : set.runs) {
    if (r.has_scenario_file) return &r;
  }
  return nullptr;
}

// The set-up run's scenario.toml, read once: parsed as a scenario, or, when
// it does not parse against this build's registry, as TOML.
struct SetupScenario {
  std::string source;                // "<dir>/scenario.toml", as the report names it
  std::optional<Scenario> parsed;
  std::optional<toml::table> table;  // only when it does not parse as a scenario
  [[nodiscard]] bool present() const { return parsed || table; }
};

// The gains of `controller` as summary.json records them (the first run of
// that controller with a summary), else its table in the scenario.
std::string gains_text(const CompareSet& set, const std::string& controller, const SetupScenario& setup) {
  for (const CompareRunEntry& r : set.runs) {
    if (r.controller != controller || !r.gains) continue;
    std::string text;
    for (const GainValue& g : *r.gains) text += (text.empty() ? "" : ", ") + g.key + " = " + recorded_gain_text(g);
    return text.empty() ? "none" : text;
  }
  if (setup.parsed) {
    if (setup.parsed->registry->controllers.index_of(controller) == ComponentList<ControllerEntry>::npos) return {};
    std::string text;
    for (const GainValue& g : gain_values(setup.parsed->controller_params(controller))) {
      text += (text.empty() ? "" : ", ") + g.key + " = " + gain_text(g);
    }
    return text;
  }
  const toml::table* scenario = setup.table ? &*setup.table : nullptr;
  const toml::node* node = scenario != nullptr ? scenario->at_path("controller." + controller).node() : nullptr;
  const toml::table* gains = node != nullptr ? node->as_table() : nullptr;
  if (gains == nullptr) return {};
  std::string text;
  for (const auto& [name, value] : *gains) text += (text.empty() ? "" : ", ") + std::string(name.str()) + " = " + toml_value(value);
  return text;
}

// Where a controller's gains come from: its table, named by the controller
// its runs record (the label may differ), or the Python object it was.
std::string gains_source(const CompareSet& set, const std::string& label) {
  std::string name = label;
  for (const CompareRunEntry& r : set.runs) {
    if (r.controller != label || !r.recorded_controller) continue;
    name = *r.recorded_controller;
    break;
  }
  if (name.starts_with(kPythonControllerPrefix)) return "`" + name + "`, written in Python";
  return "`[controller." + name + "]`";
}

void write_setup(std::ostringstream& md, const CompareSet& set, const SetupScenario& setup) {
  md << "## Set-up\n\n";
  if (!setup.present()) {
    md << "No run folder has a scenario.toml.\n\n";
    return;
  }
  const std::optional<Scenario>& parsed = setup.parsed;
  md << "From `" << setup.source << "` (every run uses the same scenario, only the controller and the plant differ). ";
  if (parsed) {
    // The run's scenario.toml holds the truth resolved from the URDF: so must the defaults.
    const Scenario defaults = compile(default_scenario(), "defaults").scenario;
    const std::vector<KeyDifference> diff = scenario_difference(*parsed, defaults);
    md << "The keys that differ from the defaults (`build/cartpole list` and any run's scenario.toml give every key):\n\n";
    if (diff.empty()) {
      md << "None: the defaults.\n\n";
    } else {
      md << "| key | value | default | unit |\n|---|---|---|---|\n";
      for (const KeyDifference& d : diff) {
        md << "| " << md_cell(d.key) << " | " << md_cell(d.value) << " | " << md_cell(d.default_value) << " | "
           << md_cell(d.unit) << " |\n";
      }
      md << "\n";
    }
  } else {
    md << "It does not parse against the built-in registry, so the set-up lists a few of its keys:\n\n";
    md << "| key | value |\n|---|---|\n";
    static constexpr const char* kKeys[] = {"sim.duration", "sim.dt", "initial.theta", "initial.theta_dot",
                                            "reference.kind", "disturbance.kind", "nominal.model"};
    for (const char* key : kKeys) {
      const toml::node* node = setup.table->at_path(key).node();
      if (node != nullptr) md << "| " << key << " | " << md_cell(toml_value(*node)) << " |\n";
    }
    md << "\n";
  }
  for (const std::string& controller : set.controllers) {
    const std::string gains = gains_text(set, controller, setup);
    if (gains.empty()) continue;
    md << "Gains of " << controller_label(controller) << " (" << gains_source(set, controller) << "): " << gains << ".\n\n";
  }
}

// Every run has its every seed's record: the table gives statistics over them.
bool over_seeds(const CompareSet& set) {
  if (set.seeds < 2) return false;
  for (const CompareRunEntry& r : set.runs) {
    if (r.seeds.size() != set.seeds) return false;
  }
  return true;
}

// How a run's seeds ended: "ok" when all alike, else "2 ok, 1 fell".
std::string status_over_seeds(const std::vector<ClaimSeed>& seeds) {
  std::vector<std::pair<std::string, std::size_t>> counts;
  for (const ClaimSeed& s : seeds) {
    auto it = std::find_if(counts.begin(), counts.end(), [&s](const auto& c) { return c.first == s.status; });
    if (it == counts.end()) {
      counts.emplace_back(s.status, 1);
    } else {
      ++it->second;
    }
  }
  if (counts.size() == 1) return counts.front().first;
  std::string text;
  for (const auto& [status, n] : counts) text += (text.empty() ? "" : ", ") + std::to_string(n) + " " + status;
  return text;
}

bool settled(const std::string& status, const RecordedMetrics& metrics) {
  return status == "ok" && metrics[MetricId::kSettlingTime].has_value();
}

// "yes", "**never**", or on how many seeds it settled.
std::string settled_over_seeds(const std::vector<ClaimSeed>& seeds) {
  const auto n = static_cast<std::size_t>(
      std::count_if(seeds.begin(), seeds.end(), [](const ClaimSeed& s) { return settled(s.status, s.metrics); }));
  if (n == seeds.size()) return "yes";
  if (n == 0) return "**never**";
  return "on " + std::to_string(n) + " of " + std::to_string(seeds.size()) + " seeds";
}

void write_metrics(std::ostringstream& md, const CompareSet& set) {
  const bool seeds = over_seeds(set);
  md << "## Metrics\n\nFrom compare.json; e1 = θ - θ_d; the settling time is the first time after which |e1| stays "
        "in the settle band; the tail is the second half of the run.";
  if (seeds) {
    md << " Over " << set.seeds << " seeds (seed k adds k to disturbance.seed and to sensor.seed; seed k's run "
       << "folders are in `seeds/<k>/`): each cell is the mean ± half the 95 % Student-t interval of the mean over "
       << "N = " << set.seeds << " seeds (compare.json and compare.md have each seed's values, the standard "
       << "deviations and the intervals); a run with a seed that stopped early has none. The figures show seed 0.";
  } else if (set.seeds > 1) {
    md << " Seed 0 only: compare.json does not hold every seed of every run.";
  }
  md << "\n\n| metric [unit] |";
  for (const CompareRunEntry& r : set.runs) md << ' ' << controller_label(r.controller) << " / " << r.plant << " |";
  md << "\n|---|";
  for (std::size_t i = 0; i < set.runs.size(); ++i) md << "---|";
  md << "\n| status |";
  for (const CompareRunEntry& r : set.runs) md << ' ' << (seeds ? status_over_seeds(r.seeds) : r.status) << " |";
  md << "\n| settled |";
  for (const CompareRunEntry& r : set.runs) {
    md << ' ' << (seeds ? settled_over_seeds(r.seeds) : settled(r.status, r.metrics) ? "yes" : "**never**") << " |";
  }
  md << '\n';
  bool any = false;
  for (const CompareRunEntry& r : set.runs) any = any || r.has_metrics;
  if (any) {
    for (const MetricInfo& m : metric_table()) {
      md << "| " << m.key << " [" << m.unit << "] |";
      for (const CompareRunEntry& r : set.runs) {
        // A stopped run's metrics cover only what it ran: never beside a completed run's.
        md << ' '
           << (seeds                           ? seed_mean_text(r.seeds, m.id)
               : r.status != "ok" && r.stopped_at ? stopped_text(r.status, *r.stopped_at)
                                                  : number(r.metrics[m.id]))
           << " |";
      }
      md << '\n';
    }
    // The settings beside the metrics.
    md << "| settle_band [rad] |";
    for (const CompareRunEntry& r : set.runs) md << ' ' << number(r.settle_band) << " |";
    md << "\n| horizon |";
    for (const CompareRunEntry& r : set.runs) md << ' ' << number(r.horizon) << " |";
    md << '\n';
  }
  md << '\n';
}

void write_figure(std::ostringstream& md, const CompareSet& set, const CompareFigure& f) {
  const std::string png = "figures/" + f.figure.name + ".png";
  if (fs::is_regular_file(set.dir + "/" + png)) {
    md << "![" << f.caption << "](" << png << ")\n\n*" << f.caption << ".*\n\n";
  } else {
    md << "- " << f.caption << ": not drawn; run `gnuplot " << f.figure.name << ".gp` in `figures/`.\n\n";
  }
}

void write_divergence(std::ostringstream& md, const CompareSet& set, const std::vector<CompareFigure>& figures) {
  md << "## Model vs engine\n\n";
  bool any = false;
  for (const ComparePair& p : set.pairs) any = any || p.divergence.has_value();
  if (any) {
    md << "Per controller, the same inputs on a model plant and on the engine plant (compare.json `divergence`; "
          "deltas are engine minus model; x is compared only where both plants have a cart).\n\n"
          "| controller | model | engine | max abs θ diff [rad] | max abs x diff [m] | settling Δ [s] | IAE Δ "
          "[rad s] | tail RMS e1 Δ [rad] | u energy Δ [N^2 s] |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const ComparePair& p : set.pairs) {
      if (!p.divergence) continue;
      const RunDivergence& d = *p.divergence;
      md << "| " << controller_label(p.controller) << " | " << p.reference_plant << " | " << p.engine_plant << " | "
         << number(d.max_abs_theta_diff) << " | " << number(d.max_abs_x_diff) << " | "
         << number(d.metric_deltas[MetricId::kSettlingTime]) << " | " << number(d.metric_deltas[MetricId::kIae])
         << " | " << number(d.metric_deltas[MetricId::kRmsE1Tail]) << " | "
         << number(d.metric_deltas[MetricId::kUEnergy]) << " |\n";
    }
    md << '\n';
  } else {
    md << "compare.json lists no model-vs-engine pairs.\n\n";
  }
  for (const CompareFigure& f : figures) {
    if (f.group == "model vs engine") write_figure(md, set, f);
  }
}

// The claims compare judged; none: no section.
void write_claims(std::ostringstream& md, const CompareSet& set) {
  if (set.claims) md << claims_markdown(*set.claims, [](const std::string& p) { return plant_label(p); });
}

}  // namespace

std::string compare_report_markdown(const std::string& compare_dir) {
  return compare_report_markdown(read_compare_set(compare_dir));
}

std::string compare_report_markdown(const CompareSet& set) {
  const ComparePlan plan = plan_compare_figures(set);
  SetupScenario setup;
  if (const CompareRunEntry* r = setup_run(set)) {
    setup.source = run_file_path(r->dir, RunFile::kScenario);
    setup.parsed = r->scenario;
    if (!setup.parsed) {
      // A scenario.toml this build's registry does not take: read as TOML for a few of its keys.
      const std::string path = run_file_path(r->run_dir, RunFile::kScenario);
      const std::string text = read_file(path);
      try {
        check_toml_nesting(text, path);
        setup.table = toml::parse(text, path);
      } catch (const toml::parse_error& e) {
        throw InputError(path + ": TOML syntax error: " + std::string(e.description()));
      }
    }
  }

  std::ostringstream md;
  const std::string& name = set.scenario;
  // The title names the controllers compared (as many as there are).
  md << "# ";
  for (std::size_t i = 0; i < set.controllers.size(); ++i) {
    md << (i == 0 ? "" : i + 1 == set.controllers.size() ? " and " : ", ") << controller_label(set.controllers[i]);
  }
  md << ": " << name << "\n\n";
  md << "Seed " << (set.seed ? std::to_string(*set.seed) : std::string("?"));
  if (set.seeds > 1) md << ", " << set.seeds << " seeds per run";
  md << "; controllers:";
  for (const std::string& c : set.controllers) md << ' ' << controller_label(c);
  md << "; plants:";
  for (const std::string& p : set.plants) md << ' ' << p;
  md << ". Each run's files are in `<controller>-<plant>/` beside this report.\n\n";
  write_setup(md, set, setup);
  write_metrics(md, set);
  md << "## Figures\n\n";
  for (const std::string& plant : set.plants) {
    bool header = false;
    for (const CompareFigure& f : plan.figures) {
      if (f.group != plant) continue;
      if (!header) md << "### " << plant_label(plant) << "\n\n";
      header = true;
      write_figure(md, set, f);
    }
  }
  write_divergence(md, set, plan.figures);
  write_claims(md, set);
  return md.str();
}

void write_compare_report(const std::string& compare_dir) { write_compare_report(read_compare_set(compare_dir)); }

void write_compare_report(const CompareSet& set) {
  write_file_atomically(set.dir + "/report.md", compare_report_markdown(set));
}

}  // namespace cartpole::analysis
