"""audit() from Python: the CLI's audit into the CLI's folder, with Python controllers under the claims' labels."""

import json
import math

import pytest

import cartpole_smc as cp
from conftest import ENDLESS, PAPER, Announcing, cli, ctrl_c_once_started, folder_bytes, staging_folders

SHORT = {"sim.duration": 0.5}

OPEN_LOOP_CLAIMS = """title = "Open loop against LQR"

[[claim]]
name = "bounded open-loop force"
controller = "open-loop"
metric = "max_abs_u"
below = 3.0

[[claim]]
name = "LQR tracks better than open loop"
metric = "iae"
better = "lqr"
than = "open-loop"
"""


class Sine:
    """The registered open-loop controller with amplitude 2.5 and omega 3, written in Python."""

    def update(self, obs, ref, dt):
        return 2.5 * math.sin(3.0 * obs.t)


def sets(overrides):
    return [arg for key, value in overrides.items() for arg in ("--set", f"{key}={value}")]


def same_folders(cli_dir, py_dir):
    for name in ("audit.json", "audit.md"):
        assert (cli_dir / name).read_text() == (py_dir / name).read_text(), name
    assert sorted(p.name for p in py_dir.iterdir()) == sorted(p.name for p in cli_dir.iterdir())


def test_the_paper_claims_audit_writes_the_cli_folder(tmp_path):
    cli("audit", PAPER, "--plants", "exact", "--jobs", 2, "--out", tmp_path / "cli", *sets(SHORT))
    result = cp.audit(PAPER, plants=["exact"], overrides=SHORT, jobs=2, out=tmp_path / "py")
    assert result["dir"] == str(tmp_path / "py")
    same_folders(tmp_path / "cli", tmp_path / "py")
    doc = result["audit"]
    assert doc == json.loads((tmp_path / "py" / "audit.json").read_text())
    assert doc["controllers"] == ["aftsmc-do", "afotvsmc"] and doc["status"] == "complete"
    assert len(doc["claims"]) == 5


def test_a_python_controller_under_a_claims_label_writes_what_the_registered_one_writes(tmp_path):
    claims = tmp_path / "open-loop.toml"
    claims.write_text(OPEN_LOOP_CLAIMS)
    gains = {"controller.open-loop.amplitude": 2.5, "controller.open-loop.omega": 3.0}
    cli("audit", PAPER, "--plants", "exact", "--claims", claims, "--out", tmp_path / "cli", *sets({**SHORT, **gains}))
    result = cp.audit(PAPER, plants=["exact"], overrides=SHORT, claims=claims, controllers={"open-loop": Sine()},
                      out=tmp_path / "py")
    same_folders(tmp_path / "cli", tmp_path / "py")
    cells = result["audit"]["cells"]
    assert {c["claim"] for c in cells} == {"bounded open-loop force", "LQR tracks better than open loop"}
    assert all(c["verdict"] != "not decidable" for c in cells if c["claim"] == "bounded open-loop force")


def test_bad_controllers_claims_and_jobs_are_refused_before_any_folder(tmp_path):
    with pytest.raises(ValueError, match=r'controllers lqr: not a controller the claims of .*paper.toml name '
                                         r'\(they name "aftsmc-do", "afotvsmc"\)'):
        cp.audit(PAPER, plants=["exact"], controllers={"lqr": "lqr"}, out=tmp_path / "a")
    with pytest.raises(ValueError, match='controllers nope: must be one of'):
        cp.audit(PAPER, plants=["exact"], controllers={"aftsmc-do": "nope"}, out=tmp_path / "a")
    with pytest.raises(ValueError, match=r"--jobs = 0: must be at least 1"):
        cp.audit(PAPER, plants=["exact"], jobs=0, out=tmp_path / "a")
    bad = tmp_path / "bad.toml"
    bad.write_text('[[claim]]\nname = "x"\ncontroller = "lqr"\nmetric = "iae"\n')
    done = cli("audit", PAPER, "--plants", "exact", "--claims", bad, "--out", tmp_path / "a", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as error:
        cp.audit(PAPER, plants=["exact"], claims=bad, out=tmp_path / "a")
    assert done.stderr.strip() == f"error: {error.value}"
    assert not (tmp_path / "a").exists()


def test_ctrl_c_publishes_nothing(tmp_path):
    claims = tmp_path / "open-loop.toml"
    claims.write_text(OPEN_LOOP_CLAIMS)
    cp.audit(PAPER, plants=["exact"], overrides=SHORT, claims=claims, out=tmp_path / "a")
    before = folder_bytes(tmp_path / "a")
    for out in (tmp_path / "a", tmp_path / "b"):
        with ctrl_c_once_started() as started, pytest.raises(KeyboardInterrupt):
            cp.audit(PAPER, plants=["exact"], overrides=ENDLESS, claims=claims,
                     controllers={"open-loop": Announcing(started)}, jobs=2, out=out)
    assert folder_bytes(tmp_path / "a") == before
    assert not (tmp_path / "b").exists()
    assert staging_folders(tmp_path) == []
