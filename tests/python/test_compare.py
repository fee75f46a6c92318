"""compare() from Python: registered and Python controllers in the CLI's engine, into the CLI's folder."""

import json
import math

import pytest

import cartpole_smc as cp
from conftest import ENDLESS, PAPER, Announcing, cli, ctrl_c_once_started, folder_bytes, staging_folders

OVERRIDES = {"sim.duration": 2.0, "controller.open-loop.amplitude": 2.5, "controller.open-loop.omega": 3.0}
PLANTS = ["paper", "exact"]


class Sine:
    """The registered open-loop controller, written in Python: the same commands, bit for bit."""

    def update(self, obs, ref, dt):
        return 2.5 * math.sin(3.0 * obs.t)


def text_files(folder):
    return {p.relative_to(folder).as_posix(): p.read_text() for p in sorted(folder.rglob("*"))
            if p.is_file() and p.suffix in (".md", ".json", ".csv", ".toml") and not p.name.startswith(".")}


def test_one_python_and_two_registered_controllers_write_the_cli_report(tmp_path):
    sets = [arg for key, value in OVERRIDES.items() for arg in ("--set", f"{key}={value}")]
    cli("compare", PAPER, "--controllers", "aftsmc-do,lqr,open-loop", "--plants", ",".join(PLANTS),
        "--out", tmp_path / "cli", *sets)
    result = cp.compare(PAPER, {"aftsmc-do": "aftsmc-do", "lqr": "lqr", "open-loop": Sine()}, plants=PLANTS,
                        overrides=OVERRIDES, out=tmp_path / "py")
    assert result["dir"] == str(tmp_path / "py")
    expected, actual = text_files(tmp_path / "cli"), text_files(tmp_path / "py")
    assert sorted(expected) == sorted(actual)
    assert "report.md" in actual and "compare.json" in actual
    figures = sorted(p.name for p in (tmp_path / "py" / "figures").iterdir())
    assert figures and figures == sorted(p.name for p in (tmp_path / "cli" / "figures").iterdir())
    assert result["compare"] == json.loads(actual["compare.json"])
    for name in expected:
        if name.startswith("open-loop-") and name.endswith(("summary.json", "scenario.toml")):
            continue  # the Python run names its class where the registered one names its table
        exp, act = expected[name], actual[name]
        if name.endswith("summary.json"):  # the version and the hash of the text differ between builds
            exp, act = (json.loads(t) for t in (exp, act))
            for d in (exp, act):
                del d["provenance"]
        if name == "report.md":  # the gains line names where the gains come from
            assert "Gains of OPEN-LOOP (`python:Sine`, written in Python): none." in act
            exp = exp.replace("Gains of OPEN-LOOP (`[controller.open-loop]`): amplitude = 2.5, omega = 3.",
                              "Gains of OPEN-LOOP (`python:Sine`, written in Python): none.")
        assert exp == act, name
    for plant in PLANTS:
        summary = json.loads(actual[f"open-loop-{plant}/summary.json"])
        assert summary["controller"] == "python:Sine"
        assert 'name = "python:Sine"' in actual[f"open-loop-{plant}/scenario.toml"]
        assert (tmp_path / "cli" / f"open-loop-{plant}" / "trajectory.csv").read_bytes() == \
            (tmp_path / "py" / f"open-loop-{plant}" / "trajectory.csv").read_bytes()


def test_each_run_gets_its_own_copy_of_a_python_controller(tmp_path):
    class Counter:
        def __init__(self):
            self.calls = 0

        def update(self, obs, ref, dt):
            self.calls += 1
            return 0.0

    shared = Counter()
    result = cp.compare(PAPER, {"a": shared, "b": shared}, plants=PLANTS, overrides={"sim.duration": 0.5},
                        out=tmp_path / "c")
    assert shared.calls == 0  # copied for each run, never called itself
    runs = result["compare"]["runs"]
    assert [(r["controller"], r["plant"]) for r in runs] == [("a", "paper"), ("a", "exact"), ("b", "paper"), ("b", "exact")]
    assert len({r["metrics"]["iae"] for r in runs if r["plant"] == "exact"}) == 1


def test_bad_controllers_and_plants_are_refused_before_any_folder(tmp_path):
    with pytest.raises(ValueError, match='controllers nope: must be one of "aftsmc-do"'):
        cp.compare(PAPER, {"x": "nope"}, plants=PLANTS, out=tmp_path / "c")
    with pytest.raises(ValueError, match='plants moon: must be one of'):
        cp.compare(PAPER, ["lqr"], plants=["moon"], out=tmp_path / "c")
    assert not (tmp_path / "c").exists()


CLAIMS = """title = "Our claims"

[[claim]]
name = "LQR settles"
controller = "lqr"
metric = "max_abs_u"
below = 100.0

[[claim]]
name = "AFTSMC-DO tracks better than LQR"
metric = "iae"
better = "aftsmc-do"
than = "lqr"

[[claim]]
name = "AFTSMC-DO keeps its effort"
controller = "aftsmc-do"
metric = "u_energy"
above = 0.0
plant = "exact"
"""


def masked(text, *folders):
    for folder in folders:
        text = text.replace(str(folder), "OUT")
    return text


def test_seeds_and_claims_write_the_cli_files(tmp_path):
    claims = tmp_path / "ours.toml"
    claims.write_text(CLAIMS)
    sets = [arg for key, value in OVERRIDES.items() for arg in ("--set", f"{key}={value}")]
    cli("compare", PAPER, "--controllers", "aftsmc-do,lqr", "--plants", ",".join(PLANTS), "--seeds", 3,
        "--claims", claims, "--out", tmp_path / "cli", *sets)
    result = cp.compare(PAPER, {"aftsmc-do": "aftsmc-do", "lqr": "lqr"}, plants=PLANTS, overrides=OVERRIDES,
                        seeds=3, claims=claims, out=tmp_path / "py")
    for name in ("report.md", "compare.md", "compare.json"):
        expected = masked((tmp_path / "cli" / name).read_text(), tmp_path / "cli")
        actual = masked((tmp_path / "py" / name).read_text(), tmp_path / "py")
        assert expected == actual, name
    doc = result["compare"]
    assert doc == json.loads((tmp_path / "py" / "compare.json").read_text())  # the file's values, built in memory
    assert doc["seeds"] == 3 and all(len(r["seeds"]) == 3 for r in doc["runs"])
    assert list(doc["claims"]["verdicts"]) == ["LQR settles", "AFTSMC-DO tracks better than LQR",
                                               "AFTSMC-DO keeps its effort"]
    assert (tmp_path / "py" / "seeds" / "2" / "lqr-exact" / "trajectory.csv").is_file()


def test_a_bad_claims_file_or_seed_count_raises_the_cli_line_before_any_folder(tmp_path):
    claims = tmp_path / "bad.toml"
    claims.write_text('[[claim]]\nname = "x"\ncontroller = "lqr"\nmetric = "no_such_metric"\nbelow = 1.0\n')
    done = cli("compare", PAPER, "--controllers", "lqr", "--plants", "exact", "--claims", claims,
               "--out", tmp_path / "cli", check=False)
    assert done.returncode == 2
    with pytest.raises(ValueError) as error:
        cp.compare(PAPER, ["lqr"], plants=["exact"], claims=claims, out=tmp_path / "py")
    assert done.stderr.strip() == f"error: {error.value}"  # the CLI's one line
    assert str(error.value).startswith(f'{claims}: claim 1 ("x"): metric: "no_such_metric" is not a metric')
    with pytest.raises(ValueError, match=r"seeds = 0: must be in \[1, 1000\]"):
        cp.compare(PAPER, ["lqr"], plants=["exact"], seeds=0, out=tmp_path / "py")
    assert not (tmp_path / "cli").exists() and not (tmp_path / "py").exists()


def interrupted_compare(out):
    """A compare that would not end (1e8 periods), Ctrl-C'd once its loop runs."""
    with ctrl_c_once_started() as started, pytest.raises(KeyboardInterrupt):
        cp.compare(PAPER, {"slow": Announcing(started), "lqr": "lqr"}, plants=["paper"], overrides=ENDLESS, out=out)


def test_ctrl_c_publishes_nothing_where_there_was_nothing(tmp_path):
    interrupted_compare(tmp_path / "c")
    assert not (tmp_path / "c").exists()
    assert staging_folders(tmp_path) == []


def test_ctrl_c_leaves_an_earlier_compare_untouched(tmp_path):
    cp.compare(PAPER, ["lqr"], plants=["paper"], overrides={"sim.duration": 0.5}, out=tmp_path / "c")
    before = folder_bytes(tmp_path / "c")
    assert "compare.json" in before and "report.md" in before
    interrupted_compare(tmp_path / "c")
    assert folder_bytes(tmp_path / "c") == before
    assert staging_folders(tmp_path) == []
