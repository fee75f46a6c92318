"""render_frames and render_video: the `cartpole render` pipeline from Python."""

import os

import numpy as np
import pytest

import cartpole_smc as cp
from conftest import PAPER, cli


@pytest.fixture(scope="module")
def short_run():
    return cp.run(PAPER, plant="exact", overrides={"sim.duration": 0.5})


def test_frames_of_a_result_have_the_clock_shape(short_run):
    frames = cp.render_frames(short_run, width=160, height=120, fps=20.0)
    # frame k shows t = k / fps over [0, 0.5] s: floor(0.5 * 20) + 1 frames
    assert frames.shape == (11, 120, 160, 3)
    assert frames.dtype == np.uint8
    assert frames[0].std() > 10.0  # a scene, not a flat colour
    assert not np.array_equal(frames[0], frames[-1])  # the pole moved


def test_a_saved_folder_renders_as_its_result(short_run, tmp_path):
    short_run.save(str(tmp_path / "run"))
    from_memory = cp.render_frames(short_run, width=96, height=64, fps=10.0)
    from_folder = cp.render_frames(tmp_path / "run", width=96, height=64, fps=10.0)
    np.testing.assert_array_equal(from_memory, from_folder)


def test_several_runs_tile(short_run):
    other = cp.run(PAPER, plant="exact", controller="afotvsmc", overrides={"sim.duration": 0.5})
    tiles = cp.render_frames([short_run, other], width=160, height=120, fps=4.0, layout="tiles")
    overlay = cp.render_frames([short_run, other], width=160, height=120, fps=4.0)
    assert tiles.shape == overlay.shape == (3, 120, 160, 3)
    assert not np.array_equal(tiles, overlay)


def test_bad_options_raise_the_cli_message(short_run):
    with pytest.raises(ValueError, match="layout must be overlay or tiles, got 'grid'"):
        cp.render_frames(short_run, layout="grid")
    with pytest.raises(ValueError, match="each item must be a Result or a run folder's path, got int"):
        cp.render_frames([short_run, 3])
    with pytest.raises(ValueError, match="more than the 2048 MiB allowed"):
        cp.render_frames(short_run, width=4096, height=4096, fps=200.0)


def test_render_video_writes_the_cli_folder(short_run, tmp_path):
    out = tmp_path / "video"
    report = cp.render_video(short_run, str(out), width=160, height=120, fps=20.0, frames=True)
    assert report["frames"] == 11
    assert report["video"] == str(out / "video.mp4")
    assert os.path.getsize(report["video"]) > 1000
    assert sorted(os.listdir(out / "frames"))[0] == "frame_000001.png"
    assert len(os.listdir(out / "frames")) == 11


def test_render_video_refuses_another_commands_folder(short_run, tmp_path):
    sweep = tmp_path / "sweep"
    cli("sweep", PAPER, "--plant", "paper", "--controllers", "aftsmc-do", "--grid", "initial.theta=0.1:0.2:2",
        "--set", "sim.duration=0.2", "--out", sweep)
    with pytest.raises(ValueError, match="is the output of `sweep`, not of `render`"):
        cp.render_video(short_run, str(sweep), width=160, height=120)


def test_a_cart_where_a_double_cannot_place_it_raises_the_cli_message(tmp_path):
    # The posts' loop stepped a double by 1 past 2^53 for ever; now: refused before the first frame.
    far = cp.run(PAPER, plant="exact", overrides={"sim.duration": 0.1, "initial.x": 1e16})
    far.save(str(tmp_path / "far"))
    with pytest.raises(ValueError, match=r"x = 1e\+16 m at data row 1 cannot be drawn; allowed: \|x\| <= 1e\+09 m"):
        cp.render_frames(far, width=96, height=64)
    expected = cli("render", tmp_path / "far", "--frames", check=False).stderr.strip()
    with pytest.raises(ValueError) as info:
        cp.render_frames(str(tmp_path / "far"), width=96, height=64)
    assert "error: " + str(info.value) == expected
    with pytest.raises(ValueError, match=r"x = 1e\+300 m cannot be drawn"):
        cp.Renderer(96, 64).render(0.0, 1e300, 0.0, 0.0)
