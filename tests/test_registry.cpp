// The registries: every registered component parses, round-trips through
// scenario.toml and runs; a controller defined only in this file, added to a
// copy of the built-in registry, runs through run_scenario with its
// telemetry as trajectory columns, without touching any other source file.
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/errors.h"
#include "cartpole/scenario/scenario.h"
#include "registry_names.h"

namespace cartpole {
namespace {

// u = -gain theta_dot: a damper on the pole, with one signal.
struct DamperParams {
  double gain = 2.0;  // [N s/rad]
};
void describe_params(DamperParams& p, ParamVisitor& v) { v.real("gain", p.gain, kNonNegative, "N s/rad"); }

class DamperController final : public Controller {
 public:
  explicit DamperController(const DamperParams& p) : p_(p) {}
  static constexpr std::array<SignalSpec, 1> kSignals{{{"damping_force", "N", "-gain theta_dot"}}};
  [[nodiscard]] std::string_view name() const override { return "test-damper"; }
  void reset(const Observation&, const ReferenceSample&) override { last_ = 0.0; }
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample&, double) override {
    last_ = -p_.gain * obs.theta_dot;
    return last_;
  }
  [[nodiscard]] std::span<const SignalSpec> signals() const override { return kSignals; }
  void telemetry(std::span<double> values) const override { values[0] = last_; }

 private:
  DamperParams p_;
  double last_ = 0.0;
};

ControllerEntry damper_entry() {
  ControllerEntry e;
  e.name = "test-damper";
  e.description = "a pole damper defined in a test";
  e.params = ParamSet(DamperParams{});
  e.signals.assign(DamperController::kSignals.begin(), DamperController::kSignals.end());
  e.make = [](const ParamSet& p, const ControllerContext&) -> std::unique_ptr<Controller> {
    return std::make_unique<DamperController>(p.get<DamperParams>());
  };
  return e;
}

std::shared_ptr<const Registry> registry_with_damper() {
  Registry r = copy_builtin_registry();
  r.controllers.add(damper_entry());
  return std::make_shared<const Registry>(std::move(r));
}

TEST(Registry, ATestControllerRunsThroughRunScenarioWithItsSignalsAsColumns) {
  Scenario s = parse_scenario(
      "[sim]\nduration = 0.5\nplant = \"exact\"\n[controller]\nname = \"test-damper\"\n"
      "[controller.test-damper]\ngain = 3.0\n",
      "damper.toml", registry_with_damper());
  const RunOutcome o = run_scenario(s);
  ASSERT_EQ(o.result.status, RolloutStatus::kOk) << o.result.reason;
  const std::optional<std::span<const double>> force = o.result.trajectory.column_named("damping_force");
  ASSERT_TRUE(force.has_value());
  const std::span<const double> theta_dot = o.result.trajectory.column(Column::kThetaDotMeas);
  for (std::size_t k = 0; k < force->size(); k += 50) EXPECT_DOUBLE_EQ((*force)[k], -3.0 * theta_dot[k]);
  EXPECT_EQ(o.controller, "test-damper");
  EXPECT_EQ(o.gains.get<DamperParams>().gain, 3.0);
  EXPECT_EQ(summary_json(o)["gains"]["gain"], 3.0);
  // The new table is part of the resolved scenario, and reads back.
  const std::string toml = to_toml(o.scenario);
  EXPECT_NE(toml.find("[controller.test-damper]\ngain = 3.0"), std::string::npos) << toml;
  EXPECT_EQ(to_toml(parse_scenario(toml, "resolved.toml", registry_with_damper())), toml);
}

// Throws from update() once t reaches 0.1 s; `abort` throws ControllerAbort instead.
class ThrowingController final : public Controller {
 public:
  explicit ThrowingController(bool abort) : abort_(abort) {}
  [[nodiscard]] std::string_view name() const override { return "test-throws"; }
  void reset(const Observation&, const ReferenceSample&) override {}
  [[nodiscard]] double update(const Observation& obs, const ReferenceSample&, double) override {
    if (obs.t < 0.1) return 0.0;
    if (abort_) throw ControllerAbort("stop everything");
    throw std::runtime_error("gain table has no entry for t = 0.1");
  }

 private:
  bool abort_;
};

ControllerEntry throwing_entry(const std::string& name, bool abort) {
  ControllerEntry e;
  e.name = name;
  e.description = "throws at t = 0.1 s";
  e.make = [abort](const ParamSet&, const ControllerContext&) -> std::unique_ptr<Controller> {
    return std::make_unique<ThrowingController>(abort);
  };
  return e;
}

Scenario short_exact_run() {
  Scenario s = default_scenario();
  s.sim.duration = 0.5;
  s.select_plant("exact");
  return s;
}

TEST(Registry, AControllerThatThrowsEndsItsRunAsControllerErrorWithTheText) {
  Scenario s = with_controllers(short_exact_run(), {throwing_entry("test-throws", false)});
  s.select_controller("test-throws");
  const RunOutcome o = run_scenario(s);
  const nlohmann::ordered_json summary = summary_json(o);
  EXPECT_EQ(o.result.status, RolloutStatus::kControllerError);
  EXPECT_EQ(summary["status"], "controller_error");
  EXPECT_EQ(summary["reason"], "gain table has no entry for t = 0.1");
  ASSERT_TRUE(o.result.stopped_at.has_value());
  EXPECT_NEAR(*o.result.stopped_at, 0.1, 1e-9);
  EXPECT_TRUE(summary["diverged_at"].is_null());
  EXPECT_TRUE(summary["metrics"]["settling_time"].is_null());
  // The failing sample is the last row, without a command.
  EXPECT_TRUE(std::isnan(o.result.trajectory.column(Column::kUCommand).back()));
  EXPECT_EQ(summary["controller"], "test-throws");
}

TEST(Registry, AControllerAbortLeavesTheLoop) {
  Scenario s = with_controllers(short_exact_run(), {throwing_entry("test-aborts", true)});
  s.select_controller("test-aborts");
  EXPECT_THROW((void)run_scenario(s), ControllerAbort);
}

TEST(Registry, WithControllersKeepsEveryRegisteredOneAndItsParameters) {
  Scenario base = short_exact_run();
  const Scenario s = with_controllers(base, {throwing_entry("python:Extra", false)});
  EXPECT_EQ(s.registry->controllers.entries().size(), base.registry->controllers.entries().size() + 1);
  EXPECT_EQ(s.controller.name, base.controller.name);
  // The resolved text names the new controller among the choices and is otherwise the base's.
  std::string toml = to_toml(s);
  const std::string added = ", \"python:Extra\"";
  const std::size_t at = toml.find(added);
  ASSERT_NE(at, std::string::npos) << toml;
  EXPECT_EQ(toml.erase(at, added.size()), to_toml(base));
  EXPECT_THROW((void)with_controllers(base, {throwing_entry("lqr", false)}), std::logic_error);
}

TEST(Registry, ARunFolderOfAPythonControllerParsesAndRefusesToBeBuilt) {
  Scenario s = with_controllers(short_exact_run(), {throwing_entry("python:SwingUp", false)});
  s.select_controller("python:SwingUp");
  const Scenario back = parse_run_scenario(to_toml(s), "run/scenario.toml");
  EXPECT_EQ(back.controller.name, "python:SwingUp");
  EXPECT_EQ(back.plant.name, "exact");
  try {
    (void)run_scenario(back);
    FAIL() << "built a Python controller from a file";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "run/scenario.toml: controller.name = \"python:SwingUp\" was an object written "
                                     "in Python; a run folder cannot re-create it (run it again from Python)");
  }
  // Another unknown name is the parser's usual message.
  EXPECT_THROW((void)parse_run_scenario("[controller]\nname = \"test-damper\"\n", "x.toml"), InputError);
}

TEST(Registry, TheBuiltInRegistryDoesNotKnowTheTestController) {
  try {
    (void)parse_scenario("[controller]\nname = \"test-damper\"\n", "x.toml", builtin_registry());
    FAIL() << "parsed an unregistered controller";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("x.toml: controller.name = \"test-damper\": must be one of \"aftsmc-do\"", 0),
              0u)
        << e.what();
  }
}

// Every registered name selects, round-trips through scenario.toml and runs
// a short rollout on the exact plant, in scenarios parsed against `registry`.
template <class Entry, class Select>
void expect_each_selectable(const std::shared_ptr<const Registry>& registry, const ComponentList<Entry>& list,
                            const std::string& key, Select select) {
  for (const Entry& entry : list.entries()) {
    Scenario s = make_scenario(registry);
    apply_override(s, key + "=" + entry.name);
    EXPECT_EQ(select(s), entry.name);
    const Scenario back = parse_scenario(to_toml(s), "resolved.toml", registry);
    EXPECT_EQ(select(back), entry.name) << key;
    apply_override(s, "sim.duration=0.05");
    const RunOutcome o = run_scenario(s);
    EXPECT_EQ(o.result.trajectory.rows(), 51u) << key << " = " << entry.name << ": " << o.result.reason;
  }
}

void expect_every_name_selectable(const std::shared_ptr<const Registry>& registry) {
  const Registry& r = *registry;
  expect_each_selectable(registry, r.controllers, "controller.name",
                         [](const Scenario& s) { return s.controller.name; });
  expect_each_selectable(registry, r.plants, "sim.plant", [](const Scenario& s) { return s.plant.name; });
  expect_each_selectable(registry, r.references, "reference.kind",
                         [](const Scenario& s) { return s.reference.name; });
  expect_each_selectable(registry, r.disturbances, "disturbance.kind",
                         [](const Scenario& s) { return s.disturbance.name; });
}

// An unknown controller name, from --controller and from a file, lists every
// registered one; an unknown key lists the keys of its table.
void expect_unknown_names_list_the_registered_ones(const std::shared_ptr<const Registry>& registry) {
  const std::string one_of = test::must_be_one_of(registry->controllers);
  Scenario s = make_scenario(registry);
  try {
    s.select_controller("mpc");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--controller mpc: " + one_of);
  }
  try {
    (void)parse_scenario("[controller]\nname = \"mpc\"\n", "bad.toml", registry);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "bad.toml: controller.name = \"mpc\": " + one_of);
  }
  try {
    apply_override(s, "controller.smc.lamda=3");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--set controller.smc.lamda=3: unknown key 'controller.smc.lamda'; "
                                          "keys of [controller.smc] are ",
                                          0),
              0u)
        << e.what();
  }
}

TEST(Registry, EveryRegisteredNameParsesRoundTripsAndRuns) { expect_every_name_selectable(builtin_registry()); }

TEST(Registry, AnUnknownNameOrKeyListsTheRegisteredOnes) {
  expect_unknown_names_list_the_registered_ones(builtin_registry());
}

// Adding a controller (here one defined only in this file) keeps the
// registry-wide checks true: they read the registry, not a list of their own.
TEST(Registry, TheRegistryWideChecksHoldWithATestControllerAdded) {
  const std::shared_ptr<const Registry> registry = registry_with_damper();
  ASSERT_EQ(registry->controllers.entries().size(), builtin_registry()->controllers.entries().size() + 1);
  EXPECT_EQ(registry->controllers.entries().back().name, "test-damper");
  expect_every_name_selectable(registry);
  expect_unknown_names_list_the_registered_ones(registry);
  EXPECT_NE(test::must_be_one_of(registry->controllers).find(", \"test-damper\""), std::string::npos);
}

TEST(Registry, ADuplicateNameIsRefused) {
  Registry r = copy_builtin_registry();
  EXPECT_THROW(r.controllers.add(r.controllers.entries().front()), std::logic_error);
}

}  // namespace
}  // namespace cartpole
