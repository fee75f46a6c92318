"""Simulator: the loop stepped by hand."""

import numpy as np
import pytest

import cartpole_smc as cp
from conftest import PAPER, UPRIGHT


def episode(sim, seed, u_of):
    obs = sim.reset(seed)
    rows = [(sim.t, obs.theta, obs.theta_dot, sim.state.theta)]
    while not sim.done:
        obs = sim.step(u_of(obs))
        rows.append((sim.t, obs.theta, obs.theta_dot, sim.state.theta))
    return np.array(rows)


def test_reset_with_a_seed_repeats_the_episode():
    s = cp.load_scenario(PAPER, {"sim.duration": 0.5, "sensor.theta_noise": 0.001})
    sim = cp.Simulator(s, plant="bullet")
    pd = lambda obs: -(30.0 * obs.theta + 5.0 * obs.theta_dot)  # noqa: E731
    a = episode(sim, 3, pd)
    b = episode(sim, 3, pd)
    c = episode(sim, 4, pd)
    assert np.array_equal(a, b)
    assert not np.array_equal(a, c)
    assert a.shape == (501, 4)
    assert sim.status == "ok" and sim.done


@pytest.mark.parametrize("plant", ["paper", "bullet"])
def test_stepping_with_a_registered_controller_reproduces_run(plant):
    s = cp.load_scenario(PAPER, {"sim.duration": 1.0})
    ref = cp.run(s, plant=plant).trajectory
    sim = cp.Simulator(s, plant=plant)
    controller = cp.make_controller(s)
    obs = sim.observation
    controller.reset(obs, sim.reference)
    theta, u = [sim.state.theta], []
    while not sim.done:
        command = controller.update(obs, sim.reference, sim.control_period)
        u.append(command)
        obs = sim.step(command)
        theta.append(sim.state.theta)
    assert np.array_equal(np.array(theta), ref["theta"])
    assert np.array_equal(np.array(u), ref["u_command"][:-1])


def test_track_limit_ends_the_episode():
    sim = cp.Simulator(cp.load_scenario(UPRIGHT, {"sim.duration": 5.0}))
    sim.reset()
    while not sim.done:
        sim.step(20.0)
    assert sim.status == "track_limit"
    assert "cart left the track" in sim.reason
    with pytest.raises(RuntimeError):
        sim.step(0.0)


def test_a_bad_command_ends_the_episode_as_diverged():
    sim = cp.Simulator(cp.load_scenario(PAPER))
    sim.step(float("nan"))
    assert (sim.done, sim.status, sim.reason) == (True, "diverged", "controller output u is NaN")
    sim.reset()
    sim.step(1e9)
    assert sim.status == "diverged" and "sim.max_abs_u" in sim.reason


def test_accessors():
    sim = cp.Simulator(cp.load_scenario(PAPER), plant="exact")
    assert sim.t == 0.0 and sim.k == 0 and not sim.done
    assert sim.state.theta == pytest.approx(0.3)
    assert sim.nominal.b(0.0) > 0.0
    assert np.isfinite(sim.nominal.f(0.1, 0.0))
    assert sim.periods == 10000 and sim.control_period == 0.001
    sim.step(0.0)
    assert sim.t == pytest.approx(0.001) and sim.k == 1
    assert sim.state.to_numpy().shape == (4,)
