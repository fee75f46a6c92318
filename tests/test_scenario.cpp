// Scenario parsing, --set overrides and their error messages.
#include <string>

#include <gtest/gtest.h>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/control/aftsmc_do.h"
#include "cartpole/scenario/scenario.h"
#include "cartpole/base/errors.h"
#include "registry_names.h"

namespace cartpole {
namespace {

// The InputError message for `toml`, or "" when it parses.
std::string error_of(const std::string& toml) {
  try {
    validate_scenario(parse_scenario(toml, "bad.toml", builtin_registry()), "bad.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string override_error(const std::string& assignment) {
  Scenario s = default_scenario();
  try {
    apply_override(s, assignment);
    validate_scenario(s, "--set");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Scenario, EmptyFileGivesThePaperDefaults) {
  const Scenario s = parse_scenario("", "empty.toml", builtin_registry());
  EXPECT_EQ(s.sim.duration, 10.0);
  EXPECT_EQ(s.initial.theta, 0.3);
  EXPECT_EQ(s.initial.theta_dot, -0.2);
  EXPECT_EQ(s.controller_params("aftsmc-do").get<AftsmcDoParams>().gamma1, 0.8);
  EXPECT_EQ(s.controller_params("aftsmc-do").get<AftsmcDoParams>().gamma2, 1.3);
  EXPECT_EQ(s.controller.name, "aftsmc-do");
  EXPECT_EQ(s.reference.name, "paper");
  EXPECT_EQ(s.disturbance.name, "paper");
}

TEST(Scenario, ReadsValuesAndIntegersAsReals) {
  const Scenario s = parse_scenario(
      "[sim]\nduration = 5\n[controller]\nname = \"afotvsmc\"\n[controller.aftsmc-do]\nk1 = 6.5\n"
      "[disturbance]\nseed = 17\n",
      "x.toml", builtin_registry());
  EXPECT_EQ(s.sim.duration, 5.0);
  EXPECT_EQ(s.controller.name, "afotvsmc");
  EXPECT_EQ(s.controller_params("aftsmc-do").get<AftsmcDoParams>().k1, 6.5);
  EXPECT_EQ(s.disturbance_seed, 17u);
}

TEST(Scenario, BadFilesGiveOneLineNamingKeyAndRange) {
  EXPECT_EQ(error_of("[controller.aftsmc-do]\ngama1 = 0.5\n"),
            "bad.toml: unknown key 'controller.aftsmc-do.gama1'; keys of [controller.aftsmc-do] are "
            "alpha1, alpha2, p, q, k1, k2, gamma1, gamma2, tau, delta, rho_max, chi, rho_hat0, "
            "b_floor, law, sigma_estimator, sigma_tau");
  EXPECT_EQ(error_of("[controller.aftsmc-do]\ngamma1 = 1.0\n"),
            "bad.toml: controller.aftsmc-do.gamma1 = 1.0: must be a finite number in (0, 1)");
  EXPECT_EQ(error_of("[sim]\nduration = \"long\"\n"),
            "bad.toml: sim.duration must be a finite number in (0, inf), got a string");
  EXPECT_EQ(error_of("[initial]\ntheta = nan\n"),
            "bad.toml: initial.theta = nan: must be a finite number in (-inf, inf)");
  EXPECT_EQ(error_of("[nominal]\npole_mass = -0.1\n"),
            "bad.toml: nominal.pole_mass = -0.1: must be a finite number in (0, inf)");
  EXPECT_EQ(error_of("[truth]\ncart_mass = -1\n"),
            "bad.toml: truth.cart_mass = -1.0: must be a finite number in (0, inf), or nan to take it "
            "from the URDF");
  EXPECT_EQ(error_of("[controller]\nname = \"mpc\"\n"),
            "bad.toml: controller.name = \"mpc\": " + test::must_be_one_of(builtin_registry()->controllers));
  EXPECT_EQ(error_of("[controller.aftsmc-do]\np = 1\nq = 2\n"),
            "bad.toml: controller.aftsmc-do.p = 1.0 must exceed controller.aftsmc-do.q = 2.0 (17)");
  EXPECT_EQ(error_of("[sim]\ndt = 0.001\ncontrol_period = 0.0015\n"),
            "bad.toml: sim.control_period = 0.0015 must be a whole multiple (>= 1) of sim.dt = 0.001");
  EXPECT_EQ(error_of("[simulation]\nduration = 1\n"),
            "bad.toml: unknown key 'simulation.duration'; the tables are actuator, constraints, controller, "
            "disturbance, initial, log, metrics, nominal, plant, reference, sensor, sim, task, track, truth");
  // A table given as an array of tables or as a value: not an unknown key,
  // though the message listed it among the tables.
  EXPECT_EQ(error_of("[[sim]]\nduration = 1\n"),
            "bad.toml: 'sim' is a table ([sim]), not a value or an array of tables; keys of [sim] are duration, dt, "
            "control_period, max_abs_u, plant");
  EXPECT_EQ(error_of("sim = 1\n"), error_of("[[sim]]\nduration = 1\n"));
  EXPECT_EQ(error_of("[sim\n"), "bad.toml:1:5: TOML syntax error: Error while parsing table header: "
                                "expected ']', saw '\\n'");
}

TEST(Scenario, OverridesNameTheKeyAndTheRange) {
  EXPECT_EQ(override_error("controller.aftsmc-do.gamma1=1.5"),
            "--set controller.aftsmc-do.gamma1=1.5: must be a finite number in (0, 1)");
  EXPECT_EQ(override_error("sim.durration=3"),
            "--set sim.durration=3: unknown key 'sim.durration'; keys of [sim] are duration, dt, "
            "control_period, max_abs_u, plant");
  EXPECT_EQ(override_error("initial.theta=abc"),
            "--set initial.theta=abc: is not a number: must be a finite number in (-inf, inf)");
  EXPECT_EQ(override_error("initial.theta=nan"),
            "--set initial.theta=nan: must be a finite number in (-inf, inf)");
  EXPECT_EQ(override_error("nominal.cart_mass=-2"),
            "--set nominal.cart_mass=-2: must be a finite number in (0, inf)");
  EXPECT_EQ(override_error("disturbance.seed=-1"),
            "--set disturbance.seed=-1: must be an integer in [0, 9223372036854775807]");
  EXPECT_EQ(override_error("disturbance.seed=18446744073709551615"),
            "--set disturbance.seed=18446744073709551615: must be an integer in [0, 9223372036854775807]");
  EXPECT_EQ(override_error("sim.duration=0.0015"),
            "--set: sim.duration = 0.0015 must be a whole multiple of sim.control_period = 0.001");
  EXPECT_EQ(override_error("sim.dt=1e-9"),
            "--set: sim.duration / sim.dt = 1e+10 physics steps: at most 1e8 per rollout");
  EXPECT_EQ(override_error("theta"), "--set theta: expected KEY=VALUE, e.g. sim.duration=5");
  EXPECT_EQ(override_error("sim.plant=mujoco"),
            "--set sim.plant=mujoco: " + test::must_be_one_of(builtin_registry()->plants));
  EXPECT_EQ(override_error("controller.aftsmc-do.rho_hat0=9"),
            "--set: controller.aftsmc-do.rho_hat0 = 9.0 must be below controller.aftsmc-do.rho_max = 5.0 (23)");
}

TEST(Scenario, ResolvedTomlRoundTripsEveryKey) {
  Scenario s = default_scenario();
  apply_override(s, "controller.aftsmc-do.k1=6.25");
  apply_override(s, "disturbance.seed=99");
  apply_override(s, "controller.aftsmc-do.law=printed");
  apply_override(s, "sim.dt=0.0005");
  s.truth.params = CartPoleParams{1.5, 0.12, 0.6, 9.81};
  const std::string text = to_toml(s);
  const Scenario back = parse_scenario(text, "resolved.toml", builtin_registry());
  EXPECT_EQ(to_toml(back), text);
  EXPECT_EQ(back.controller_params("aftsmc-do").get<AftsmcDoParams>().k1, 6.25);
  EXPECT_EQ(back.disturbance_seed, 99u);
  EXPECT_EQ(back.controller_params("aftsmc-do").get<AftsmcDoParams>().law, AftsmcLaw::kPrinted);
  EXPECT_EQ(back.truth.params.pole_length, 0.6);
}

TEST(Scenario, TheDefaultPlantIsTheEngine) {
  // Neither the scenario nor the command line names a plant: Bullet, the
  // ground truth. paper.toml names none either; --plant paper is one flag away.
  EXPECT_EQ(default_scenario().plant.name, "bullet");
  EXPECT_EQ(load_builtin_scenario(CARTPOLE_ASSET_DIR "/scenarios/paper.toml").plant.name, "bullet");
}

}  // namespace
}  // namespace cartpole
