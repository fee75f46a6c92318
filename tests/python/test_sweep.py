"""sweep() from Python: the CLI's flow (analysis/sweep_flow.h) into the CLI's folder, with registered and
Python controllers; Ctrl-C raises KeyboardInterrupt and leaves the sweep resumable."""

import json
import os
import signal
import subprocess
import sys
import time

import pytest

import cartpole_smc as cp
from conftest import BUILD, PAPER, cli

WAIT = 120.0  # generous bound [s] on each wait; the outcome is what is asserted


def files(folder):
    """Every file under folder -> bytes, PDF creation dates (a timing) masked."""
    out = {}
    for p in sorted(folder.rglob("*")):
        if p.is_file():
            data = p.read_bytes()
            if p.suffix == ".pdf":
                data = b"\n".join(line for line in data.split(b"\n") if b"CreationDate" not in line)
            out[p.relative_to(folder).as_posix()] = data
    return out


def test_a_python_sweep_writes_the_cli_folder(tmp_path):
    cli("sweep", PAPER, "--controllers", "aftsmc-do,lqr", "--plant", "exact", "--set", "sim.duration=1",
        "--grid", "initial.theta=0.1:0.5:3", "--random", "truth.pole_mass=uniform(0.08,0.12)", "--samples", "2",
        "--seed", "3", "--jobs", "2", "--out", tmp_path / "cli")
    result = cp.sweep(PAPER, {"aftsmc-do": "aftsmc-do", "lqr": "lqr"}, grid={"initial.theta": (0.1, 0.5, 3)},
                      random=["truth.pole_mass=uniform(0.08,0.12)"], samples=2, seed=3, plant="exact",
                      overrides={"sim.duration": 1}, jobs=2, out=tmp_path / "py")
    assert result["dir"] == str(tmp_path / "py") and result["status"] == "finished"
    expected, actual = files(tmp_path / "cli"), files(tmp_path / "py")
    assert "sweep.csv" in actual and any(name.startswith("plots/") for name in actual)
    assert sorted(expected) == sorted(actual)
    for name in expected:
        assert expected[name] == actual[name], name
    assert result["sweep"] == json.loads(actual["sweep.json"])
    assert "12 rollouts in" in result["log"]
    assert not (tmp_path / ".py.pending").exists()


class Proportional:
    """u = -k theta_e: a controller written in Python."""

    def __init__(self, k=30.0):
        self.k = k

    def update(self, obs, ref, dt):
        return -self.k * (obs.theta - ref.theta)


def test_a_python_controller_runs_in_a_sweep_under_its_class_name(tmp_path):
    result = cp.sweep(PAPER, [Proportional(), "lqr"], grid=["initial.theta=0.1:0.2:2"], plant="exact",
                      overrides={"sim.duration": 0.5}, plots=False, out=tmp_path / "s")
    assert result["status"] == "finished"
    assert result["sweep"]["sweep"]["controllers"] == ["python:Proportional", "lqr"]
    rows = (tmp_path / "s" / "sweep.csv").read_text().splitlines()
    assert [r.split(",")[1] for r in rows[1:]] == ["python:Proportional"] * 2 + ["lqr"] * 2
    assert all(",invalid," not in r for r in rows)
    with pytest.raises(ValueError, match="use 'python:Proportional'"):
        cp.sweep(PAPER, {"mine": Proportional()}, grid=["initial.theta=0.1:0.2:2"], out=tmp_path / "t")
    assert not (tmp_path / "t").exists()


def test_ctrl_c_raises_keyboard_interrupt_and_the_sweep_resumes(tmp_path):
    out = tmp_path / "s"
    script = f"""
import cartpole_smc as cp
cp.sweep({PAPER!r}, ["aftsmc-do"], grid=["initial.theta=-0.5:0.5:400"], plant="paper",
         overrides={{"sim.duration": 5}}, jobs=1, plots=False, out={str(out)!r})
print("finished", flush=True)
"""
    env = {**os.environ, "PYTHONPATH": str(BUILD / "python")}
    child = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             text=True, env=env, cwd=tmp_path)
    journal = tmp_path / ".s.pending" / "rollouts.csv"
    try:
        deadline = time.monotonic() + WAIT
        while not (journal.exists() and journal.read_text().count("\n") > 3):
            assert time.monotonic() < deadline and child.poll() is None, "the sweep did not start"
            time.sleep(0.01)
        child.send_signal(signal.SIGINT)
        stdout, stderr = child.communicate(timeout=WAIT)
    finally:
        child.kill()
    assert "finished" not in stdout
    assert child.returncode == -signal.SIGINT, stderr
    assert stderr.strip().splitlines()[-1] == "KeyboardInterrupt"
    assert not (out / "sweep.csv").exists()
    result = cp.sweep(PAPER, ["aftsmc-do"], grid=["initial.theta=-0.5:0.5:400"], plant="paper",
                      overrides={"sim.duration": 5}, plots=False, resume=True, out=out)
    assert result["status"] == "finished"
    assert "resuming:" in result["log"]
    assert (out / "sweep.csv").read_text().count("\n") == 401
