"""CartPoleEnv keeps the Gymnasium contract."""

import numpy as np
import pytest

import cartpole_smc as cp


@pytest.fixture
def env():
    e = cp.CartPoleEnv(overrides={"sim.duration": 0.2})
    yield e
    e.close()


def test_reset_and_step_signatures(env):
    obs, info = env.reset(seed=5)
    assert obs.dtype == np.float64 and obs.shape == (4,)
    assert obs in env.observation_space
    assert obs[2] == pytest.approx(0.2)  # upright.toml starts at 0.2 rad
    assert set(info) >= {"t", "state", "reference", "status"}
    obs, reward, terminated, truncated, info = env.step(np.array([0.0]))
    assert obs.shape == (4,) and reward == 1.0
    assert terminated is False and truncated is False
    assert info["t"] == pytest.approx(0.001)


def test_an_episode_truncates_at_the_duration(env):
    env.reset(seed=0)
    steps = 0
    while True:
        _, _, terminated, truncated, _ = env.step(env.action_space.sample() * 0.0)
        steps += 1
        if terminated or truncated:
            break
    assert truncated and not terminated
    assert steps == 200
    with pytest.raises(RuntimeError):
        env.step([0.0])


def test_falling_terminates():
    env = cp.CartPoleEnv(theta_limit=0.25)
    env.reset(seed=0)
    for _ in range(5000):
        _, reward, terminated, truncated, info = env.step([env.max_force])
        if terminated:
            break
    # Gymnasium's CartPole: the terminating step is rewarded too.
    assert terminated and reward == 1.0 and not truncated
    assert info["status"] == "ok" and abs(info["state"][2]) > 0.25
    assert info["reason"] == f"theta_limit: |theta| = {abs(info['state'][2]):.6g} rad > 0.25 rad"


def test_seeds_reproduce_episodes():
    env = cp.CartPoleEnv(overrides={"sim.duration": 0.05, "sensor.theta_noise": 0.01})
    a = [env.reset(seed=1)[0]] + [env.step([1.0])[0] for _ in range(10)]
    b = [env.reset(seed=1)[0]] + [env.step([1.0])[0] for _ in range(10)]
    c = [env.reset(seed=2)[0]] + [env.step([1.0])[0] for _ in range(10)]
    assert np.array_equal(np.array(a), np.array(b))
    assert not np.array_equal(np.array(a), np.array(c))


def test_spaces_and_clipping(env):
    assert env.action_space.shape == (1,)
    assert env.action_space.high[0] == env.max_force == 50.0
    assert env.observation_space.shape == (4,)
    env.reset(seed=0)
    env.step([1e6])  # clipped to max_force, not a divergence
    assert env.sim.status == "ok"


def test_render_rgb_array():
    env = cp.CartPoleEnv(render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 0.0  # a picture, not a blank
    env.step([5.0])
    assert env.render().shape == (120, 160, 3)
    env.close()


def test_the_rendered_overlay_shows_the_last_action():
    env = cp.CartPoleEnv(render_mode="rgb_array", width=320, height=240)
    env.reset(seed=0)
    env.step([1e6])  # clipped to max_force
    s = env.sim.state
    drawn = cp.Renderer(320, 240, env.sim.pole_length, env.sim.track_half_length, "CartPoleEnv")
    with_u = drawn.render(env.sim.t, s.x, s.x_dot, s.theta, env.sim.reference.value, env.max_force)
    without_u = drawn.render(env.sim.t, s.x, s.x_dot, s.theta, env.sim.reference.value, float("nan"))
    frame = env.render()
    assert np.array_equal(frame, with_u)
    assert not np.array_equal(frame, without_u)
    env.reset(seed=0)  # a new episode has no last action
    s = env.sim.state
    assert np.array_equal(env.render(), drawn.render(env.sim.t, s.x, s.x_dot, s.theta, env.sim.reference.value,
                                                     float("nan")))
    assert cp.CartPoleEnv().render() is None


def test_bad_render_mode():
    with pytest.raises(ValueError):
        cp.CartPoleEnv(render_mode="human")


@pytest.mark.parametrize("action", [np.zeros(3), [1.0, 2.0], 0.0, np.array(1.0), {"force": 1.0}, "1.0", [np.nan],
                                    [np.inf], None])
def test_an_action_the_action_space_does_not_hold_is_refused(env, action):
    # It took an action of shape (3,) or a dict; NaN reached the plant.
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"action .*: expected a finite float array of shape \(1,\)"):
        env.step(action)
    env.step([0.0])  # the episode goes on


@pytest.mark.parametrize("parameter", ["max_force", "theta_limit"])
@pytest.mark.parametrize("value", [float("nan"), 0.0, -1.0])
def test_nan_or_non_positive_limits_are_refused(parameter, value):
    # max_force=nan disabled clipping and theta_limit=nan termination.
    with pytest.raises(ValueError, match=f"{parameter} must be a number > 0"):
        cp.CartPoleEnv(**{parameter: value})


def test_the_paper_plant_observes_no_cart():
    env = cp.CartPoleEnv(plant="paper", overrides={"sim.duration": 0.01})
    obs, _ = env.reset(seed=0)
    assert np.isnan(obs[0]) and np.isnan(obs[1]) and np.isfinite(obs[2]) and np.isfinite(obs[3])
    assert "NaN" in cp.CartPoleEnv.__doc__ + (cp.env.__doc__ or "")
