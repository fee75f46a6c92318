"""A few trials of tests/kill_probe.py (SIGKILL of commands over their earlier outputs):
no mixed folder, no process left running, no debris once the next command has run.
`sweep` is left out: a sweep over a finished one is not staged yet (see the probe)."""

import sys
from pathlib import Path

from conftest import BUILD

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import kill_probe  # noqa: E402


def test_killed_commands_leave_whole_folders_and_no_debris(capsys):
    code = kill_probe.main(["--kills", "1", "--kinds", "run,compare,merge,render", "--seed", "7",
                            "--cli", str(BUILD / "cartpole")])
    assert code == 0, capsys.readouterr().out
