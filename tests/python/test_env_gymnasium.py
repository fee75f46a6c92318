"""With Gymnasium importable, the env subclasses gymnasium.Env, uses its Box
and registers cartpole_smc/CartPole-v0. Gymnasium is not packaged for Debian
12, so a stand-in module with the same names plays it here."""

import importlib
import sys
import types

import numpy as np


def test_the_env_joins_gymnasium_when_it_is_there(monkeypatch):
    registered = {}
    gym = types.ModuleType("gymnasium")
    spaces = types.ModuleType("gymnasium.spaces")

    class Env:
        def reset(self, *, seed=None, options=None):
            self.seeded = seed

    class Box:
        def __init__(self, low, high, shape=None, dtype=np.float64, seed=None):
            self.low, self.high, self.shape, self.dtype = low, high, shape, dtype

    gym.Env = Env
    gym.register = lambda id, entry_point: registered.update({id: entry_point})
    spaces.Box = Box
    gym.spaces = spaces
    monkeypatch.setitem(sys.modules, "gymnasium", gym)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", spaces)
    import cartpole_smc.env as env_module
    try:
        env_module = importlib.reload(env_module)
        assert registered == {"cartpole_smc/CartPole-v0": "cartpole_smc.env:CartPoleEnv"}
        env = env_module.CartPoleEnv(plant="paper")
        assert isinstance(env, Env)
        assert isinstance(env.action_space, Box) and env.action_space.shape == (1,)
        env.reset(seed=3)
        assert env.seeded == 3  # super().reset(seed=...) was called, as Gymnasium asks
    finally:
        monkeypatch.undo()
        importlib.reload(env_module)  # back to the module without Gymnasium
