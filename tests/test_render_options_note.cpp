// The video's corner line names the run's non-default truth, actuator,
// sensor and track options, and draws where the travel bar is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <string>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/render/png_encode.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "command_line.h"
#include "options_note.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

std::string write_paper_run(const test::TempDir& tmp, const std::string& name,
                            const std::vector<std::string>& overrides) {
  Scenario s = load_builtin_scenario(std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml");
  s.select_plant("paper");
  apply_override(s, "sim.duration=0.2");
  for (const std::string& o : overrides) apply_override(s, o);
  const RunOutcome run = run_scenario(s);
  const std::string dir = tmp.path() + "/" + name;
  write_run(dir, run);
  return dir;
}

TEST(OptionsNote, NamesTheTruthSideOptionsThatDifferFromTheDefaults) {
  test::TempDir tmp;
  const std::string plain = write_paper_run(tmp, "plain", {});
  const std::string rig = write_paper_run(tmp, "rig", {"truth.cart_coulomb=1", "actuator.u_max=20",
                                                       "sensor.seed=9", "controller.aftsmc-do.k1=6"});
  EXPECT_EQ(cli::options_note(plain), "");
  // Schema order; the seed and the controller's gains are not truth-side options.
  EXPECT_EQ(cli::options_note(rig), "truth.cart_coulomb = 1.0 N, actuator.u_max = 20.0 N");
  EXPECT_EQ(cli::options_note(tmp.path() + "/absent"), "");
}

TEST(OptionsNote, TheLineIsDrawnInTheBottomLeftCorner) {
  test::TempDir tmp;
  const std::vector<RunToRender> runs = {load_run(write_paper_run(tmp, "run", {}))};
  RenderOptions o;
  o.width = 640;
  o.height = 480;
  o.write_video = false;
  o.fps = 5.0;  // frames at 0 and 0.2 s; the first is compared
  const auto frame = [&](const std::string& note) {
    o.options_note = note;
    Image out;
    render_each_frame(runs, o, frame_clock_for_runs(runs, o), [&](std::size_t k, const Image& image) {
      if (k == 0) out = image;
    });
    return out;
  };
  const Image without = frame("");
  const Image with = frame("truth.cart_coulomb = 1.0 N");
  int changed_left = 0, changed_right = 0;
  for (int row = 240; row < 480; ++row) {
    for (int col = 0; col < 640; ++col) {
      if (std::memcmp(without.pixel(col, row), with.pixel(col, row), 3) == 0) continue;
      (col < 320 ? changed_left : changed_right) += 1;
    }
  }
  EXPECT_GT(changed_left, 200);   // the panel and its text
  EXPECT_EQ(changed_right, 0);    // nothing else moved
}

// The first frame of `runs` rendered with `o` and `note`.
Image first_frame(const std::vector<RunToRender>& runs, RenderOptions o, const std::string& note) {
  o.options_note = note;
  o.write_video = false;
  Image out;
  render_each_frame(runs, o, frame_clock_for_runs(runs, o), [&](std::size_t k, const Image& image) {
    if (k == 0) out = image;
  });
  return out;
}

TEST(OptionsNote, TilesShareOneNoteAtTwelvePixelsOrMore) {
  test::TempDir tmp;
  const RunToRender run = load_run(write_paper_run(tmp, "run", {}));
  const std::vector<RunToRender> runs(4, run);  // 2 x 2 tiles of 320 x 240
  RenderOptions o;
  o.width = 640;
  o.height = 480;
  o.fps = 5.0;
  o.layout = Layout::kTiles;
  const Image without = first_frame(runs, o, "");
  const Image with = first_frame(runs, o, "truth.cart_coulomb = 1.0 N");
  int changed_top = 0, changed_bottom_right = 0, text_top = 480, text_bottom = -1;
  for (int row = 0; row < 480; ++row) {
    for (int col = 0; col < 640; ++col) {
      if (std::memcmp(without.pixel(col, row), with.pixel(col, row), 3) == 0) continue;
      if (row < 240) ++changed_top;
      if (row >= 240 && col >= 320) ++changed_bottom_right;
      const std::uint8_t* p = with.pixel(col, row);
      if (std::max({p[0], p[1], p[2]}) < 160) {  // the note's grey glyphs on its white panel
        text_top = std::min(text_top, row);
        text_bottom = std::max(text_bottom, row);
      }
    }
  }
  EXPECT_EQ(changed_top, 0) << "the upper tiles have no note of their own";
  EXPECT_EQ(changed_bottom_right, 0) << "one note, in the frame's bottom-left corner";
  // Capitals and ascenders of 12 px DejaVu Sans are about 9 px tall.
  EXPECT_GE(text_bottom - text_top + 1, 9) << "rows " << text_top << ".." << text_bottom;
}

TEST(OptionsNote, NoNoteLeavesTheNoteOut) {
  test::TempDir tmp;
  const std::string dir = write_paper_run(tmp, "rig", {"actuator.u_max=20"});
  ASSERT_EQ(cli::options_note(dir), "actuator.u_max = 20.0 N");
  const auto frame_file = [&](const std::string& out, bool no_note) {
    std::vector<std::string> args = {"cartpole", "render", dir, "--frames", "--width", "320", "--height", "240",
                                     "--fps", "5", "--out", tmp.path() + "/" + out};
    if (no_note) args.push_back("--no-note");
    std::vector<const char*> argv;
    for (const std::string& a : args) argv.push_back(a.c_str());
    ::testing::internal::CaptureStdout();
    const int code = cli::run_command_line(static_cast<int>(argv.size()), argv.data(), nullptr);
    ::testing::internal::GetCapturedStdout();
    EXPECT_EQ(code, 0);
    return read_file(tmp.path() + "/" + out + "/frames/frame_000001.png");
  };
  const std::vector<RunToRender> runs = {load_run(dir)};
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.fps = 5.0;
  EXPECT_EQ(frame_file("without", true), encode_png(first_frame(runs, o, "")));
  EXPECT_EQ(frame_file("with", false), encode_png(first_frame(runs, o, "actuator.u_max = 20.0 N")));
}

}  // namespace
}  // namespace cartpole
