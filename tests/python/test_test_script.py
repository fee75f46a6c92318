"""scripts/test.sh runs both suites whatever the first gives, and fails if either failed.

It runs here in a copy of the repository's layout whose build step does
nothing, whose ctest is a stand-in exiting with a chosen code, and whose
Python suite is one test that leaves a mark and passes or fails as told.
"""

import os
import shutil
import subprocess

import pytest

from conftest import ROOT

PROBE = """
import os, pathlib
def test_probe():
    pathlib.Path(os.environ["PROBE_MARK"]).write_text("ran")
    assert os.environ["PROBE_PASSES"] == "1"
"""


def run_test_script(tmp_path, ctest_code, pytest_passes):
    (tmp_path / "scripts").mkdir()
    shutil.copy(ROOT / "scripts" / "test.sh", tmp_path / "scripts" / "test.sh")
    (tmp_path / "scripts" / "build.sh").write_text("exit 0\n")
    (tmp_path / "bin").mkdir()
    ctest = tmp_path / "bin" / "ctest"
    ctest.write_text(f"#!/bin/sh\nexit {ctest_code}\n")
    ctest.chmod(0o755)
    (tmp_path / "build" / "python" / "cartpole_smc").mkdir(parents=True)
    (tmp_path / "tests" / "python").mkdir(parents=True)
    (tmp_path / "tests" / "python" / "test_probe.py").write_text(PROBE)
    mark = tmp_path / "pytest-ran"
    env = {**os.environ, "PATH": f"{tmp_path / 'bin'}:{os.environ['PATH']}", "CARTPOLE_BUILD_DIR": "build",
           "PROBE_MARK": str(mark), "PROBE_PASSES": "1" if pytest_passes else "0"}
    done = subprocess.run(["bash", str(tmp_path / "scripts" / "test.sh")], env=env, capture_output=True, text=True)
    return done.returncode, mark.exists()


@pytest.mark.parametrize("ctest_code,pytest_passes,fails", [(8, True, True), (0, False, True), (8, False, True),
                                                            (0, True, False)])
def test_both_suites_run_and_either_failing_fails_the_script(tmp_path, ctest_code, pytest_passes, fails):
    code, pytest_ran = run_test_script(tmp_path, ctest_code, pytest_passes)
    assert pytest_ran
    assert (code != 0) == fails
