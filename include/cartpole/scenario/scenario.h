#pragma once
// Scenario: everything a rollout needs, one struct per TOML table. Every field
// has a default and a unit. The general tables are listed in
// scenario_schema.cpp; each component's own table ([controller.<name>],
// [plant.<name>], [reference.<name>], [disturbance.<name>]) comes from its
// registry entry. That one schema drives parsing, --set overrides,
// validation messages and the resolved scenario.toml a run writes.
//
// A scenario holds the parameters of every registered component, not only
// the selected ones, so `compare` and sweeps can switch components and the
// resolved scenario.toml repeats a run exactly.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/truth.h"
#include "cartpole/scenario/registry.h"
#include "cartpole/sim/actuator.h"
#include "cartpole/sim/rollout.h"
#include "cartpole/sim/sensor.h"

namespace cartpole {

// [sim]
struct SimParams {
  double duration = 10.0;        // rollout length [s]
  double dt = 1e-3;              // physics step [s]
  double control_period = 1e-3;  // zero-order-hold period of the controller [s]
  double max_abs_u = 1e5;        // |u| beyond this stops the run as diverged [N]
};

// [nominal]: the controllers' own model.
struct NominalSpec {
  NominalKind kind = NominalKind::kPaper;
  CartPoleParams params;
};

// [track]
// What happens at |x| = half_length: kStop ends the run as "track_limit";
// kBumper is a physical end stop in the engine (restitution, the run goes
// on); plants without one (the analytic ones) stop as with kStop.
enum class EndStop { kStop, kBumper };

struct TrackParams {
  double half_length = 0.0;  // [m]; 0 = endless
  EndStop end_stop = EndStop::kStop;
  double restitution = 0.5;  // rebound speed / impact speed at a bumper
};

// [metrics]
struct MetricsParams {
  double settle_band = 0.02;  // |e1| band for the settling time [rad]
};

// [log]
struct LogParams {
  // Keep every N-th control period's row in trajectory.csv (and the last);
  // metrics always use every period.
  std::uint64_t every = 1;
};

// Which component of one kind a scenario selects, and the parameters of
// every registered component of that kind (in registry order).
struct Selection {
  std::string name;
  std::vector<ParamSet> params;
};

struct Scenario {
  // The registry the scenario was made with; never null.
  std::shared_ptr<const Registry> registry;

  SimParams sim;
  CartPoleState initial{0.0, 0.0, 0.3, -0.2};  // [initial]: x, x_dot, theta, theta_dot
  Selection controller;   // controller.name, [controller.<name>]
  Selection plant;        // sim.plant, [plant.<name>]
  Selection reference;    // reference.kind, [reference.<name>]
  Selection disturbance;  // disturbance.kind, [disturbance.<name>]
  std::uint64_t disturbance_seed = 0;  // disturbance.seed
  DisturbanceChannel disturbance_channel = DisturbanceChannel::kPole;
  NominalSpec nominal;
  TruthSpec truth;
  ActuatorParams actuator;  // truth side: the controller does not know it
  SensorParams sensor;      // truth side
  TrackParams track;        // truth side; ignored on plants without a cart
  Task task = Task::kTrack; // task.kind: what "settled" and "fell" mean (sim/metrics.h)
  Constraints constraints;  // [constraints]: reported, never enforced
  MetricsParams metrics;
  LogParams log;

  // The parameters of a registered component; throws std::logic_error for a
  // name the registry does not have.
  [[nodiscard]] ParamSet& controller_params(std::string_view name);
  [[nodiscard]] const ParamSet& controller_params(std::string_view name) const;
  [[nodiscard]] ParamSet& plant_params(std::string_view name);
  [[nodiscard]] ParamSet& reference_params(std::string_view name);
  [[nodiscard]] ParamSet& disturbance_params(std::string_view name);

  // The selected components' entries and parameters.
  [[nodiscard]] const ControllerEntry& controller_entry() const;
  [[nodiscard]] const PlantEntry& plant_entry() const;
  [[nodiscard]] const ReferenceEntry& reference_entry() const;
  [[nodiscard]] const DisturbanceEntry& disturbance_entry() const;
  [[nodiscard]] const ParamSet& selected_controller_params() const;
  [[nodiscard]] const ParamSet& selected_plant_params() const;
  [[nodiscard]] const ParamSet& selected_reference_params() const;
  [[nodiscard]] const ParamSet& selected_disturbance_params() const;

  // Selects a component by name; throws InputError naming `what` (e.g.
  // "--controller") and the registered names.
  void select_controller(std::string_view name, const std::string& what = "--controller");
  void select_plant(std::string_view name, const std::string& what = "--plant");
};

// The defaults: the first registered component of each kind selected, every
// component's parameters at their defaults.
[[nodiscard]] Scenario make_scenario(std::shared_ptr<const Registry> registry);

// Reads a scenario file: its syntax, keys and each value's range. Throws
// InputError with one line "<file>: <key> ...: <allowed>" on any problem.
// The cross-key checks (validate_scenario) are compile's (app/run_plan.h),
// once the command line's --set and selections are applied.
[[nodiscard]] Scenario load_scenario(const std::string& path, std::shared_ptr<const Registry> registry);
// Parses TOML text; `origin` names it in messages.
[[nodiscard]] Scenario parse_scenario(std::string_view toml_text, const std::string& origin,
                                      std::shared_ptr<const Registry> registry);
// Applies "KEY=VALUE" (the CLI's --set). Throws InputError naming the key.
void apply_override(Scenario& scenario, std::string_view assignment);
// What the selected controller is built with: the nominal model, the
// control period, the constraints.
[[nodiscard]] ControllerContext controller_context(const Scenario& scenario);
// Cross-field checks (control period a multiple of dt, the selected
// controller's own check against `context`, the scenario's
// controller_context). compile() (app/run_plan.h) calls it, once per run,
// with the context it builds the controller with.
void validate_scenario(const Scenario& scenario, const ControllerContext& context, const std::string& origin);
// The same with the scenario's controller_context built here.
void validate_scenario(const Scenario& scenario, const std::string& origin);
// Every schema key, e.g. "truth.cart_static", in the schema's order.
[[nodiscard]] std::vector<std::string> schema_keys(const Scenario& scenario);
// A schema key's value, typed: a real, an integer (seeds, delay_periods), a
// boolean, or text (a file name, or the chosen name of a choice).
using KeyValue = std::variant<double, std::uint64_t, bool, std::string>;
// The value of `key`; nullopt when it is not a schema key.
[[nodiscard]] std::optional<KeyValue> key_value(const Scenario& scenario, std::string_view key);
// True when `key` is a schema key holding an integer (seeds, delay_periods).
[[nodiscard]] bool is_integer_key(const Scenario& scenario, std::string_view key);
// The scenario as TOML with every key, so that a run can be repeated exactly.
[[nodiscard]] std::string to_toml(const Scenario& scenario);

// One schema key: what `list`, --help and reports print.
struct KeyInfo {
  std::string key;
  std::string value;    // the current value as TOML text
  std::string unit;     // unit and equation, may be empty
  std::string allowed;  // range or choices
};
// Every key of `params` (relative keys), with its value, unit and range.
[[nodiscard]] std::vector<KeyInfo> describe_keys(const ParamSet& params);
// Every key of the scenario, in schema order, with full dotted names.
[[nodiscard]] std::vector<KeyInfo> describe_keys(const Scenario& scenario);

}  // namespace cartpole
