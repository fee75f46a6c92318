// render_runs end to end: PNG frames (deterministic, also with threads),
// the MP4 (frame count and size via ffprobe), and a missing or failing ffmpeg.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "cartpole/render/subprocess.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using test::StateSpec;

// A swinging run of 0.5 s: 31 frames at 60 fps.
RunToRender swinging_run(const test::TempDir& tmp, const std::string& name) {
  StateSpec s;
  s.x_dot = 1.0;
  s.theta_ref = 0.0;
  Trajectory tr = test::constant_trajectory(s, 0.5, 0.01);
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    tr.set(r, Column::kTheta, 0.4 * std::sin(8.0 * tr.get(r, Column::kT)));
  }
  const std::string dir = tmp.path() + "/" + name;
  test::write_run_dir(dir, tr, "aftsmc_do", "exact", 0.5);
  return load_run(dir);
}

RenderOptions small_options() {
  RenderOptions o;
  o.width = 160;
  o.height = 120;
  o.write_frames = true;
  o.write_video = false;
  return o;
}

std::map<std::string, std::string> read_frames(const std::string& dir) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    files[entry.path().filename().string()] = read_file(entry.path().string());
  }
  return files;
}

bool have_program(const std::string& name) {
  try {
    return run_and_capture({name, "-version"}).exit_code == 0;
  } catch (const SpawnError&) {
    return false;
  }
}

TEST(RenderOutputs, FramesAreNumberedFromOneAndDeterministicWithThreads) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.png_threads = 1;
  const RenderReport one = render_runs(runs, o, tmp.path() + "/out1");
  o.png_threads = 2;
  const RenderReport two = render_runs(runs, o, tmp.path() + "/out2");
  EXPECT_EQ(one.frames, 31U);
  const auto a = read_frames(one.frames_dir);
  const auto b = read_frames(two.frames_dir);
  ASSERT_EQ(a.size(), 31U);
  EXPECT_EQ(a.begin()->first, "frame_000001.png");
  EXPECT_EQ(a.rbegin()->first, "frame_000031.png");
  EXPECT_EQ(a, b) << "same trajectory and options must give the same PNG bytes";
  // PNG signature.
  EXPECT_EQ(a.begin()->second.substr(1, 3), "PNG");
}

TEST(RenderOutputs, AShorterRenderRemovesStaleFrames) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  render_runs(runs, o, tmp.path() + "/out");
  o.t1 = 0.1;
  const RenderReport r = render_runs(runs, o, tmp.path() + "/out");
  EXPECT_EQ(r.frames, 7U);
  EXPECT_EQ(read_frames(r.frames_dir).size(), 7U);
}

TEST(RenderOutputs, SlowMotionAndWindowSetTheFrameCount) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.t0 = 0.1;
  o.t1 = 0.3;
  o.speed = 0.25;  // 0.2 s at quarter speed: 0.8 s of video at 60 fps
  o.fps = 30.0;
  const RenderReport r = render_runs(runs, o, tmp.path() + "/out");
  EXPECT_EQ(r.frames, 25U);
  EXPECT_NEAR(r.t0, 0.1, 1e-12);
  EXPECT_NEAR(r.t1, 0.3, 1e-9);
}

TEST(RenderOutputs, ProgressIsReportedOncePerFrame) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.t1 = 0.2;
  o.fps = 20.0;  // frames at 0, 0.05, ..., 0.2 s
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  o.on_frame = [&calls](std::size_t done, std::size_t total) { calls.emplace_back(done, total); };
  const RenderReport r = render_runs(runs, o, tmp.path() + "/out");
  ASSERT_EQ(r.frames, 5U);
  ASSERT_EQ(calls.size(), 5U);
  for (std::size_t k = 0; k < calls.size(); ++k) EXPECT_EQ(calls[k], std::make_pair(k + 1, std::size_t{5}));
}

TEST(RenderOutputs, VideoHasTheExpectedFrameCountAndSize) {
  if (!have_program("ffmpeg") || !have_program("ffprobe")) GTEST_SKIP() << "ffmpeg not installed";
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "a"), swinging_run(tmp, "b")};
  RenderOptions o = small_options();
  o.write_video = true;
  o.write_frames = false;
  o.layout = Layout::kTiles;
  const RenderReport r = render_runs(runs, o, tmp.path() + "/out");
  ASSERT_TRUE(fs::exists(r.video_path));
  EXPECT_FALSE(fs::exists(r.video_path + ".tmp"));
  EXPECT_FALSE(fs::exists(r.video_path + ".log"));
  const CaptureResult probe = run_and_capture(
      {"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames", "-show_entries",
       "stream=codec_name,width,height,pix_fmt,nb_read_frames", "-of",
       "default=noprint_wrappers=1", r.video_path});
  ASSERT_EQ(probe.exit_code, 0);
  std::printf("%s", probe.out.c_str());
  EXPECT_NE(probe.out.find("codec_name=h264"), std::string::npos);
  EXPECT_NE(probe.out.find("width=160"), std::string::npos);
  EXPECT_NE(probe.out.find("height=120"), std::string::npos);
  EXPECT_NE(probe.out.find("pix_fmt=yuv420p"), std::string::npos);
  EXPECT_NE(probe.out.find("nb_read_frames=31"), std::string::npos);
}

TEST(RenderOutputs, MissingFfmpegIsAClearErrorAndNothingIsWritten) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.write_video = true;  // and frames
  o.ffmpeg_program = "cartpole-test-no-such-ffmpeg";
  const std::string out = tmp.path() + "/out";
  try {
    (void)render_runs(runs, o, out);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    std::printf("error: %s\n", message.c_str());
    EXPECT_NE(message.find("apt-get install ffmpeg"), std::string::npos);
    EXPECT_NE(message.find("cartpole-test-no-such-ffmpeg"), std::string::npos);
    EXPECT_NE(message.find("--frames"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out + "/video.mp4"));
  EXPECT_FALSE(fs::exists(out + "/video.mp4.tmp"));
  EXPECT_FALSE(fs::exists(out + "/frames/frame_000001.png")) << "fails before rendering";
}

// A path (not a name looked up on PATH) that does not exist is said to be
// missing, not "not on PATH".
TEST(RenderOutputs, AMissingFfmpegPathIsNamedAsMissing) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.write_video = true;
  o.ffmpeg_program = tmp.path() + "/no-such/ffmpeg";
  try {
    (void)render_runs(runs, o, tmp.path() + "/out");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--video needs the program '" + o.ffmpeg_program +
                                         "', which does not exist: give an ffmpeg's path, or render PNG frames "
                                         "only with --frames");
  }
}

// A program that exists but is no ffmpeg is refused before any frame.
TEST(RenderOutputs, AProgramThatIsNoFfmpegIsRefusedBeforeTheWork) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.write_video = true;
  o.ffmpeg_program = "/bin/false";
  const std::string out = tmp.path() + "/out";
  try {
    (void)render_runs_into_folder(runs, o, out, "--out");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--ffmpeg /bin/false: `/bin/false -version` exited 1: not a working ffmpeg");
  }
  EXPECT_FALSE(fs::exists(out + "/frames/frame_000001.png")) << "fails before rendering";
}

TEST(RenderOutputs, WithoutFfmpegOnPathFramesStillWork) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  const char* old = std::getenv("PATH");
  const std::string saved = old ? old : "";
  ::setenv("PATH", tmp.path().c_str(), 1);  // a PATH without ffmpeg
  RenderOptions o = small_options();
  RenderReport frames_only;
  bool video_failed_clearly = false;
  try {
    frames_only = render_runs(runs, o, tmp.path() + "/frames_only");
    o.write_video = true;
    (void)render_runs(runs, o, tmp.path() + "/with_video");
  } catch (const InputError& e) {
    video_failed_clearly = std::string(e.what()).find("apt-get install ffmpeg") != std::string::npos;
  }
  ::setenv("PATH", saved.c_str(), 1);
  EXPECT_EQ(frames_only.frames, 31U);
  EXPECT_EQ(read_frames(frames_only.frames_dir).size(), 31U);
  EXPECT_TRUE(video_failed_clearly);
}

TEST(RenderOutputs, FfmpegThatFailsLeavesNoVideo) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {swinging_run(tmp, "run")};
  RenderOptions o = small_options();
  o.write_frames = false;
  o.write_video = true;
  o.ffmpeg_program = "false";  // starts, reads nothing, exits 1
  const std::string out = tmp.path() + "/out";
  try {
    (void)render_runs(runs, o, out);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    std::printf("error: %s\n", e.what());
    EXPECT_NE(std::string(e.what()).find("ffmpeg"), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(out + "/video.mp4"));
  EXPECT_FALSE(fs::exists(out + "/video.mp4.tmp"));
  EXPECT_FALSE(fs::exists(out + "/video.mp4.log"));
}

}  // namespace
}  // namespace cartpole
