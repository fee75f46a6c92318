"""run(out=DIR) and Result.save(DIR) claim their folder as `cartpole run --out DIR` does:
a folder of someone else's files or of another command is refused, untouched, with the
CLI's message; a folder another writer holds (a CLI run, another thread) is refused too."""

import os
import signal
import subprocess
import threading
import time

import pytest

import cartpole_smc as cp
from conftest import BUILD, PAPER, cli

SHORT = {"sim.duration": 0.2}


def cli_refusal(out):
    done = cli("run", PAPER, "--set", "sim.duration=0.2", "--out", out, check=False)
    assert done.returncode == 2, done.stderr
    return done.stderr.strip().removeprefix("error: ")


def writers(out):
    result = cp.run(PAPER, overrides=SHORT)
    yield "run", lambda: cp.run(PAPER, overrides=SHORT, out=out)
    yield "save", lambda: result.save(str(out))


@pytest.mark.parametrize("writer", ["run", "save"])
def test_a_folder_of_user_files_is_refused_and_kept(tmp_path, writer):
    user = tmp_path / "u"
    user.mkdir()
    (user / "keep.txt").write_text("precious")
    expected = cli_refusal(user)
    assert "is not a run folder" in expected
    with pytest.raises(ValueError) as info:
        dict(writers(user))[writer]()
    assert str(info.value) == expected
    assert sorted(os.listdir(user)) == ["keep.txt"]
    assert (user / "keep.txt").read_text() == "precious"


@pytest.mark.parametrize("writer", ["run", "save"])
def test_a_sweep_folder_is_refused_and_kept(tmp_path, writer):
    sweep = tmp_path / "s"
    cli("sweep", PAPER, "--plant", "paper", "--controllers", "aftsmc-do", "--grid", "initial.theta=0:0.1:2",
        "--set", "sim.duration=0.2", "--no-plots", "--out", sweep)
    before = sorted(os.listdir(sweep))
    expected = cli_refusal(sweep)
    assert "is the output of `sweep`, not of `run`" in expected
    with pytest.raises(ValueError) as info:
        dict(writers(sweep))[writer]()
    assert str(info.value) == expected
    assert sorted(os.listdir(sweep)) == before


def test_a_folder_a_cli_run_holds_is_refused(tmp_path):
    out = tmp_path / "held"
    lock = tmp_path / ".held.lock"
    holder = subprocess.Popen([str(BUILD / "cartpole"), "run", PAPER, "--plant", "bullet", "--set",
                               "sim.duration=100000", "--out", str(out)], stdout=subprocess.DEVNULL)
    try:
        deadline = time.monotonic() + 120
        while not (lock.exists() and lock.read_text().strip()) and time.monotonic() < deadline:
            time.sleep(0.01)
        assert lock.read_text().strip() == str(holder.pid)
        for name, write in writers(out):
            with pytest.raises(ValueError, match=f"\\(pid {holder.pid}\\) is writing it"):
                write()
    finally:
        holder.send_signal(signal.SIGTERM)
        holder.wait(timeout=120)


def test_two_threads_on_one_folder_one_writes_the_other_is_refused(tmp_path):
    out = tmp_path / "shared"
    inside, release = threading.Event(), threading.Event()

    def waiting(obs, ref, dt):  # holds the folder until the other writer has tried
        inside.set()
        release.wait(120)
        return 0.0

    first = {}
    thread = threading.Thread(target=lambda: first.update(r=cp.run(PAPER, overrides=SHORT, controller=waiting,
                                                                   out=out)))
    thread.start()
    try:
        assert inside.wait(120)
        for name, write in writers(out):
            with pytest.raises(ValueError, match=f"\\(pid {os.getpid()}\\) is writing it"):
                write()
    finally:
        release.set()
        thread.join(120)
    assert first["r"].status == "ok"
    assert (out / "summary.json").exists()
