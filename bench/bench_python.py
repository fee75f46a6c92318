"""Per-call cost of Simulator.step and CartPoleEnv.step against a pure-Python
Gymnasium-style CartPole Euler step (the classic control task's equations),
the binding's own cost (env step minus the C++ loop's cost of one period on
the same plant), and a Python-callback controller inside the C++ loop against
the same law in C++ (open-loop 2 sin(3 t)), all in one run.

    PYTHONPATH=build/python /usr/bin/python3 bench/bench_python.py [--steps 20000]
"""

import argparse
import math
import os
import time

import numpy as np

import cartpole_smc as cp


class EulerCartPole:
    """gymnasium.envs.classic_control.CartPoleEnv's step, in plain Python."""

    def __init__(self):
        self.gravity, self.masscart, self.masspole, self.length = 9.8, 1.0, 0.1, 0.5
        self.total_mass = self.masscart + self.masspole
        self.polemass_length = self.masspole * self.length
        self.tau = 0.02
        self.state = np.array([0.0, 0.0, 0.05, 0.0])

    def step(self, force):
        x, x_dot, theta, theta_dot = self.state
        costheta, sintheta = math.cos(theta), math.sin(theta)
        temp = (force + self.polemass_length * theta_dot**2 * sintheta) / self.total_mass
        thetaacc = (self.gravity * sintheta - costheta * temp) / (
            self.length * (4.0 / 3.0 - self.masspole * costheta**2 / self.total_mass))
        xacc = temp - self.polemass_length * thetaacc * costheta / self.total_mass
        x, x_dot = x + self.tau * x_dot, x_dot + self.tau * xacc
        theta, theta_dot = theta + self.tau * theta_dot, theta_dot + self.tau * thetaacc
        self.state = np.array((x, x_dot, theta, theta_dot), dtype=np.float64)
        terminated = bool(x < -2.4 or x > 2.4 or theta < -0.21 or theta > 0.21)
        return self.state, 1.0, terminated, False, {}


REPEATS = 3  # each figure is the fastest of three: the machine is shared


def per_call(step, reset, n):
    best = math.inf
    for _ in range(REPEATS):
        reset()
        start = time.perf_counter()
        for _ in range(n):
            if step():
                reset()
        best = min(best, (time.perf_counter() - start) / n)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=20000)
    n = parser.parse_args().steps
    upright = os.path.join(cp._core.ASSET_DIR, "scenarios", "upright.toml")
    results = {}

    euler = EulerCartPole()
    results["python euler (gym classic)"] = per_call(lambda: euler.step(0.0)[2], lambda: None, n)

    for plant in ("paper", "exact", "bullet"):
        sim = cp.Simulator(cp.load_scenario(upright), plant=plant)
        results[f"Simulator.step ({plant})"] = per_call(
            lambda: (sim.step(-(30.0 * sim.observation.theta)), sim.done)[1], sim.reset, n)

    action = np.array([0.0])
    for plant in ("paper", "bullet"):
        env = cp.CartPoleEnv(plant=plant)
        results[f"CartPoleEnv.step ({plant})"] = per_call(
            lambda: any(env.step(action)[2:4]), lambda: env.reset(seed=0), n)

    # The C++ loop per period: a whole run() of the open-loop controller
    # (logging and metrics included) divided by its periods.
    periods = max(1000, n)
    loop = cp.load_scenario(upright, {"sim.duration": periods * 0.001, "track.half_length": 0.0,
                                      "controller.open-loop.amplitude": 2.0,
                                      "controller.open-loop.omega": 3.0})
    python_law = lambda obs, reference, dt: 2.0 * math.sin(3.0 * obs.t)  # noqa: E731
    for plant in ("paper", "bullet"):
        for label, controller in (("C++ open-loop", "open-loop"), ("Python callback", python_law)):
            best = math.inf
            for _ in range(REPEATS):
                start = time.perf_counter()
                cp.run(loop, controller=controller, plant=plant)
                best = min(best, (time.perf_counter() - start) / (periods + 1))
            results[f"run() {label} ({plant}), per period"] = best

    base = results["python euler (gym classic)"]
    print(f"{'what':44} {'us/call':>10} {'x euler':>8}")
    for name, seconds in results.items():
        print(f"{name:44} {seconds * 1e6:10.2f} {seconds / base:8.2f}")
    print()
    for plant in ("paper", "bullet"):
        cpp = results[f"run() C++ open-loop ({plant}), per period"]
        own = results[f"CartPoleEnv.step ({plant})"] - cpp
        print(f"{plant}: binding's own cost per env step {own * 1e6:.2f} us = {own / base:.2f}x the Python Euler "
              f"step (target <= 1.5); Python callback / C++ controller run: "
              f"{results[f'run() Python callback ({plant}), per period'] / cpp:.2f} (target <= 2 on bullet)")


if __name__ == "__main__":
    main()
