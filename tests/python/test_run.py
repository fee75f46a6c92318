"""run() is the CLI's run: the same numbers, bit for bit, and the same files."""

import json

import pytest

import cartpole_smc as cp
from conftest import BUILD, PAPER, assert_same_columns, cli, read_csv

SHORT = {"sim.duration": 2.0}


@pytest.mark.parametrize("plant", ["paper", "bullet"])
def test_run_equals_cli(tmp_path, plant):
    out = tmp_path / "cli"
    cli("run", PAPER, "--plant", plant, "--set", "sim.duration=2", "--out", out)
    result = cp.run(cp.load_scenario(PAPER, SHORT), plant=plant)

    assert_same_columns(read_csv(out / "trajectory.csv"), result.trajectory)
    assert result.summary == json.loads((out / "summary.json").read_text())
    assert result.metrics == result.summary["metrics"]
    assert result.status == "ok" and result.reason == ""

    mine = tmp_path / "py"
    result.save(str(mine))
    for name in ("trajectory.csv", "summary.json", "scenario.toml"):
        assert (mine / name).read_bytes() == (out / name).read_bytes(), name


@pytest.mark.parametrize("controller", [None, lambda obs, ref, dt: -5.0 * obs.theta])
def test_out_streams_the_cli_run_folder_byte_for_byte(tmp_path, controller):
    out = tmp_path / "cli"
    cli("run", PAPER, "--set", "sim.duration=2", "--out", out)
    streamed = tmp_path / "py"
    cli("run", PAPER, "--set", "sim.duration=0.5", "--out", streamed)
    (streamed / "stale.png").write_bytes(b"an earlier render's file")
    result = cp.run(cp.load_scenario(PAPER, SHORT), controller=controller, out=streamed)
    assert result.dir == str(streamed)
    assert not (streamed / "stale.png").exists()  # the folder is replaced as a whole
    assert result.summary == json.loads((streamed / "summary.json").read_text())
    assert_same_columns(read_csv(streamed / "trajectory.csv"), result.trajectory)
    if controller is None:
        for name in ("trajectory.csv", "summary.json", "scenario.toml"):
            assert (streamed / name).read_bytes() == (out / name).read_bytes(), name
    else:
        assert result.summary["controller"].startswith("python")
    assert "samples" in repr(result) and str(len(result.trajectory["t"])) in repr(result)
    copy = tmp_path / "copy"
    result.save(str(copy))
    assert (copy / "trajectory.csv").read_bytes() == (streamed / "trajectory.csv").read_bytes()


def test_full_paper_run_on_bullet_equals_cli(tmp_path):
    out = tmp_path / "cli"
    cli("run", PAPER, "--plant", "bullet", "--out", out)
    result = cp.run(cp.load_scenario(PAPER), plant="bullet")
    assert_same_columns(read_csv(out / "trajectory.csv"), result.trajectory)
    assert result.summary == json.loads((out / "summary.json").read_text())
    assert len(result.trajectory["t"]) == 10001


def test_controller_and_overrides_select_like_the_cli(tmp_path):
    out = tmp_path / "cli"
    cli("run", PAPER, "--controller", "lqr", "--plant", "exact", "--set", "sim.duration=1",
        "--set", "disturbance.seed=7", "--out", out)
    result = cp.run(cp.load_scenario(PAPER), controller="lqr", plant="exact",
                    overrides={"sim.duration": 1.0, "disturbance.seed": 7})
    assert result.summary == json.loads((out / "summary.json").read_text())
    assert result.summary["controller"] == "lqr" and result.summary["seed"] == 7
    assert_same_columns(read_csv(out / "trajectory.csv"), result.trajectory)


def test_scenario_accessors():
    s = cp.load_scenario(PAPER)
    assert s.get("sim.duration") == 10.0
    assert s.get("controller.name") == "aftsmc-d" + "o"
    assert s.get("disturbance.seed") == 0 and isinstance(s.get("disturbance.seed"), int)
    assert "sim.duration" in s.keys()
    t = s.with_overrides({"sim.duration": 0.5, "controller.name": "pid"})
    assert t.get("sim.duration") == 0.5 and t.controller == "pid"
    assert s.get("sim.duration") == 10.0  # the original is untouched
    assert "duration = 0.5" in t.to_toml()
    with pytest.raises(KeyError):
        s.get("sim.nope")


def test_scenario_get_returns_each_key_typed_and_exact():
    s = cp.load_scenario(PAPER, {"sim.duration": 0.1 + 0.2, "truth.pole_contact": True,
                                 "initial.theta": 5e-324, "disturbance.seed": 2**63 - 1})
    assert s.get("sim.duration") == 0.1 + 0.2 and type(s.get("sim.duration")) is float
    assert s.get("initial.theta") == 5e-324
    assert s.get("truth.pole_contact") is True
    assert s.get("disturbance.seed") == 2**63 - 1
    assert type(s.get("truth.urdf")) is str and type(s.get("sim.plant")) is str


def test_trajectory_columns_are_float64_arrays():
    result = cp.run(cp.load_scenario(PAPER, {"sim.duration": 0.1}))
    traj = result.trajectory
    assert traj["t"].shape == (101,)
    assert traj["t"][-1] == pytest.approx(0.1)
    assert {"t", "x", "theta", "u", "u_command", "delta_lumped"} <= set(traj)


def test_cli_is_next_to_the_module():
    assert (BUILD / "cartpole").exists()


def test_metric_table_lists_the_summary_metrics_in_their_order():
    table = cp.metric_table()
    result = cp.run(cp.load_scenario(PAPER, SHORT), plant="exact")
    keys = [m["key"] for m in table]
    assert keys == [k for k in result.metrics if k not in ("settle_band", "horizon")]
    for m in table:
        assert m["unit"] and m["meaning"] and m["computed"] and m["applies"], m["key"]
        assert isinstance(m["lower_is_better"], bool), m["key"]
    units = {m["key"]: m["unit"] for m in table}
    assert units["settling_time"] == "s" and units["iae"] == "rad s"
