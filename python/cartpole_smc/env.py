"""CartPoleEnv: the Gymnasium API over a cartpole-smc Simulator.

Observation  float64 array [x, x_dot, theta, theta_dot]: what the scenario's
             sensor measures (noise, quantisation), m, m/s, rad, rad/s;
             theta = 0 is upright. On a plant without a cart (plant="paper",
             the paper's pendulum model) x and x_dot are NaN.
Action       float64 array of shape (1,): the cart force [N], clipped to
             [-max_force, max_force] (max_force: actuator.u_max when the
             scenario sets it, else 50 N). Anything else (another shape, a
             dict, NaN or inf) raises ValueError. It is held for one control period
             (sim.control_period; 1 ms in upright.toml) and goes through the
             scenario's actuator (delay, saturation, lag).
Reward       1.0 for every step, the terminating one included: Gymnasium's
             CartPole convention (the return counts the steps taken).
Terminated   |theta| > theta_limit (default 0.8 rad), or the run stops as
             the CLI's run would: "track_limit" (cart beyond
             track.half_length) or "diverged" (non-finite state).
Truncated    the episode reached t = sim.duration without terminating.
Info         t, the true state, the reference value, status; "reason" when
             the step terminates: the run's reason when status is not "ok",
             else "theta_limit: |theta| = ... rad > ... rad".

reset(seed=s) sets disturbance.seed = s and sensor.seed = s + 1; reset()
without a seed continues with the previous seed + 1, so episodes differ and
are all reproducible. render() (render_mode="rgb_array") draws the true state
with the OSMesa renderer of `cartpole render` as an (H, W, 3) uint8 array; its
overlay shows the last action (the force after clipping), none before the
first step of an episode.
"""

from __future__ import annotations

import os
from typing import Any, Mapping, Optional, Union

import numpy as np

from . import _core

try:  # Gymnasium when it is installed; the same contract without it.
    import gymnasium as _gym
    from gymnasium import spaces as _spaces

    _EnvBase: type = _gym.Env
    Box = _spaces.Box
except ImportError:  # pragma: no cover - depends on the machine
    _EnvBase = object

    class Box:  # type: ignore[no-redef]
        """A minimal stand-in for gymnasium.spaces.Box."""

        def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
            self.dtype = np.dtype(dtype)
            shape = tuple(shape) if shape is not None else np.shape(low)
            self.shape = shape
            self.low = np.broadcast_to(np.asarray(low, dtype=self.dtype), shape).copy()
            self.high = np.broadcast_to(np.asarray(high, dtype=self.dtype), shape).copy()
            self._rng = np.random.default_rng(seed)

        def seed(self, seed=None):
            self._rng = np.random.default_rng(seed)
            return [seed]

        def sample(self):
            low = np.where(np.isfinite(self.low), self.low, -1.0)
            high = np.where(np.isfinite(self.high), self.high, 1.0)
            return self._rng.uniform(low, high).astype(self.dtype)

        def contains(self, x) -> bool:
            x = np.asarray(x)
            return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

        __contains__ = contains

        def __repr__(self) -> str:
            return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype})"


def scenario_path(name: str) -> str:
    """A shipped scenario by name ("upright", "paper"), or the path as given."""
    if os.path.exists(name) or name.endswith(".toml"):
        return name
    return os.path.join(_core.ASSET_DIR, "scenarios", name + ".toml")


def positive(name: str, value) -> float:
    """value as a float, refused (ValueError) unless it is > 0 (inf allowed: no limit)."""
    v = float(value)
    if not v > 0.0:
        raise ValueError(f"{name} must be a number > 0, got {v!r}")
    return v


def force(action) -> float:
    """The force of an action the action space holds (shape (1,), finite; any size: it is clipped)."""
    try:
        a = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        a = None
    if a is None or a.shape != (1,) or not np.isfinite(a[0]):
        raise ValueError(f"action {action!r}: expected a finite float array of shape (1,), the cart force [N]")
    return float(a[0])


class CartPoleEnv(_EnvBase):  # type: ignore[misc, valid-type]
    """The cart-pole of a scenario (default upright.toml on Bullet) as a Gymnasium environment."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 30}

    def __init__(
        self,
        scenario: Union[str, "_core.Scenario"] = "upright",
        plant: Optional[str] = "bullet",
        overrides: Optional[Mapping[str, Any]] = None,
        render_mode: Optional[str] = None,
        theta_limit: float = 0.8,
        max_force: Optional[float] = None,
        width: int = 480,
        height: int = 360,
    ) -> None:
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode {render_mode!r}: only None and 'rgb_array'")
        if isinstance(scenario, str):
            scenario = _core.load_scenario(scenario_path(scenario), overrides)
        elif overrides:
            scenario = scenario.with_overrides(overrides)
        self.sim = _core.Simulator(scenario, plant)
        self.render_mode = render_mode
        self.theta_limit = positive("theta_limit", theta_limit)
        if max_force is None:
            u_max = float(self.sim.scenario.get("actuator.u_max"))
            max_force = u_max if u_max > 0.0 else 50.0
        self.max_force = positive("max_force", max_force)
        self.observation_space = Box(-np.inf, np.inf, shape=(4,), dtype=np.float64)
        self.action_space = Box(-self.max_force, self.max_force, shape=(1,), dtype=np.float64)
        self._size = (int(width), int(height))
        self._renderer: Optional[_core.Renderer] = None
        self._next_seed = 0
        self._over = False
        self._last_u = np.nan  # the last action's force [N], for the overlay

    def _info(self) -> dict:
        return {"t": self.sim.t, "state": self.sim.state.to_numpy(), "reference": self.sim.reference.value,
                "status": self.sim.status}

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        """Starts an episode at the scenario's [initial]; returns (observation, info)."""
        if _EnvBase is not object:
            super().reset(seed=seed)
        if seed is not None:
            self._next_seed = int(seed)
        obs = self.sim.reset(self._next_seed)
        self._next_seed += 1
        self._over = False
        self._last_u = np.nan
        return obs.to_numpy(), self._info()

    def step(self, action):
        """One control period with the force `action`; (obs, reward, terminated, truncated, info)."""
        if self._over:
            raise RuntimeError("step() after the episode ended: call reset()")
        u = min(max(force(action), -self.max_force), self.max_force)
        self._last_u = u
        obs, state, t, reference, done, status = self.sim.step_arrays(u)
        theta = abs(float(state[2]))
        terminated = bool(done and status != "ok" or theta > self.theta_limit)
        truncated = not terminated and done
        self._over = terminated or truncated
        info = {"t": t, "state": state, "reference": reference, "status": status}
        if status != "ok":
            info["reason"] = self.sim.reason
        elif terminated:
            info["reason"] = f"theta_limit: |theta| = {theta:.6g} rad > {self.theta_limit:.6g} rad"
        return obs, 1.0, terminated, truncated, info

    def render(self):
        """The true state as an (height, width, 3) uint8 array when render_mode == 'rgb_array'."""
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            width, height = self._size
            self._renderer = _core.Renderer(width, height, self.sim.pole_length,
                                            self.sim.track_half_length, "CartPoleEnv")
        s = self.sim.state
        return self._renderer.render(self.sim.t, s.x, s.x_dot, s.theta, self.sim.reference.value, self._last_u)

    def close(self) -> None:
        self._renderer = None


if _EnvBase is not object:  # with Gymnasium: gymnasium.make("cartpole_smc/CartPole-v0")
    _gym.register(id="cartpole_smc/CartPole-v0", entry_point="cartpole_smc.env:CartPoleEnv")
