"""Shared helpers: the repository, the CLI next to the module, CSV parsing."""

import contextlib
import csv
import math
import os
import signal
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("CARTPOLE_BUILD_DIR", ROOT / "build"))
if not BUILD.is_absolute():
    BUILD = ROOT / BUILD
PAPER = str(ROOT / "assets" / "scenarios" / "paper.toml")
UPRIGHT = str(ROOT / "assets" / "scenarios" / "upright.toml")


def cli(*args, check=True):
    """Runs build/cartpole with args; returns the CompletedProcess."""
    done = subprocess.run([str(BUILD / "cartpole"), *map(str, args)], capture_output=True, text=True, cwd=ROOT)
    if check and done.returncode not in (0, 3):
        raise AssertionError(f"cartpole {' '.join(map(str, args))}: {done.returncode}\n{done.stderr}")
    return done


# Never ends while a test waits (1e8 periods), with few rows kept.
ENDLESS = {"sim.duration": 1e5, "log.every": 100000}


class Announcing:
    """A Python controller that sets `started` at its first command: the loop then runs."""

    def __init__(self, started):
        self.started = started

    def __deepcopy__(self, memo):
        return Announcing(self.started)  # the copies of each run share the event

    def update(self, obs, ref, dt):
        self.started.set()
        return 0.0


@contextlib.contextmanager
def ctrl_c_once_started():
    """Yields an event; once it is set, SIGINT is sent to this process from a timer thread, as Ctrl-C would be."""
    started, cancelled = threading.Event(), threading.Event()

    def interrupt():
        # A generous bound on the wait; the outcome is what the test asserts.
        if started.wait(timeout=120.0) and not cancelled.is_set():
            os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Thread(target=interrupt)
    timer.start()
    try:
        yield started
    finally:
        if not started.is_set():  # the work ended before its loop ran: no Ctrl-C after the test
            cancelled.set()
            started.set()
        timer.join()


def folder_bytes(folder):
    """{relative path: bytes} of every file under folder."""
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def staging_folders(parent):
    return [p.name for p in parent.iterdir() if ".staging." in p.name]


def read_csv(path):
    """trajectory.csv as {column: float64 array}, NaN for empty fields (exact decimal parse)."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: np.array([float(r[i]) if r[i] != "" else math.nan for r in body], dtype=np.float64)
            for i, name in enumerate(header)}


def assert_same_columns(expected, actual):
    assert list(expected) == list(actual)
    for name in expected:
        a, b = expected[name], actual[name]
        assert a.dtype == np.float64 and b.dtype == np.float64, name
        assert a.shape == b.shape, name
        # Bit for bit: equal values, NaN exactly where the other has NaN.
        assert np.array_equal(a, b, equal_nan=True), name


@pytest.fixture
def paper_path():
    return PAPER


@pytest.fixture
def upright_path():
    return UPRIGHT
