// cartpole linearize SCENARIO [--set KEY=VALUE]... [--at x,x_dot,theta,theta_dot] [--force U]
//                    [--plant P] [--json]
// The scenario's nominal model linearized at a point: continuous A, B, their
// zero-order hold at sim.control_period, the eigenvalues of A and, with
// --plant, the same Jacobians measured on that plant (e.g. Bullet) by
// differences, so the model and the engine can be compared.
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/plants.h"
#include "cartpole/base/errors.h"
#include "cartpole/model/eigenvalues.h"
#include "cartpole/model/linearization.h"
#include "cartpole/scenario/scenario.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

constexpr const char* kLegend =
    "state z = (x [m], x_dot [m/s], theta [rad], theta_dot [rad/s]), input u = cart force [N]; "
    "theta > 0 counter-clockwise, +F gives +theta_ddot near upright";

StateVector parse_at(const std::string& text) {
  StateVector z = StateVector::Zero();
  if (text.empty()) return z;
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  bool ok = true;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      const double v = std::stod(item, &used);
      while (used < item.size() && item[used] == ' ') ++used;
      if (used != item.size() || !std::isfinite(v)) ok = false;
      values.push_back(v);
    } catch (const std::exception&) {
      ok = false;
    }
  }
  if (!text.empty() && text.back() == ',') ok = false;
  if (!ok || values.size() != 4) {
    throw InputError("--at '" + text +
                     "': allowed: four finite numbers x,x_dot,theta,theta_dot (e.g. --at 0,0,0.1,0)");
  }
  for (int i = 0; i < 4; ++i) z[i] = values[static_cast<std::size_t>(i)];
  return z;
}

CartPoleState to_state(const StateVector& z) { return {z[0], z[1], z[2], z[3]}; }

StateVector to_vector(const CartPoleState& s) { return {s.x, s.x_dot, s.theta, s.theta_dot}; }

// z_dot of the plant at (z, u), measured with forward steps only (a plant
// cannot step backwards): g(h) = (z(h) - z) / h = F + O(h), and the
// Richardson combination 2 g(h/2) - g(h) = F + O(h^2).
StateVector engine_derivative(Plant& plant, const StateVector& z, double u, double h) {
  const auto g = [&](double step) {
    plant.reset(to_state(z));
    plant.step(PlantInput{u, 0.0}, step);
    StateVector after = to_vector(plant.state());
    if (!plant.has_cart()) after.head<2>() = z.head<2>();  // no cart: x, x_dot are NaN
    return StateVector((after - z) / step);
  };
  StateVector f = 2.0 * g(0.5 * h) - g(h);
  if (!plant.has_cart()) f.head<2>().setConstant(std::nan(""));
  return f;
}

// Richardson step of the engine derivative and central-difference step of
// the Jacobian; see the report of `linearize --plant bullet` for the
// resulting agreement (~1e-7 on the exact model).
constexpr double kEngineStep = 1e-5;     // [s]
constexpr double kJacobianStep = 1e-5;   // state units and N

std::string number(double v) {
  if (std::isnan(v)) return "n/a";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v + 0.0);  // + 0.0: no "-0"
  return text;
}

template <class Matrix>
nlohmann::ordered_json matrix_json(const Matrix& m) {
  nlohmann::ordered_json out = nlohmann::ordered_json::array();
  for (int i = 0; i < m.rows(); ++i) {
    if (m.cols() == 1) {
      out.push_back(std::isnan(m(i, 0)) ? nlohmann::ordered_json() : nlohmann::ordered_json(m(i, 0)));
      continue;
    }
    nlohmann::ordered_json row = nlohmann::ordered_json::array();
    for (int j = 0; j < m.cols(); ++j) {
      row.push_back(std::isnan(m(i, j)) ? nlohmann::ordered_json() : nlohmann::ordered_json(m(i, j)));
    }
    out.push_back(row);
  }
  return out;
}

template <class Matrix>
void print_matrix(const char* label, const Matrix& m) {
  std::printf("%s =\n", label);
  for (int i = 0; i < m.rows(); ++i) {
    std::printf("  [");
    for (int j = 0; j < m.cols(); ++j) std::printf(" %15s", number(m(i, j)).c_str());
    std::printf(" ]\n");
  }
}

// Largest |engine - model| over the entries the engine defines.
double max_abs_diff(const LinearModel& engine, const LinearModel& model) {
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (!std::isnan(engine.A(i, j))) worst = std::max(worst, std::abs(engine.A(i, j) - model.A(i, j)));
    }
    if (!std::isnan(engine.B(i))) worst = std::max(worst, std::abs(engine.B(i) - model.B(i)));
  }
  return worst;
}

}  // namespace

int linearize_command(const LinearizeOptions& o) {
  Scenario scenario = load_builtin_scenario(o.scenario);
  for (const std::string& assignment : o.overrides) apply_override(scenario, assignment);
  if (!o.plant.empty()) scenario.select_plant(o.plant);
  const RunPlan plan = compile(scenario, o.scenario);
  const StateVector z = parse_at(o.at);
  if (!std::isfinite(o.force)) throw InputError("--force: allowed: a finite number [N]");

  const NominalModel& model = plan.rollout.nominal;
  const LinearModel continuous = linearize(model, z, o.force);
  const double period = scenario.sim.control_period;
  const LinearModel discrete = discretize_zoh(continuous, period);
  const Eigen::Vector4cd poles = eigenvalues(continuous.A);

  LinearModel engine{};
  bool have_engine = false;
  double diff = 0.0;
  std::string plant_name;
  if (!o.plant.empty()) {
    const std::unique_ptr<Plant> plant = make_plant(plan);
    plant_name = std::string(plant->name());
    const Dynamics dynamics = [&plant](const StateVector& zz, double u) {
      return engine_derivative(*plant, zz, u, kEngineStep);
    };
    engine = linearize_numerically(dynamics, z, o.force, kJacobianStep);
    have_engine = true;
    diff = max_abs_diff(engine, continuous);
  }

  if (o.json) {
    nlohmann::ordered_json j;
    j["scenario"] = o.scenario;
    j["nominal_model"] = std::string(to_string(scenario.nominal.kind));
    j["control_period"] = period;
    j["A"] = matrix_json(continuous.A);
    j["B"] = matrix_json(continuous.B);
    j["Ad"] = matrix_json(discrete.A);
    j["Bd"] = matrix_json(discrete.B);
    j["eigenvalues"] = nlohmann::ordered_json::array();
    for (int i = 0; i < 4; ++i) j["eigenvalues"].push_back({{"re", poles[i].real()}, {"im", poles[i].imag()}});
    j["at"] = {{"x", z[0]}, {"x_dot", z[1]}, {"theta", z[2]}, {"theta_dot", z[3]}, {"force", o.force}};
    if (have_engine) {
      j["plant"] = plant_name;
      j["engine_A"] = matrix_json(engine.A);
      j["engine_B"] = matrix_json(engine.B);
      j["max_abs_diff"] = diff;
    } else {
      j["plant"] = nullptr;
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  std::printf("%s\n", kLegend);
  std::printf("nominal model '%s' at z = (%s, %s, %s, %s), u = %s N\n",
              std::string(to_string(scenario.nominal.kind)).c_str(), number(z[0]).c_str(),
              number(z[1]).c_str(), number(z[2]).c_str(), number(z[3]).c_str(), number(o.force).c_str());
  print_matrix("A (continuous, z_dot = A z + B u)", continuous.A);
  print_matrix("B", continuous.B);
  const std::string zoh = "Ad (zero-order hold, T = " + number(period) + " s)";
  print_matrix(zoh.c_str(), discrete.A);
  print_matrix("Bd", discrete.B);
  std::printf("eigenvalues of A [1/s]:");
  for (int i = 0; i < 4; ++i) {
    std::printf(" %s%+.9gi", number(poles[i].real()).c_str(), poles[i].imag());
  }
  std::printf("\n");
  if (have_engine) {
    const std::string head = "engine A (plant '" + plant_name + "', central differences)";
    print_matrix(head.c_str(), engine.A);
    print_matrix("engine B", engine.B);
    LinearModel delta{engine.A - continuous.A, engine.B - continuous.B};
    print_matrix("engine minus model, A", delta.A);
    print_matrix("engine minus model, B", delta.B);
    std::printf("engine minus model: max |diff| = %.3g\n", diff);
    if (scenario.nominal.kind == NominalKind::kPaper) {
      std::printf("engine minus model: nominal.model = paper keeps the paper's b, (m_c+m_p) = %s times the "
                  "true gain, so B differs; --set nominal.model=exact compares the rigid-body model\n",
                  number(scenario.nominal.params.cart_mass + scenario.nominal.params.pole_mass).c_str());
    }
  }
  return 0;
}

}  // namespace cartpole::cli
