"""Bad input raises ValueError with the line the CLI prints after 'error: '."""

import pytest

import cartpole_smc as cp
from conftest import PAPER, cli


def cli_error(*args):
    done = cli(*args, check=False)
    assert done.returncode == 2, done.stderr
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("error: ")
    return line[len("error: "):]


@pytest.mark.parametrize("key,value", [
    ("sim.nope", 1.0),
    ("sim.duration", -1.0),
    ("sim.dt", "abc"),
    ("sim.dt", 0.0),
    ("disturbance.seed", 1.5),
])
def test_bad_override_gives_the_cli_message(tmp_path, key, value):
    text = repr(value) if isinstance(value, float) else str(value)
    expected = cli_error("run", PAPER, "--set", f"{key}={text}", "--out", tmp_path)
    with pytest.raises(ValueError) as info:
        cp.load_scenario(PAPER, {key: value})
    assert str(info.value) == expected
    with pytest.raises(cp.InputError):
        cp.load_scenario(PAPER).with_overrides({key: value})


def test_missing_file_gives_the_cli_message(tmp_path):
    missing = str(tmp_path / "none.toml")
    expected = cli_error("run", missing)
    with pytest.raises(ValueError) as info:
        cp.load_scenario(missing)
    assert str(info.value) == expected


@pytest.mark.parametrize("form", ["key", "header", "inline"])
def test_a_deeply_dotted_scenario_gives_the_cli_message(tmp_path, form):
    # toml++ recursed once per part: 35,000 parts crashed the interpreter.
    key = ".".join(["a"] * 35000)
    text = {"key": f"{key} = 1\n", "header": f"[{key}]\n", "inline": f"x = {{{key} = 1}}\n"}[form]
    deep = tmp_path / "deep.toml"
    deep.write_text(text)
    expected = cli_error("run", deep, "--out", tmp_path / "out")
    assert "nested deeper than 32" in expected
    with pytest.raises(ValueError) as info:
        cp.load_scenario(str(deep))
    assert str(info.value) == expected


def test_unknown_controller_and_plant(tmp_path):
    s = cp.load_scenario(PAPER)
    for option, name in (("--controller", "nope"), ("--plant", "nope")):
        expected = cli_error("run", PAPER, option, name, "--out", tmp_path)
        with pytest.raises(ValueError) as info:
            cp.run(s, **{option[2:]: name})
        assert str(info.value) == expected


def test_cross_field_check_names_the_file(tmp_path):
    expected = cli_error("run", PAPER, "--set", "sim.control_period=0.0015", "--out", tmp_path)
    with pytest.raises(ValueError) as info:
        cp.run(cp.load_scenario(PAPER), overrides={"sim.control_period": 0.0015})
    assert str(info.value) == expected
    assert PAPER in expected
