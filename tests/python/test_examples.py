"""The examples run (short horizons), and the README's Python snippet works."""

import os
import re
import subprocess
import sys

from conftest import ROOT


def run_example(name, *args):
    env = dict(os.environ, MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / name), *map(str, args)],
                          capture_output=True, text=True, env=env, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    return done.stdout


def test_pd_bullet_noise(tmp_path):
    out = run_example("pd_bullet_noise.py", "--duration", "0.5", "--out", tmp_path)
    assert out.startswith(("ok: IAE", "fell: IAE"))  # the run lasted its duration
    assert (tmp_path / "pd.png").stat().st_size > 1000
    assert (tmp_path / "trajectory.csv").exists()


def test_mass_sweep():
    out = run_example("mass_sweep.py", "--duration", "0.3", "--masses", "0.08,0.12")
    lines = out.strip().splitlines()
    assert len(lines) == 3 and lines[1].split()[1] == "ok"


def test_random_env_frames(tmp_path):
    out = run_example("random_env_frames.py", "--steps", "50", "--every", "25", "--out", tmp_path)
    assert "2 frames" in out
    assert sorted(p.name for p in tmp_path.iterdir()) == ["frame-00000.png", "frame-00025.png"]


def test_readme_snippet(tmp_path, monkeypatch):
    text = (ROOT / "README.md").read_text()
    section = text[text.index("## Python"):]
    snippet = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    (tmp_path / "assets").symlink_to(ROOT / "assets")
    monkeypatch.chdir(tmp_path)
    namespace = {}
    exec(compile(snippet, "README.md", "exec"), namespace)
    assert namespace["result"].status == "ok"
    assert namespace["sim"].done
    assert namespace["frames"].shape == (11, 240, 320, 3)
    assert (tmp_path / "renders" / "python" / "readme" / "summary.json").exists()
    assert namespace["long"].dir == "renders/python/long" and namespace["long"].status == "ok"
    assert (tmp_path / "renders" / "python" / "long" / "trajectory.csv").exists()


def test_bench_runs():
    env = dict(os.environ)
    done = subprocess.run([sys.executable, str(ROOT / "bench" / "bench_python.py"), "--steps", "200"],
                          capture_output=True, text=True, env=env, cwd=ROOT)
    assert done.returncode == 0, done.stderr
    assert "CartPoleEnv.step (bullet)" in done.stdout
