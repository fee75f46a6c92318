// The video's corner line names the run's non-default truth, actuator,
// sensor and track options, and draws where the travel bar is not.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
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

}  // namespace
}  // namespace cartpole
