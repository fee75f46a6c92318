#include "cartpole/analysis/prediction_study.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/sim/replay_controller.h"

namespace cartpole::analysis {

namespace {

constexpr const char* kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
constexpr std::size_t kWindowFigures = 3;

std::string model_label(const Scenario& s, const std::string& model) {
  if (model == kNominalModelName) return "nominal model";
  return s.registry->plants.at(model, "--plant").label;
}

nlohmann::ordered_json numbers(const std::vector<double>& v) {
  nlohmann::ordered_json a = nlohmann::ordered_json::array();
  for (double x : v) a.push_back(std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json());
  return a;
}

}  // namespace

nlohmann::ordered_json rmse_json(const HorizonRmse& r) {
  return {{"theta_rmse", numbers(r.theta)}, {"x_rmse", numbers(r.x)}, {"windows", r.windows}};
}

std::vector<Recording> read_recordings(const Scenario& scenario, const std::vector<std::string>& paths) {
  const RecordingFormat& format = scenario.controller_params("replay").get<ReplayParams>().format;
  std::vector<Recording> out;
  out.reserve(paths.size());
  for (const std::string& p : paths) out.push_back(read_recording(p, format));
  return out;
}

void check_model_name(const Scenario& scenario, const std::string& model, const std::string& option) {
  if (model == kNominalModelName) return;
  const PlantEntry& e = scenario.registry->plants.at(model, option + " (or 'nominal')");
  if (!e.has_cart) {
    throw InputError(option + " " + model + ": a recording has a cart; allowed: nominal or a plant with a cart");
  }
}

RunPlan model_plan(const RunPlan& base, const std::string& model) {
  if (model == kNominalModelName) return nominal_prediction_plan(base);
  Scenario m = base.scenario;
  m.select_plant(model, "--plant");
  return compile(base, m, "--plant " + model);
}

PredictionStudy run_prediction_study(const PredictionSpec& spec, const std::vector<Recording>& recordings,
                                     ProgressLine& progress) {
  PredictionStudy study;
  study.horizons = spec.horizons;
  for (const Recording& r : recordings) study.windows.push_back(make_windows(r, spec.horizons, spec.stride));
  const std::size_t n = recordings.size();
  for (const std::string& m : spec.models) {
    ModelPrediction mp;
    mp.model = m;
    mp.label = model_label(spec.plan.scenario, m);
    mp.errors.resize(n);
    study.models.push_back(std::move(mp));
  }
  std::vector<RunPlan> plans;
  for (const std::string& m : spec.models) plans.push_back(model_plan(spec.plan, m));
  run_parallel(
      spec.models.size() * n, spec.jobs,
      [&](std::size_t item) {
        const std::size_t m = item / n;
        const std::size_t r = item % n;
        study.models[m].errors[r] = Predictor(plans[m]).errors(recordings[r], study.windows[r]);
      },
      progress);
  for (ModelPrediction& mp : study.models) {
    std::vector<const PredictionErrors*> all;
    for (const PredictionErrors& e : mp.errors) {
      all.push_back(&e);
      mp.by_recording.push_back(pooled_rmse({&e}, spec.horizons.size()));
    }
    mp.pooled = pooled_rmse(all, spec.horizons.size());
  }
  return study;
}

std::string prediction_table(const PredictionStudy& study) {
  std::string head = format_printf("%-16s", "model");
  for (double h : study.horizons) head += format_printf("  theta@%-5s", format_number(h).c_str());
  for (double h : study.horizons) head += format_printf("  x@%-5s", format_number(h).c_str());
  std::string out = head + "\n" + format_printf("%-16s", "") ;
  for (std::size_t i = 0; i < study.horizons.size(); ++i) out += format_printf("  %-11s", "[rad]");
  for (std::size_t i = 0; i < study.horizons.size(); ++i) out += format_printf("  %-7s", "[mm]");
  out += "\n";
  for (const ModelPrediction& m : study.models) {
    out += format_printf("%-16s", m.model.c_str());
    for (double v : m.pooled.theta) out += format_printf("  %-11.4f", v);
    for (double v : m.pooled.x) out += format_printf("  %-7.1f", 1000.0 * v);
    out += "\n";
  }
  std::size_t windows = 0;
  for (const PredictionWindows& w : study.windows) windows += w.count();
  out += format_printf("(%zu windows on %zu recordings; RMSE pooled over all windows; theta wrapped)\n", windows,
                       study.windows.size());
  return out;
}

nlohmann::ordered_json pooled_json(const PredictionStudy& study) {
  nlohmann::ordered_json j;
  j["horizons"] = study.horizons;
  j["plants"] = nlohmann::ordered_json::object();
  for (const ModelPrediction& m : study.models) j["plants"][m.model] = rmse_json(m.pooled);
  return j;
}

nlohmann::ordered_json prediction_json(const PredictionStudy& study, const std::vector<Recording>& recordings) {
  nlohmann::ordered_json j = pooled_json(study);
  nlohmann::ordered_json per = nlohmann::ordered_json::array();
  for (std::size_t r = 0; r < recordings.size(); ++r) {
    nlohmann::ordered_json one;
    one["recording"] = recordings[r].path;
    one["windows"] = study.windows[r].count();
    for (const ModelPrediction& m : study.models) one["plants"][m.model] = rmse_json(m.by_recording[r]);
    per.push_back(one);
  }
  j["recordings"] = per;
  return j;
}

bool write_prediction_figures(const std::string& dir, const PredictionSpec& spec, const PredictionStudy& study,
                              const std::vector<Recording>& recordings) {
  std::vector<Figure> figures;
  // RMSE against horizon.
  std::string csv = "horizon";
  for (const ModelPrediction& m : study.models) csv += "," + m.model + "_theta," + m.model + "_x_mm";
  csv += "\n";
  for (std::size_t h = 0; h < study.horizons.size(); ++h) {
    csv += format_number(study.horizons[h]);
    for (const ModelPrediction& m : study.models) {
      csv += "," + format_number(m.pooled.theta[h]) + "," + format_number(1000.0 * m.pooled.x[h]);
    }
    csv += "\n";
  }
  write_file_atomically((std::filesystem::path(dir) / "prediction-error.csv").string(), csv);
  Figure err{"prediction-error", "k-step prediction error, pooled over the recordings", 1000, 700, {}, true};
  PlotPanel theta{"", "horizon [s]", "θ RMSE [rad]", {"set key left top", "set grid"}, {}};
  PlotPanel x{"", "horizon [s]", "x RMSE [mm]", {"set key left top", "set grid"}, {}};
  for (std::size_t m = 0; m < study.models.size(); ++m) {
    const std::string style = std::string("linespoints lw 2 pt 7 lc rgb '") + kColours[m % 6] + "'";
    theta.series.push_back({"prediction-error.csv", "1:" + std::to_string(2 + 2 * m), study.models[m].label, style});
    x.series.push_back({"prediction-error.csv", "1:" + std::to_string(3 + 2 * m), study.models[m].label, style});
  }
  err.panels = {theta, x};
  figures.push_back(err);

  // Recorded against predicted over the longest horizon, a few windows of the first recording.
  if (!recordings.empty() && study.windows[0].count() > 0) {
    const Recording& rec = recordings[0];
    const PredictionWindows& w = study.windows[0];
    std::vector<std::unique_ptr<Predictor>> predictors;
    for (const std::string& m : spec.models) {
      predictors.push_back(std::make_unique<Predictor>(model_plan(spec.plan, m)));
    }
    std::vector<CartPoleState> path;
    for (std::size_t f = 0; f < kWindowFigures; ++f) {
      const std::size_t i = (w.count() - 1) * (2 * f + 1) / (2 * kWindowFigures);
      std::size_t last = w.start[i];
      for (std::size_t h = 0; h < w.horizons; ++h) {
        if (w.end[i * w.horizons + h] != kNoRow) last = std::max(last, w.end[i * w.horizons + h]);
      }
      std::vector<std::vector<CartPoleState>> paths;
      for (auto& p : predictors) {
        p->simulate(rec, w.start[i], last, path);
        paths.push_back(path);
      }
      std::string data = "t,recorded_theta,recorded_x_mm";
      for (const ModelPrediction& m : study.models) data += "," + m.model + "_theta," + m.model + "_x_mm";
      data += "\n";
      for (std::size_t k = w.start[i]; k <= last; ++k) {
        data += format_number(rec.t[k] - rec.t[w.start[i]]) + "," + format_number(rec.state[k].theta) + "," +
                format_number(1000.0 * rec.state[k].x);
        for (const auto& p : paths) {
          data += "," + format_number(p[k - w.start[i]].theta) + "," + format_number(1000.0 * p[k - w.start[i]].x);
        }
        data += "\n";
      }
      const std::string name = "window-" + std::to_string(f + 1);
      write_file_atomically((std::filesystem::path(dir) / (name + ".csv")).string(), data);
      Figure fig{name,
                 std::filesystem::path(rec.path).filename().string() + ", from t = " +
                     format_printf("%.2f", rec.t[w.start[i]] - rec.t.front()) + " s: recorded and predicted",
                 1000, 700, {}, true};
      const std::string file = name + ".csv";
      PlotPanel pt{"", "time from the window's start [s]", "θ [rad]", {"set key left top", "set grid"}, {}};
      PlotPanel px{"", "time from the window's start [s]", "x [mm]", {"set key left top", "set grid"}, {}};
      pt.series.push_back({file, "1:2", "recorded", "points pt 7 ps 0.8 lc rgb 'black'"});
      px.series.push_back({file, "1:3", "recorded", "points pt 7 ps 0.8 lc rgb 'black'"});
      for (std::size_t m = 0; m < study.models.size(); ++m) {
        const std::string style = std::string("lines lw 2 lc rgb '") + kColours[m % 6] + "'";
        pt.series.push_back({file, "1:" + std::to_string(4 + 2 * m), study.models[m].label, style});
        px.series.push_back({file, "1:" + std::to_string(5 + 2 * m), study.models[m].label, style});
      }
      fig.panels = {pt, px};
      figures.push_back(fig);
    }
  }
  const Gnuplot gnuplot;
  for (const DrawOutcome& o : gnuplot.draw_all(dir, figures, std::max(1u, spec.jobs))) {
    if (!o.error.empty()) throw std::runtime_error(o.error);
  }
  return gnuplot.available();
}

}  // namespace cartpole::analysis
