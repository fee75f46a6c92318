"""Shared helpers: the repository, the CLI next to the module, CSV parsing."""

import csv
import math
import os
import subprocess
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
