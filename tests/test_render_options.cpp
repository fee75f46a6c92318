// Option validation, frame sampling and run loading: bad input gives one
// InputError line naming the option (or file) and the allowed range.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/render_options.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

// Runs f, expects InputError whose message contains every fragment.
void expect_input_error(const std::function<void()>& f, std::initializer_list<const char*> parts) {
  try {
    f();
    ADD_FAILURE() << "expected InputError containing '" << *parts.begin() << "'";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
    for (const char* p : parts) EXPECT_NE(message.find(p), std::string::npos) << message;
  }
}

TEST(RenderOptions, DefaultsAndTheEdgesOfEachRangeAreValid) {
  // The defaults: 1280x720, 60 fps, 4x MSAA, a video; their frame buffers
  // take 1280 x 720 x (19 + 8 x 4) = 47001600 bytes, under the 1 GiB budget.
  const RenderOptions defaults;
  EXPECT_EQ(defaults.width, 1280);
  EXPECT_EQ(defaults.height, 720);
  EXPECT_TRUE(defaults.write_video);
  EXPECT_EQ(frame_buffer_bytes(defaults), 47001600.0);
  EXPECT_NO_THROW(validate_render_options(defaults));
  // Each range is closed where the header says it is.
  const auto valid = [](auto change) {
    RenderOptions o;
    change(o);
    validate_render_options(o);
  };
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.width = o.height = 16; }));
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.fps = o.speed = 1000.0; }));
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.msaa_samples = 16; }));
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.msaa_samples = 0; }));
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.video_crf = 51; }));
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.png_threads = 64; }));
  // The header's examples of the budget: 4096x4096 with 4x MSAA (816 MiB) is
  // allowed, 8192x8192 with 4x MSAA (3264 MiB) is not.
  EXPECT_NO_THROW(valid([](RenderOptions& o) { o.width = o.height = 4096; }));
  expect_input_error([&] { valid([](RenderOptions& o) { o.width = o.height = 8192; }); }, {"3264 MiB", "1024 MiB"});
}

TEST(RenderOptions, BadValuesNameTheOptionAndRange) {
  const auto with = [](auto change) {
    return [change] {
      RenderOptions o;
      change(o);
      validate_render_options(o);
    };
  };
  expect_input_error(with([](RenderOptions& o) { o.width = 0; }), {"--width", "[16, 8192]", "got 0"});
  expect_input_error(with([](RenderOptions& o) { o.width = -640; }), {"--width", "got -640"});
  expect_input_error(with([](RenderOptions& o) { o.height = 9000; }), {"--height", "got 9000"});
  expect_input_error(with([](RenderOptions& o) { o.fps = 0.0; }), {"--fps", "(0, 1000]"});
  expect_input_error(with([](RenderOptions& o) { o.fps = -30.0; }), {"--fps", "got -30"});
  expect_input_error(with([](RenderOptions& o) { o.fps = std::nan(""); }), {"--fps"});
  expect_input_error(with([](RenderOptions& o) { o.speed = 0.0; }), {"--speed", "(0, 1000]"});
  expect_input_error(with([](RenderOptions& o) { o.speed = -1.0; }), {"--speed", "got -1"});
  expect_input_error(with([](RenderOptions& o) { o.t0 = 2.0, o.t1 = 1.0; }),
                     {"--t0/--t1", "[2, 1] s is empty"});
  expect_input_error(with([](RenderOptions& o) { o.t0 = 1.0, o.t1 = 1.0; }), {"empty"});
  expect_input_error(with([](RenderOptions& o) { o.width = 641; }),
                     {"--video", "even", "641x720"});
  // render_runs (not the options alone: render_each_frame has no writers) refuses nothing to write.
  expect_input_error([] {
    RenderOptions o;
    o.write_video = false;
    (void)render_runs({}, o, "unused");
  }, {"--video", "--frames"});
  expect_input_error(with([](RenderOptions& o) { o.video_crf = 60; }), {"--crf", "[0, 51]"});
  // A camera where a double cannot place the scene to a micrometre.
  expect_input_error(with([](RenderOptions& o) { o.fixed_camera_x = 1e300; }),
                     {"--camera-x", "got 1e+300", "|x| <= 1e+09 m"});
  expect_input_error(with([](RenderOptions& o) { o.fixed_camera_x = -2e9; }), {"--camera-x", "got -2e+09"});
  // Odd sizes are fine for PNG frames.
  RenderOptions frames;
  frames.write_video = false;
  frames.write_frames = true;
  frames.width = 641;
  EXPECT_NO_THROW(validate_render_options(frames));
}

TEST(FrameClock, CountsFramesFromFpsSpeedAndWindow) {
  RenderOptions o;
  FrameClock c = make_frame_clock(o, 0.0, 10.0);
  EXPECT_EQ(c.count, 601U);  // 10 s at 60 fps, both ends
  EXPECT_DOUBLE_EQ(c.time(600), 10.0);
  o.speed = 0.25;
  c = make_frame_clock(o, 0.0, 10.0);
  EXPECT_EQ(c.count, 2401U);
  EXPECT_DOUBLE_EQ(c.step, 0.25 / 60.0);
  o.speed = 1.0;
  o.t0 = 2.0;
  o.t1 = 3.0;
  c = make_frame_clock(o, 0.0, 10.0);
  EXPECT_EQ(c.count, 61U);
  EXPECT_DOUBLE_EQ(c.time(0), 2.0);
}

TEST(FrameClock, RejectsEmptyOutsideOrHugeWindows) {
  RenderOptions o;
  expect_input_error([&] { (void)make_frame_clock(o, 1.0, 1.0); }, {"--t0/--t1", "empty"});
  o.t0 = 20.0;
  o.t1 = 30.0;
  expect_input_error([&] { (void)make_frame_clock(o, 0.0, 10.0); }, {"outside", "[0, 10] s"});
  o.t0 = std::nullopt;
  o.t1 = std::nullopt;
  o.speed = 1e-4;
  expect_input_error([&] { (void)make_frame_clock(o, 0.0, 10.0); }, {"--t0/--t1", "--speed", "at most"});
}

TEST(SamplePose, InterpolatesLinearlyAndHoldsTheEnds) {
  Trajectory tr;
  for (int k = 0; k < 3; ++k) {
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, 0.1 * k);
    tr.set(r, Column::kX, 1.0 * k);
    tr.set(r, Column::kTheta, k == 2 ? -0.2 : 0.2 * k);
    tr.set(r, Column::kU, 10.0);
  }
  RunPose p = sample_pose(tr, 0.05);
  EXPECT_NEAR(p.x, 0.5, 1e-12);
  EXPECT_NEAR(p.theta, 0.1, 1e-12);
  EXPECT_TRUE(std::isnan(p.theta_ref)) << "not logged stays NaN";
  EXPECT_EQ(p.x_dot, 0.0) << "not logged: 0";
  p = sample_pose(tr, 0.175);
  EXPECT_NEAR(p.theta, 0.2 - 0.4 * 0.75, 1e-12);
  p = sample_pose(tr, -1.0);
  EXPECT_EQ(p.x, 0.0);
  EXPECT_FALSE(p.ended);
  p = sample_pose(tr, 5.0);
  EXPECT_EQ(p.x, 2.0);
  EXPECT_TRUE(p.ended);
}

TEST(LoadRun, ReadsLabelsAndThePoleLength) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}), "afotvsmc", "bullet", 0.8);
  const RunToRender run = load_run(dir);
  EXPECT_EQ(run.controller, "afotvsmc");
  EXPECT_EQ(run.plant, "bullet");
  EXPECT_EQ(run.status, "ok");
  EXPECT_DOUBLE_EQ(run.pole_length, 0.8);
  EXPECT_EQ(run.trajectory.rows(), 101U);
}

TEST(LoadRun, PoleLengthDefaultsWhenAbsentOrNan) {
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}));
  EXPECT_DOUBLE_EQ(load_run(dir).pole_length, kDefaultPoleLength);
  write_file_atomically(dir + "/scenario.toml", "[truth]\npole_length = nan\n");
  EXPECT_DOUBLE_EQ(load_run(dir).pole_length, kDefaultPoleLength);
  write_file_atomically(dir + "/scenario.toml", "[truth]\nurdf = \"x.urdf\"\n");
  EXPECT_DOUBLE_EQ(load_run(dir).pole_length, kDefaultPoleLength);
}

TEST(LoadRun, BadRunFoldersAreClearErrors) {
  test::TempDir tmp;
  expect_input_error([&] { (void)load_run(tmp.path() + "/nope"); }, {"RUN_DIR", "not a directory"});
  const std::string empty = tmp.path() + "/empty";
  std::filesystem::create_directory(empty);
  expect_input_error([&] { (void)load_run(empty); }, {"RUN_DIR", "no trajectory.csv"});

  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}));
  write_file_atomically(dir + "/scenario.toml", "[truth]\npole_length = -0.5\n");
  expect_input_error([&] { (void)load_run(dir); },
                     {"scenario.toml", "truth.pole_length", "(0, 100) m", "-0.5"});
  write_file_atomically(dir + "/scenario.toml", "[truth]\npole_length = \"long\"\n");
  expect_input_error([&] { (void)load_run(dir); }, {"truth.pole_length", "number"});
  std::filesystem::remove(dir + "/scenario.toml");
  write_file_atomically(dir + "/summary.json", "{ not json");
  expect_input_error([&] { (void)load_run(dir); }, {"summary.json", "not valid JSON"});
  std::filesystem::remove(dir + "/summary.json");
  write_file_atomically(dir + "/trajectory.csv", "t,x,theta\n0,0,0\n0,0,0\n");
  expect_input_error([&] { (void)load_run(dir); }, {"trajectory.csv", "t must increase", "row 2"});
  write_file_atomically(dir + "/trajectory.csv", "t,x,theta\n0,0,\n");
  expect_input_error([&] { (void)load_run(dir); }, {"theta is missing"});
}

TEST(LoadRun, ARunWithoutCartPositionIsDrawnAtRest) {
  // The "paper" plant models theta only: x and x_dot are empty in every row.
  test::TempDir tmp;
  const std::string dir = tmp.path() + "/run";
  test::write_run_dir(dir, test::constant_trajectory({}));
  write_file_atomically(dir + "/trajectory.csv", "t,x,x_dot,theta\n0,,,0.3\n0.05,,,0.2\n0.1,,,0.1\n");
  const RunToRender run = load_run(dir);
  EXPECT_FALSE(has_cart_position(run.trajectory));
  EXPECT_EQ(sample_pose(run.trajectory, 0.07).x, 0.0);
  RenderOptions o;
  o.width = 64;
  o.height = 48;
  o.write_video = false;
  o.write_frames = true;
  EXPECT_EQ(render_runs({run}, o, tmp.path() + "/out").frames, 7U);

  write_file_atomically(dir + "/trajectory.csv", "t,x,theta\n0,0,0\n0.1,,0\n");
  expect_input_error([&] { (void)load_run(dir); }, {"x is missing", "row 2", "every row or in none"});
}

TEST(RenderRuns, ValidatesBeforeWritingAnything) {
  test::TempDir tmp;
  RunToRender run;
  run.name = "r";
  run.trajectory = test::constant_trajectory({});
  RenderOptions o;
  o.width = 0;
  const std::string out = tmp.path() + "/out";
  expect_input_error([&] { (void)render_runs({run}, o, out); }, {"--width"});
  expect_input_error([&] { (void)render_runs({}, RenderOptions{}, out); }, {"RUN_DIR"});
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace cartpole
