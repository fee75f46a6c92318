"""Python controllers run inside the C++ loop."""

import math

import numpy as np
import pytest

import cartpole_smc as cp
from conftest import PAPER, assert_same_columns

SHORT = {"sim.duration": 1.0}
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
        assert py.status == "ok"
        assert_same_columns(cpp.trajectory, py.trajectory)
        assert py.summary["metrics"] == cpp.summary["metrics"]
    assert obj.resets == 1
    assert py.summary["controller"] == "python:Sine"


def test_an_exception_stops_the_run_as_diverged():
    calls = []

    def flaky(obs, ref, dt):
        calls.append(obs.t)
        if len(calls) == 50:
            raise RuntimeError("boom at sample 50")
        return 0.0

    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=flaky)
    assert r.status == "diverged"
    assert r.reason == "RuntimeError: boom at sample 50"
    assert r.summary["reason"] == r.reason
    assert r.summary["diverged_at"] == pytest.approx(0.049)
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
    assert r.status == "diverged"
    assert r.reason == "reset raised ValueError: no reset today"


def test_nan_and_non_numbers_give_clear_errors():
    s = cp.load_scenario(PAPER, SHORT)
    r = cp.run(s, controller=lambda obs, ref, dt: float("nan"))
    assert (r.status, r.reason) == ("diverged", "controller output u is NaN")
    r = cp.run(s, controller=lambda obs, ref, dt: "ten newtons")
    assert (r.status, r.reason) == ("diverged", "controller returned str, not a number (the cart force in N)")
    r = cp.run(s, controller=lambda obs, ref, dt: None)
    assert r.reason == "controller returned NoneType, not a number (the cart force in N)"
    r = cp.run(s, controller=lambda obs, ref, dt: np.float64(1.0))
    assert r.status == "ok"


def test_a_non_controller_is_refused():
    with pytest.raises(TypeError):
        cp.run(cp.load_scenario(PAPER, SHORT), controller=42)


def test_python_pd_sees_the_reference():
    seen = []

    def pd(obs, ref, dt):
        seen.append((obs.t, ref.value))
        return -(40.0 * (obs.theta - ref.value) + 8.0 * obs.theta_dot)

    r = cp.run(cp.load_scenario(PAPER, SHORT), controller=pd, plant="exact")
    assert r.status == "ok"
    assert seen[0][0] == 0.0 and len(seen) == 1001
    assert np.array_equal(r.trajectory["theta_ref"], np.array([v for _, v in seen]))
