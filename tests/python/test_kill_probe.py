"""Trials of tests/kill_probe.py (SIGKILL of commands over their earlier outputs):
no mixed folder, no process left running, no debris once the next command has run.
A killed sweep leaves its earlier sweep whole, and the next sweep (--resume when it left an
interrupted one) swaps the new one in."""

import sys
from pathlib import Path

from conftest import BUILD

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import kill_probe  # noqa: E402


def test_killed_commands_leave_whole_folders_and_no_debris(capsys):
    code = kill_probe.main(["--kills", "1", "--kinds", "run,compare,audit,sweep,merge,render", "--seed", "7",
                            "--cli", str(BUILD / "cartpole")])
    assert code == 0, capsys.readouterr().out


def test_a_render_killed_after_its_first_frame_leaves_the_earlier_frames_whole(capsys):
    # Killed once it has written a file: frames written in place would be new
    # frame 1 beside the earlier render's frames 2, 3, ...
    code = kill_probe.main(["--kills", "2", "--kinds", "render", "--kill-at", "first-write",
                            "--cli", str(BUILD / "cartpole")])
    assert code == 0, capsys.readouterr().out


def test_killed_sweeps_leave_the_earlier_sweep_whole(capsys):
    code = kill_probe.main(["--kills", "4", "--kinds", "sweep", "--seed", "11", "--cli", str(BUILD / "cartpole")])
    assert code == 0, capsys.readouterr().out
