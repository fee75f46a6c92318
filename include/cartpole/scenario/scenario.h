#pragma once
// Scenario: everything a rollout needs, one struct per TOML table. Every field
// has a default and a unit; scenario_schema.cpp lists each key with its
// allowed range, and that one list drives parsing, --set overrides,
// validation messages and the resolved scenario.toml a run writes.

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "cartpole/control/afotvsmc.h"
#include "cartpole/control/aftsmc_do.h"
#include "cartpole/control/simple_controllers.h"
#include "cartpole/model/cartpole_params.h"
#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/bullet_integrator.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"
#include "cartpole/sim/sensor.h"

namespace cartpole {

enum class PlantKind { kPaper, kExact, kBullet, kDoubleIntegrator };
enum class ControllerKind { kAftsmcDo, kAfotvsmc, kPassive, kOpenLoop };
enum class DisturbanceChannel { kPole, kCartForce };

[[nodiscard]] std::string_view to_string(PlantKind kind);
[[nodiscard]] std::string_view to_string(ControllerKind kind);
// Throws InputError listing the allowed names.
[[nodiscard]] PlantKind parse_plant_kind(std::string_view name);
[[nodiscard]] ControllerKind parse_controller_kind(std::string_view name);

// [sim]
struct SimParams {
  double duration = 10.0;        // rollout length [s]
  double dt = 1e-3;              // physics step [s]
  double control_period = 1e-3;  // zero-order-hold period of the controller [s]
  double max_abs_u = 1e5;        // |u| beyond this stops the run as diverged [N]
  PlantKind plant = PlantKind::kPaper;
};

// [nominal]: the controllers' own model.
struct NominalSpec {
  NominalKind kind = NominalKind::kPaper;
  CartPoleParams params;
};

// [truth]: the plant's true parameters. NaN body values mean "from the URDF".
struct TruthSpec {
  std::string urdf;  // path; empty = the shipped assets/cartpole.urdf
  // cart_mass, pole_mass, pole_length: NaN until resolved from the URDF.
  CartPoleParams params{kFromUrdf, kFromUrdf, kFromUrdf, 9.81};
  Friction friction;
  static constexpr double kFromUrdf = std::numeric_limits<double>::quiet_NaN();
};

// [bullet]
struct BulletSpec {
  BulletIntegrator integrator = BulletIntegrator::kRk4;
};

// [track]
struct TrackParams {
  double half_length = 0.0;  // |x| beyond this stops the run as "track_limit" [m]; 0 = endless
};

// [metrics]
struct MetricsParams {
  double settle_band = 0.02;  // |e1| band for the settling time [rad]
};

struct Scenario {
  SimParams sim;
  CartPoleState initial{0.0, 0.0, 0.3, -0.2};  // [initial]: x, x_dot, theta, theta_dot
  ControllerKind controller = ControllerKind::kAftsmcDo;  // controller.name
  AftsmcDoParams aftsmc_do;   // [controller.aftsmc-do]
  AfotvsmcParams afotvsmc;    // [controller.afotvsmc]
  OpenLoopParams open_loop;   // [controller.open-loop]
  NominalSpec nominal;
  TruthSpec truth;
  ReferenceParams reference;
  DisturbanceParams disturbance;
  DisturbanceChannel disturbance_channel = DisturbanceChannel::kPole;
  BulletSpec bullet;
  ActuatorParams actuator;  // truth side: the controller does not know it
  SensorParams sensor;      // truth side
  TrackParams track;        // truth side; ignored on plants without a cart
  MetricsParams metrics;
};

// Reads and validates a scenario file. Throws InputError with one line
// "<file>: <key> ...: <allowed>" on any problem.
[[nodiscard]] Scenario load_scenario(const std::string& path);
// Parses TOML text; `origin` names it in messages.
[[nodiscard]] Scenario parse_scenario(std::string_view toml_text, const std::string& origin);
// Applies "KEY=VALUE" (the CLI's --set). Throws InputError naming the key.
void apply_override(Scenario& scenario, std::string_view assignment);
// Cross-field checks (p > q, control period a multiple of dt, ...).
void validate_scenario(const Scenario& scenario, const std::string& origin);
// True when `key` is a schema key holding an integer (seeds, delay_periods).
[[nodiscard]] bool is_integer_key(std::string_view key);
// The scenario as TOML with every key, so that a run can be repeated exactly.
[[nodiscard]] std::string to_toml(const Scenario& scenario);

}  // namespace cartpole
