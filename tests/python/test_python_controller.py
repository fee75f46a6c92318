"""Python controllers run inside the C++ loop."""

import math

import numpy as np
import pytest

import cartpole_smc as cp
from conftest import PAPER, assert_same_columns, cli

SHORT = {"sim.duration": 1.0}
# The statuses of a run that lasted its duration: "fell" when the pole is lost
# by the task's measure (docs/scenarios.md), which these tests are not about.
LASTED = ("ok", "fell")
OPEN_LOOP = {"controller.open-loop.amplitude": 2.5, "controller.open-loop.omega": 3.0}


def without_controller_columns(traj):
    return {k: v for k, v in traj.items() if k not in ("delta_lumped",)}


@pytest.mark.parametrize("plant", ["paper", "bullet"])
def test_python_open_loop_equals_the_cpp_one(plant):
    s = cp.load_scenario(PAPER, {**SHORT, **OPEN_LOOP})
    cpp = cp.run(s, controller="open-loop", plant=plant)

    def sine(obs, ref, dt):
        return 2.5 * math.sin(3.0 * obs.t)

    class Sine:
        def __init__(self):
            self.resets = 0

        def reset(self, obs, ref):
            self.resets += 1

        def update(self, obs, ref, dt):
            return 2.5 * math.sin(3.0 * obs.t)

    obj = Sine()
    for controller in (sine, obj):
        py = cp.run(s, controller=controller, plant=plant)
        assert py.status == cpp.status  # open loop the pole falls: "fell", on both sides
        assert_same_columns(cpp.trajectory, py.trajectory)
        assert py.summary["metrics"] == cpp.summary["metrics"]
    assert obj.resets == 1
    assert py.summary["controller"] == "python:Sine"


def test_an_exception_stops_the_run_as_controller_error():
    calls = []

    def flaky(obs, ref, dt):
        calls.append(obs.t)
        if len(calls) == 50:
            raise RuntimeError("boom at sample 50")
        return 0.0

    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=flaky)
    assert r.status == "controller_error"
    assert r.summary["status"] == "controller_error"
    assert r.reason == "RuntimeError: boom at sample 50"
    assert r.summary["reason"] == r.reason
    assert r.summary["diverged_at"] is None
    assert r.summary["metrics"]["settling_time"] is None
    assert len(calls) == 50  # never called again
    assert len(r.trajectory["t"]) == 50
    assert math.isnan(r.trajectory["u"][-1])


def test_an_exception_in_reset_is_reported():
    class Bad:
        def reset(self, obs, ref):
            raise ValueError("no reset today")

        def update(self, obs, ref, dt):
            return 0.0

    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=Bad())
    assert r.status == "controller_error"
    assert r.reason == "reset raised ValueError: no reset today"


def test_nan_and_non_numbers_give_clear_errors():
    s = cp.load_scenario(PAPER, SHORT)
    r = cp.run(s, controller=lambda obs, ref, dt: float("nan"))
    assert (r.status, r.reason) == ("diverged", "controller output u is NaN")
    r = cp.run(s, controller=lambda obs, ref, dt: "ten newtons")
    assert (r.status, r.reason) == ("controller_error", "controller returned str, not a number (the cart force in N)")
    r = cp.run(s, controller=lambda obs, ref, dt: None)
    assert r.reason == "controller returned NoneType, not a number (the cart force in N)"
    r = cp.run(s, controller=lambda obs, ref, dt: np.float64(1.0))
    assert r.status in LASTED  # accepted as a number: the run lasts its duration


def test_a_non_controller_is_refused():
    with pytest.raises(TypeError):
        cp.run(cp.load_scenario(PAPER, SHORT), controller=42)


def test_python_pd_sees_the_reference():
    seen = []

    def pd(obs, ref, dt):
        seen.append((obs.t, ref.value))
        return -(40.0 * (obs.theta - ref.value) + 8.0 * obs.theta_dot)

    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=pd, plant="exact")
    assert r.status in LASTED
    assert seen[0][0] == 0.0 and len(seen) == 1001
    assert np.array_equal(r.trajectory["theta_ref"], np.array([v for _, v in seen]))


@pytest.mark.parametrize("exception", [KeyboardInterrupt, SystemExit])
def test_keyboard_interrupt_and_system_exit_in_a_controller_stop_the_script(tmp_path, exception):
    calls = []

    def stops(obs, ref, dt):
        calls.append(obs.t)
        if len(calls) == 10:
            raise exception("stop here")
        return 0.0

    out = tmp_path / "run"
    with pytest.raises(exception, match="stop here"):
        cp.run(cp.load_scenario(PAPER, SHORT), controller=stops, out=out)
    assert len(calls) == 10
    assert not out.exists()  # nothing published
    assert [p.name for p in tmp_path.iterdir() if p.name != ".run.lock"] == []  # no staging folder left either


def test_a_python_controller_exports_signals_declares_a_model_and_reads_the_constraints():
    seen = {}

    class Pd:
        signals = ["p_term", ("d_term", "N", "-8 theta_dot")]
        nominal_model = cp.NominalModel("exact", cart_mass=1.0, pole_mass=0.1, pole_length=0.5)

        def configure(self, context):
            seen["u_max"] = context.constraints.u_max
            seen["period"] = context.control_period
            seen["model"] = context.model.kind

        def update(self, obs, ref, dt):
            self.p = -40.0 * (obs.theta - ref.value)
            self.d = -8.0 * obs.theta_dot
            return self.p + self.d

        def telemetry(self):
            return [self.p, self.d]

    s = cp.load_scenario(PAPER, {**SHORT, "constraints.u_max": 12.5})
    r = cp.run(s, controller=Pd(), plant="exact")
    assert r.status in LASTED
    assert seen == {"u_max": 12.5, "period": s.get("sim.control_period"), "model": s.get("nominal.model")}
    traj = r.trajectory
    assert np.array_equal(traj["p_term"] + traj["d_term"], traj["u_command"])
    # The lumped Delta of row k is (theta_dot[k+1] - theta_dot[k]) / T - f(x_k) - b(x_k) u_k with the
    # declared model's f and b (exact), not the scenario's (paper).
    period = s.get("sim.control_period")
    for model, traj in ((Pd.nominal_model, traj),
                        (cp.NominalModel("paper"), cp.run(s, controller=lambda o, r, dt: Pd.update(Pd(), o, r, dt),
                                                          plant="exact").trajectory)):
        theta, theta_dot, u = traj["theta"][:-1], traj["theta_dot"], traj["u_command"][:-1]
        by_hand = [(theta_dot[k + 1] - theta_dot[k]) / period - model.f(theta[k], theta_dot[k]) - model.b(theta[k]) * u[k]
                   for k in range(len(theta))]
        assert np.allclose(traj["delta_lumped"][:-1], by_hand, rtol=1e-9, atol=1e-9)
    assert s.get("nominal.model") == "paper"


def test_a_python_controller_run_records_its_class_and_replay_refuses_it(tmp_path):
    class SwingUpLqr:
        def update(self, obs, ref, dt):
            return -(40.0 * (obs.theta - ref.value) + 8.0 * obs.theta_dot)

    out = tmp_path / "run"
    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=SwingUpLqr(), plant="exact", out=out)
    assert r.summary["controller"] == "python:SwingUpLqr"
    assert 'name = "python:SwingUpLqr"' in (out / "scenario.toml").read_text()
    done = cli("replay", out, check=False)
    assert done.returncode == 2, done.stdout + done.stderr
    assert done.stderr.strip().splitlines() == [
        f'error: {out}/scenario.toml: controller.name = "python:SwingUpLqr" was an object written in Python; '
        "a run folder cannot re-create it (run it again from Python)"]
    saved = tmp_path / "saved"
    r.save(str(saved))
    assert (saved / "scenario.toml").read_text() == (out / "scenario.toml").read_text()
