"""Ctrl-C during a Python run(): the rollout stops within a control period, KeyboardInterrupt is raised
and nothing is published."""

import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import BUILD, PAPER

# Long enough never to finish while the test waits (1e8 periods), with few rows kept.
LONG = {"sim.duration": 1e5, "log.every": 100000, "sim.plant": "paper"}
WAIT = 120.0  # generous bound [s] on each wait; the outcome is what is asserted


def start(tmp_path, controller):
    script = f"""
import sys
import cartpole_smc as cp

class Announcing:
    def __init__(self):
        self.started = False

    def update(self, obs, ref, dt):
        if not self.started:
            self.started = True
            print("running", flush=True)
        return 0.0

controller = Announcing() if {controller!r} == "python" else {controller!r}
r = cp.run(cp.load_scenario({PAPER!r}, {LONG!r}), controller=controller, out={str(tmp_path / "run")!r})
print("finished", r.status, flush=True)
"""
    env = {**os.environ, "PYTHONPATH": str(BUILD / "python")}
    return subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                            text=True, env=env, cwd=tmp_path)


def wait_for(condition):
    deadline = time.monotonic() + WAIT
    while not condition():
        assert time.monotonic() < deadline, "the run did not start"
        time.sleep(0.01)


def staging_exists(tmp_path):
    return any(p.name.startswith(".run.staging.") for p in tmp_path.iterdir())


@pytest.mark.parametrize("controller", ["python", "passive"])
def test_sigint_stops_a_run_and_publishes_nothing(tmp_path, controller):
    child = start(tmp_path, controller)
    try:
        if controller == "python":
            assert child.stdout.readline() == "running\n"
        else:  # the loop runs once its staging folder exists
            wait_for(lambda: staging_exists(tmp_path) or child.poll() is not None)
        child.send_signal(signal.SIGINT)
        out, err = child.communicate(timeout=WAIT)
    finally:
        child.kill()
    assert "finished" not in out
    assert child.returncode == -signal.SIGINT, err  # an uncaught KeyboardInterrupt ends Python by SIGINT
    assert err.strip().splitlines()[-1] == "KeyboardInterrupt"
    assert not (tmp_path / "run").exists()
    assert not staging_exists(tmp_path)
