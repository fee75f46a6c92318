#include "cartpole/app/prediction.h"

#include <algorithm>
#include <cmath>

#include "cartpole/app/plants.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/sim/replay_controller.h"

namespace cartpole {

namespace {

double median_interval(const std::vector<double>& t) {
  std::vector<double> d(t.size() - 1);
  for (std::size_t k = 0; k + 1 < t.size(); ++k) d[k] = t[k + 1] - t[k];
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

RunPlan nominal_prediction_plan(const RunPlan& base) {
  const Scenario& s = base.scenario;
  Scenario n = s;
  n.truth.params = s.nominal.params;
  n.truth.friction = Friction{};
  n.truth.engine = EngineTruth{};
  n.track = TrackParams{};
  n.actuator = ActuatorParams{};
  n.select_plant("exact", "the nominal model");
  return compile(base, n, "the nominal model");
}

PredictionWindows make_windows(const Recording& rec, const std::vector<double>& horizons, std::size_t stride) {
  PredictionWindows w;
  w.horizons = horizons.size();
  const double tolerance = 0.5 * median_interval(rec.t);
  for (std::size_t i = 0; i < rec.size(); i += std::max<std::size_t>(stride, 1)) {
    std::vector<std::size_t> ends;
    bool any = false;
    for (double h : horizons) {
      const double target = rec.t[i] + h;
      const auto above = std::lower_bound(rec.t.begin() + static_cast<std::ptrdiff_t>(i), rec.t.end(), target);
      std::size_t j = static_cast<std::size_t>(above - rec.t.begin());
      if (j == rec.size() || (j > i + 1 && target - rec.t[j - 1] < rec.t[j] - target)) --j;
      const bool counts = j > i && std::abs(rec.t[j] - target) <= tolerance;
      ends.push_back(counts ? j : kNoRow);
      any = any || counts;
    }
    if (!any) continue;
    w.start.push_back(i);
    w.end.insert(w.end.end(), ends.begin(), ends.end());
  }
  return w;
}

Predictor::Predictor(const RunPlan& plan)
    : plant_(make_plant(plan)),
      actuator_(plan.scenario.actuator),
      dt_(plan.scenario.sim.dt),
      delay_(static_cast<double>(actuator_.delay_periods) * plan.scenario.sim.control_period) {}

void Predictor::simulate(const Recording& rec, std::size_t start, std::size_t last, std::vector<CartPoleState>& out) {
  out.clear();
  plant_->reset(rec.state[start]);
  out.push_back(rec.state[start]);
  Actuator actuator(actuator_);
  std::size_t cursor = 0;
  const double t0 = rec.t.front();
  // The command in force at t - delay, just before the window starts.
  const double before = rec.t[start] - delay_ - t0 - 1e-6;
  actuator.settle(before < 0.0 ? 0.0 : held_command(rec.t, rec.command, before, cursor));
  for (std::size_t k = start; k < last; ++k) {
    const double span = rec.t[k + 1] - rec.t[k];
    const auto steps = static_cast<std::size_t>(std::max(1.0, std::ceil(span / dt_ - 1e-9)));
    const double h = span / static_cast<double>(steps);
    for (std::size_t s = 0; s < steps; ++s) {
      const double at = rec.t[k] + static_cast<double>(s) * h - delay_ - t0;
      const double command = delay_ == 0.0 ? rec.command[k] : held_command(rec.t, rec.command, at, cursor);
      plant_->step(PlantInput{actuator.apply(command, h), 0.0}, h);
    }
    out.push_back(plant_->state());
  }
}

PredictionErrors Predictor::errors(const Recording& rec, const PredictionWindows& w) {
  PredictionErrors e;
  e.theta.assign(w.end.size(), std::nan(""));
  e.x.assign(w.end.size(), std::nan(""));
  for (std::size_t i = 0; i < w.count(); ++i) {
    std::size_t last = w.start[i];
    for (std::size_t h = 0; h < w.horizons; ++h) {
      const std::size_t j = w.end[i * w.horizons + h];
      if (j != kNoRow) last = std::max(last, j);
    }
    simulate(rec, w.start[i], last, path_);
    for (std::size_t h = 0; h < w.horizons; ++h) {
      const std::size_t j = w.end[i * w.horizons + h];
      if (j == kNoRow) continue;
      const CartPoleState& p = path_[j - w.start[i]];
      e.theta[i * w.horizons + h] = wrap_angle(p.theta - rec.state[j].theta);
      e.x[i * w.horizons + h] = p.x - rec.state[j].x;
    }
  }
  return e;
}

HorizonRmse pooled_rmse(const std::vector<const PredictionErrors*>& errors, std::size_t horizons) {
  HorizonRmse r;
  r.theta.assign(horizons, 0.0);
  r.x.assign(horizons, 0.0);
  r.windows.assign(horizons, 0);
  for (const PredictionErrors* e : errors) {
    for (std::size_t k = 0; k < e->theta.size(); ++k) {
      if (std::isnan(e->theta[k]) && std::isnan(e->x[k])) continue;
      const std::size_t h = k % horizons;
      r.theta[h] += e->theta[k] * e->theta[k];
      r.x[h] += e->x[k] * e->x[k];
      ++r.windows[h];
    }
  }
  for (std::size_t h = 0; h < horizons; ++h) {
    const double n = static_cast<double>(r.windows[h]);
    r.theta[h] = r.windows[h] > 0 ? std::sqrt(r.theta[h] / n) : std::nan("");
    r.x[h] = r.windows[h] > 0 ? std::sqrt(r.x[h] / n) : std::nan("");
  }
  return r;
}

}  // namespace cartpole
