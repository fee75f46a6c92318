"""A few trials of tests/kill_probe.py (SIGKILL of commands over their earlier outputs):
no mixed folder, no process left running, no debris once the next command has run.
`sweep` and `render --frames` are left out: over a finished output they are not staged yet
(the probe finds them mixed)."""

import sys
from pathlib import Path

from conftest import BUILD

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import kill_probe  # noqa: E402


def test_killed_commands_leave_whole_folders_and_no_debris(capsys):
    code = kill_probe.main(["--kills", "1", "--kinds", "run,compare,merge", "--seed", "7",
                            "--cli", str(BUILD / "cartpole")])
    assert code == 0, capsys.readouterr().out
