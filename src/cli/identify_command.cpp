// cartpole identify RECORDING... --scenario S [--fit KEY,...] [--horizon H] [--holdout RECORDING...]
//                   [--plant P] [--stride N] [--jobs J] --out DIR
// Fits truth and actuator keys to the recordings by minimising the k-step
// prediction error (analysis/identification.h) and writes the fitted
// scenario with the fit's report.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_plan.h"
#include "cartpole/analysis/identification.h"
#include "cartpole/analysis/markdown.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

struct BeforeAfter {
  HorizonRmse before;
  HorizonRmse after;
};

BeforeAfter compare_fit(const RunPlan& prior, const Scenario& fitted, const std::vector<Recording>& recordings,
                        const std::vector<double>& horizons, unsigned jobs) {
  BeforeAfter ba;
  if (recordings.empty()) return ba;
  const std::string plant = prior.scenario.plant.name;
  analysis::ProgressLine quiet("identify", 1, false);
  const auto pooled = [&](const RunPlan& plan) {
    const analysis::PredictionSpec spec{plan, {plant}, horizons, 1, jobs};
    return analysis::run_prediction_study(spec, recordings, quiet).models.front().pooled;
  };
  ba.before = pooled(prior);
  ba.after = pooled(compile(prior, fitted, "the fitted scenario"));
  return ba;
}

std::string error_table(const std::vector<double>& horizons, const BeforeAfter& fit, const BeforeAfter& holdout,
                        std::size_t n_fit, std::size_t n_holdout) {
  std::string t = "| recordings | truth |";
  for (double h : horizons) t += " θ RMSE @" + format_number(h) + " s [rad] |";
  for (double h : horizons) t += " x RMSE @" + format_number(h) + " s [mm] |";
  t += "\n|---|---|";
  for (std::size_t i = 0; i < 2 * horizons.size(); ++i) t += "---:|";
  t += "\n";
  const auto row = [&](const std::string& set, const std::string& which, const HorizonRmse& r) {
    std::string line = "| " + set + " | " + which + " |";
    for (double v : r.theta) line += format_printf(" %.4f |", v);
    for (double v : r.x) line += format_printf(" %.1f |", 1000.0 * v);
    return line + "\n";
  };
  t += row("fitting (" + std::to_string(n_fit) + ")", "prior", fit.before);
  t += row("fitting (" + std::to_string(n_fit) + ")", "fitted", fit.after);
  if (n_holdout > 0) {
    t += row("held out (" + std::to_string(n_holdout) + ")", "prior", holdout.before);
    t += row("held out (" + std::to_string(n_holdout) + ")", "fitted", holdout.after);
  }
  return t;
}

std::string report_md(const IdentifyOptions& o, const analysis::IdentifyResult& r, const std::vector<double>& horizons,
                      const BeforeAfter& fit, const BeforeAfter& holdout, std::size_t n_fit, std::size_t n_holdout) {
  std::string md = "# Identification of " + o.scenario + "\n\n";
  md += "Plant `" + r.fitted.plant.name + "`, " + std::to_string(n_fit) + " fitting and " +
        std::to_string(n_holdout) + " held-out recordings; fitted horizons up to " + format_number(o.horizon) +
        " s, a window from every " + std::to_string(o.stride) + "-th row. Regenerate with:\n\n```\n" + o.command_line +
        "\n```\n\n";
  md += "## Keys\n\n| key | prior | fitted | std. error | unit | allowed |\n|---|---:|---:|---:|---|---|\n";
  for (const analysis::FittedKey& k : r.keys) {
    md += "| `" + k.prior.key + "` | " + format_printf("%.6g", k.prior.value) + " | " + format_printf("%.6g", k.fitted) +
          " | " + (std::isfinite(k.std_error) ? format_printf("%.2g", k.std_error) : std::string("not determined")) +
          " | " + k.prior.unit + " | " + k.prior.range.describe() + " |\n";
  }
  md += "\nStandard errors from the Gauss-Newton covariance sigma^2 (J^T J)^-1 with sigma^2 the residuals' mean "
        "square; the windows overlap and their errors are correlated, so they understate the uncertainty.\n\n";
  md += "## Identifiability\n\n" + format_printf("Rank of the column-scaled Jacobian: %d of %zu, condition number %.3g.\n\n",
                                                  r.rank, r.keys.size(), r.condition);
  const std::vector<std::string> notes = analysis::identifiability_notes(r);
  if (notes.empty()) md += "No pair of keys is correlated beyond 0.95.\n";
  for (const std::string& n : notes) md += "- " + n + "\n";
  md += "\nCorrelation:\n\n|   |";
  for (const analysis::FittedKey& k : r.keys) md += " `" + k.prior.key + "` |";
  md += "\n|---|";
  for (std::size_t i = 0; i < r.keys.size(); ++i) md += "---:|";
  md += "\n";
  for (std::size_t i = 0; i < r.keys.size(); ++i) {
    md += "| `" + r.keys[i].prior.key + "` |";
    for (double c : r.correlation[i]) md += format_printf(" %+.3f |", c);
    md += "\n";
  }
  md += "\n## Prediction error before and after\n\n" + error_table(horizons, fit, holdout, n_fit, n_holdout);
  md += "\n## Iterations\n\n" + format_printf("%zu residuals; cost %.6g -> %.6g in %zu iterations, %zu predictions of the "
                                               "fitting recordings, %.1f s; Ceres: %s\n\n",
                                               r.residuals, r.initial_cost, r.final_cost,
                                               r.iterations.empty() ? std::size_t{0} : r.iterations.size() - 1,
                                               r.predictions, r.seconds, r.termination.c_str());
  md += "| iteration | cost | time [s] |\n|---:|---:|---:|\n";
  for (const analysis::IdentifyIteration& i : r.iterations) {
    md += format_printf("| %d | %.6g | %.1f |\n", i.iteration, i.cost, i.seconds);
  }
  return md;
}

void write_figures(const std::string& dir, const analysis::IdentifyResult& r, const std::vector<double>& horizons,
                   const BeforeAfter& fit, const BeforeAfter& holdout, bool have_holdout) {
  std::string csv = "horizon,fit_before_theta,fit_after_theta,fit_before_x_mm,fit_after_x_mm,"
                    "holdout_before_theta,holdout_after_theta,holdout_before_x_mm,holdout_after_x_mm\n";
  const auto at = [](const std::vector<double>& v, std::size_t h, double scale) {
    return h < v.size() ? format_number(scale * v[h]) : std::string("nan");
  };
  for (std::size_t h = 0; h < horizons.size(); ++h) {
    csv += format_number(horizons[h]) + "," + at(fit.before.theta, h, 1) + "," + at(fit.after.theta, h, 1) + "," +
           at(fit.before.x, h, 1000) + "," + at(fit.after.x, h, 1000) + "," + at(holdout.before.theta, h, 1) + "," +
           at(holdout.after.theta, h, 1) + "," + at(holdout.before.x, h, 1000) + "," + at(holdout.after.x, h, 1000) +
           "\n";
  }
  write_file_atomically(dir + "/identify-error.csv", csv);
  std::string cost = "iteration,cost\n";
  for (const analysis::IdentifyIteration& i : r.iterations) cost += std::to_string(i.iteration) + "," + format_number(i.cost) + "\n";
  write_file_atomically(dir + "/identify-cost.csv", cost);

  using analysis::PlotPanel;
  PlotPanel theta{"", "horizon [s]", "θ RMSE [rad]", {"set key left top", "set grid"}, {}};
  PlotPanel x{"", "horizon [s]", "x RMSE [mm]", {"set key left top", "set grid"}, {}};
  const auto add = [&](int theta_col, int x_col, const std::string& title, const std::string& style) {
    theta.series.push_back({"identify-error.csv", "1:" + std::to_string(theta_col), title, style});
    x.series.push_back({"identify-error.csv", "1:" + std::to_string(x_col), title, style});
  };
  add(2, 4, "fitting, prior", "linespoints lw 2 dt 2 pt 6 lc rgb '#1f77b4'");
  add(3, 5, "fitting, fitted", "linespoints lw 2 pt 7 lc rgb '#1f77b4'");
  if (have_holdout) {
    add(6, 8, "held out, prior", "linespoints lw 2 dt 2 pt 6 lc rgb '#d62728'");
    add(7, 9, "held out, fitted", "linespoints lw 2 pt 7 lc rgb '#d62728'");
  }
  analysis::Figure err{"identify-error", "k-step prediction error before and after the fit", 1000, 700, {theta, x}, true};
  PlotPanel c{"", "iteration", "cost (1/2 sum of squared scaled residuals)", {"set grid", "set logscale y"}, {}};
  c.series.push_back({"identify-cost.csv", "1:2", "Levenberg-Marquardt", "linespoints lw 2 pt 7 lc rgb '#2ca02c'"});
  analysis::Figure fig_cost{"identify-cost", "cost per iteration", 900, 500, {c}, true};
  const analysis::Gnuplot gnuplot;
  for (const analysis::DrawOutcome& d : gnuplot.draw_all(dir, {err, fig_cost}, 2)) {
    if (!d.error.empty()) throw std::runtime_error(d.error);
  }
}

// What an interrupted fit keeps: the iterations and the values reached, no fitted scenario.
int write_interrupted(const std::string& dir, const IdentifyOptions& o, const analysis::IdentifyResult& r) {
  nlohmann::ordered_json doc = analysis::identify_json(r);
  doc["scenario"] = o.scenario;
  doc["command"] = o.command_line;
  write_file_atomically(dir + "/identify.json", doc.dump(2) + "\n");
  std::string md = "# Identification of " + o.scenario + ": interrupted\n\nStopped after " +
                   std::to_string(r.iterations.empty() ? 0 : r.iterations.size() - 1) +
                   " iterations (cost " + format_printf("%.6g -> %.6g", r.initial_cost, r.final_cost) +
                   "); no fitted scenario is written. The values reached:\n\n| key | prior | reached |\n|---|---:|---:|\n";
  for (const analysis::FittedKey& k : r.keys) {
    md += "| `" + k.prior.key + "` | " + format_printf("%.6g", k.prior.value) + " | " + format_printf("%.6g", k.fitted) + " |\n";
  }
  write_file_atomically(dir + "/identify.md", md);
  write_output_marker(dir, "identify");
  std::printf("interrupted: identify.json and identify.md (\"status\": \"interrupted\", the values reached) are in "
              "%s; no fitted.toml\n", dir.c_str());
  return 0;
}

}  // namespace

int identify_command(const IdentifyOptions& o, const std::atomic<bool>* stop) {
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  if (!o.plant.empty()) scenario.select_plant(o.plant);
  const RunPlan plan = compile(scenario, o.scenario);  // validated, its truth resolved: the one URDF read
  scenario = plan.scenario;
  analysis::check_model_name(scenario, scenario.plant.name, "--plant");
  check_horizons(o.horizons);
  if (!(std::isfinite(o.horizon) && o.horizon > 0.0)) throw InputError("--horizon: allowed: a finite horizon > 0 s");
  std::vector<double> fitted_horizons;
  for (double h : o.horizons) {
    if (h <= o.horizon + 1e-12) fitted_horizons.push_back(h);
  }
  if (fitted_horizons.empty()) {
    throw InputError("--horizon " + format_number(o.horizon) + ": shorter than every --horizons entry; nothing to fit");
  }
  if (o.stride < 1) throw InputError("--stride = " + std::to_string(o.stride) + ": allowed: an integer >= 1");
  if (o.jobs < 1) throw InputError("--jobs = 0: must be at least 1");
  if (o.max_iterations < 0) throw InputError("--max-iterations: allowed: an integer >= 0");
  analysis::check_fit_keys(scenario, o.fit);
  const std::vector<Recording> fitting = analysis::read_recordings(scenario, o.recordings);
  const std::vector<Recording> holdout = analysis::read_recordings(scenario, o.holdout);
  const OutputFolder folder = claim_output_folder({o.out, "", "identify"});
  std::filesystem::create_directories(folder.path);

  analysis::IdentifySpec spec{plan, o.fit, fitted_horizons, static_cast<std::size_t>(o.stride), o.jobs,
                              static_cast<int>(o.max_iterations), true, stop};
  const analysis::IdentifyResult result = analysis::identify(spec, fitting);
  if (result.interrupted) return write_interrupted(folder.path, o, result);
  const BeforeAfter fit = compare_fit(plan, result.fitted, fitting, o.horizons, o.jobs);
  const BeforeAfter held = compare_fit(plan, result.fitted, holdout, o.horizons, o.jobs);

  write_file_atomically(folder.path + "/fitted.toml",
                        "# Fitted by: " + o.command_line + "\n# (identify.md beside this file has the fit's report)\n" +
                            to_toml(result.fitted));
  nlohmann::ordered_json doc = analysis::identify_json(result);
  doc["scenario"] = o.scenario;
  doc["plant"] = scenario.plant.name;
  doc["command"] = o.command_line;
  doc["horizons"] = o.horizons;
  doc["fitted_horizons"] = fitted_horizons;
  doc["stride"] = o.stride;
  doc["fitting"] = {{"recordings", o.recordings}, {"before", analysis::rmse_json(fit.before)}, {"after", analysis::rmse_json(fit.after)}};
  doc["holdout"] = {{"recordings", o.holdout}};
  if (!holdout.empty()) {
    doc["holdout"]["before"] = analysis::rmse_json(held.before);
    doc["holdout"]["after"] = analysis::rmse_json(held.after);
  }
  write_file_atomically(folder.path + "/identify.json", doc.dump(2) + "\n");
  write_file_atomically(folder.path + "/identify.md",
                        report_md(o, result, o.horizons, fit, held, fitting.size(), holdout.size()));
  write_output_marker(folder.path, "identify");
  write_figures(folder.path, result, o.horizons, fit, held, !holdout.empty());

  for (const analysis::FittedKey& k : result.keys) {
    std::printf("%-28s prior %-12.6g fitted %-12.6g +- %.2g\n", k.prior.key.c_str(), k.prior.value, k.fitted,
                k.std_error);
  }
  for (const std::string& n : analysis::identifiability_notes(result)) std::printf("note: %s\n", n.c_str());
  std::printf("%s", error_table(o.horizons, fit, held, fitting.size(), holdout.size()).c_str());
  std::printf("-> %s/fitted.toml, identify.md, identify.json\n", folder.path.c_str());
  return 0;
}

}  // namespace cartpole::cli
