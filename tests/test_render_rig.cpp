// What a video shows of the rig beyond the cart and a rigid rod, checked by
// its pixels: the track's ends where the cart's joint limit puts them (from
// a bumpered lab.toml run end to end, too), an impact flashed, the tip mass,
// a flexible pole bent by its joints; and the impacts found in a trajectory.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>
#include <string>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/render/camera.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/rig.h"
#include "cartpole/render/run_loader.h"
#include "pole_shape.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

using test::Blob;
using test::StateSpec;

constexpr int kWidth = 640;
constexpr int kHeight = 360;
constexpr double kPoleLength = 0.5;

// The brackets' safety yellow under the scene's lights (not the pole's
// orange, whose green is below two thirds of its red).
bool is_end_stop_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 110 && 4 * g > 3 * r && 3 * g < 3 * r + 10 && 3 * b < g;
}
bool is_flash_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 150 && 2 * g < r && b > g + 20;
}
bool is_limit_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 110 && 3 * g < r && 3 * b < 2 * r && b > g;
}
bool is_tip_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r < 110 && g < 110 && b < 120 && b >= r && r > 25 && b - r < 20;
}

Image render(const SceneSetup& setup, const RunPose& pose, double t = 1.0) {
  const auto renderer = make_osmesa_renderer(setup);
  FrameState frame;
  frame.t = t;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {pose};
  return renderer->render(frame);
}

SceneSetup rig_setup(double half_length, bool bumpers) {
  SceneSetup setup = test::one_run_setup(kWidth, kHeight, kPoleLength);
  setup.runs[0].rig.half_length = half_length;
  setup.runs[0].rig.bumpers = bumpers;
  return setup;
}

// The screen column of x [m] (camera at x = 0) at depth z of the scene.
double column_of(double x, double z) {
  const SceneGeometry g = make_scene_geometry(kPoleLength);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  const CameraFraming f = frame_camera(g, kPoleLength, aspect);
  const double half_width = f.half_height * aspect * (f.distance + g.pole_plane_z - z) / f.distance;
  return 0.5 * kWidth * (1.0 + x / half_width);
}

TEST(RenderRig, BothBumpersStandWhereTheCartsTrimMeetsThemAtTheJointLimit) {
  const Image image = render(rig_setup(0.5, true), test::pose_of(StateSpec{}));
  const Blob left = test::find_blob(image, is_end_stop_pixel, 0, kWidth / 2);
  const Blob right = test::find_blob(image, is_end_stop_pixel, kWidth / 2, kWidth);
  ASSERT_GT(left.count, 100U) << "no left end stop";
  ASSERT_GT(right.count, 100U) << "no right end stop";
  // The bracket's outer edge: 0.15 m (half the cart) + 3 mm (its trim) + 3 cm
  // of pad + the 2.5 cm bracket beyond the limit, on its front face, which
  // stops 1.2 cm behind the pole's plane (z = 0.115 - 0.012 - 0.04 m).
  const double outer = 0.5 + 0.15 + 0.003 + 0.03 + 0.025;
  const double front = 0.063;
  EXPECT_NEAR(left.min_col, column_of(-outer, front), 2.0);
  EXPECT_NEAR(right.max_col + 1, column_of(outer, front), 2.0);
  const Blob cart = test::find_blob(image, test::is_cart_pixel);
  EXPECT_LT(left.max_col, cart.min_col);
  EXPECT_GT(right.min_col, cart.max_col);
}

TEST(RenderRig, AnEndlessTrackHasNoEndsAndALimitWithoutBumpersIsARedPlate) {
  const Image endless = render(rig_setup(0.0, true), test::pose_of(StateSpec{}));
  EXPECT_EQ(test::find_blob(endless, is_end_stop_pixel).count, 0U);
  EXPECT_EQ(test::find_blob(endless, is_limit_pixel).count, 0U);
  const Image limit = render(rig_setup(0.5, false), test::pose_of(StateSpec{}));
  EXPECT_EQ(test::find_blob(limit, is_end_stop_pixel).count, 0U);
  const Blob left = test::find_blob(limit, is_limit_pixel, 0, kWidth / 2);
  const Blob right = test::find_blob(limit, is_limit_pixel, kWidth / 2, kWidth);
  ASSERT_GT(left.count, 30U);
  ASSERT_GT(right.count, 30U);
  EXPECT_NEAR(right.max_col + 1, column_of(0.5 + 0.153 + 0.012, 0.063), 2.0);
  EXPECT_NEAR(left.min_col, column_of(-(0.5 + 0.153 + 0.012), 0.063), 2.0);
}

TEST(RenderRig, AnImpactFlashesItsStopAndFades) {
  SceneSetup setup = rig_setup(0.5, true);
  setup.runs[0].rig.impacts = {{1.0, 1, 4.8}};
  StateSpec at_stop;
  at_stop.x = 0.45;  // follow camera: both stops in view
  const auto flash_at = [&](double t, int col0, int col1) {
    return test::find_blob(render(setup, test::pose_of(at_stop), t), is_flash_pixel, col0, col1).count;
  };
  EXPECT_EQ(flash_at(0.99, 0, kWidth), 0U) << "before the impact";
  EXPECT_GT(flash_at(1.02, kWidth / 2, kWidth), 100U) << "just after it, at the right stop";
  EXPECT_EQ(flash_at(1.02, 0, kWidth / 2), 0U) << "the left stop was not hit";
  EXPECT_EQ(flash_at(1.0 + 0.26, 0, kWidth), 0U) << "faded after 0.25 s";
}

TEST(RenderRig, ImpactsAreFoundWhereTheCartStopsOrReboundsAtAStop) {
  // Rows every 2 ms: into the +0.5 m stop at 2 m/s, out at 0.6 m/s; later
  // into the -0.5 m stop at 0.1 m/s (resting contact, no impact), then at 1 m/s.
  Trajectory tr;
  const auto row = [&](double t, double x, double v) {
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, t);
    tr.set(r, Column::kX, x);
    tr.set(r, Column::kXDot, v);
    tr.set(r, Column::kTheta, 0.0);
  };
  row(0.000, 0.494, 2.0);
  row(0.002, 0.498, 2.0);
  row(0.004, 0.4995, -0.6);
  row(0.006, 0.4983, -0.6);
  row(1.000, -0.4998, -0.1);
  row(1.002, -0.5, 0.0);
  row(2.000, -0.497, -1.0);
  row(2.002, -0.4995, 0.3);
  const std::vector<Impact> impacts = find_impacts(tr, 0.5);
  ASSERT_EQ(impacts.size(), 2U);
  EXPECT_DOUBLE_EQ(impacts[0].t, 0.004);
  EXPECT_EQ(impacts[0].side, 1);
  EXPECT_DOUBLE_EQ(impacts[0].speed, 2.0);
  EXPECT_DOUBLE_EQ(impacts[1].t, 2.002);
  EXPECT_EQ(impacts[1].side, -1);
  EXPECT_DOUBLE_EQ(impacts[1].speed, 1.0);
  EXPECT_TRUE(find_impacts(tr, 0.0).empty()) << "an endless track has no stops";
  // The flash: 1 at the impact, half-way after half the duration, gone after it.
  EXPECT_DOUBLE_EQ(impact_flash(impacts, 1, 0.004, 0.2), 1.0);
  EXPECT_NEAR(impact_flash(impacts, 1, 0.104, 0.2), 0.5, 1e-12);
  EXPECT_NEAR(impact_flash(impacts, 1, 0.204, 0.2), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(impact_flash(impacts, -1, 0.1, 0.2), 0.0);
  EXPECT_DOUBLE_EQ(impact_flash(impacts, 1, 0.003, 0.2), 0.0);
}

TEST(RenderRig, ATipMassIsABallAtTheTip) {
  SceneSetup setup = test::one_run_setup(kWidth, kHeight, kPoleLength);
  StateSpec state;
  state.theta = 0.6;
  const Image bare = render(setup, test::pose_of(state));
  setup.runs[0].rig.tip_mass = 0.02;
  const Image tipped = render(setup, test::pose_of(state));
  // Only around the tip, at (-sin 0.6, cos 0.6) * 0.5 m from the pivot.
  const Blob changed = test::changed_pixels(bare, tipped);
  ASSERT_GT(changed.count, 30U);
  const double tip_col = column_of(-kPoleLength * std::sin(0.6), make_scene_geometry(kPoleLength).pole_plane_z);
  EXPECT_NEAR(changed.mean_col, tip_col, 4.0);
  EXPECT_LT(changed.max_col - changed.min_col, 30);
  EXPECT_GT(test::find_blob(tipped, is_tip_pixel, changed.min_col, changed.max_col + 1, changed.min_row,
                            changed.max_row + 1).count,
            15U);
}

TEST(RenderRig, AFlexiblePoleIsDrawnBentFromItsSegmentsAngles) {
  const SceneSetup setup = test::one_run_setup(kWidth, kHeight, kPoleLength);
  RunPose pose = test::pose_of(StateSpec{});
  pose.bends = 1;
  pose.bend[0] = 0.5;  // the outer half turns 0.5 rad to the left
  const Image image = render(setup, pose);
  const SceneGeometry g = make_scene_geometry(kPoleLength);
  const double aspect = static_cast<double>(kWidth) / kHeight;
  const CameraFraming f = frame_camera(g, kPoleLength, aspect);
  const double px_per_m = 0.5 * kHeight / f.half_height;
  const double pivot_row = 0.5 * kHeight;  // the eye is level with the pivot
  const int joint_row = static_cast<int>(std::round(pivot_row - 0.25 * px_per_m));
  // The inner half stands upright at the centre column; the outer half leans along 0.5 rad.
  const Blob inner = test::find_blob(image, test::is_pole_pixel, 0, kWidth, joint_row + 4,
                                     static_cast<int>(pivot_row) - 8);
  const Blob outer = test::find_blob(image, test::is_pole_pixel, 0, kWidth, 0, joint_row - 4);
  ASSERT_GT(inner.count, 50U);
  ASSERT_GT(outer.count, 50U);
  EXPECT_NEAR(inner.mean_col, 0.5 * kWidth, 1.5);
  EXPECT_NEAR(test::pole_angle(inner, 0.5 * kWidth), 0.0, 0.05);
  const PoleShape shape = pole_shape(pose, kPoleLength);
  const double joint_col = 0.5 * kWidth + shape.joint_x(1) * px_per_m;
  EXPECT_NEAR(test::pole_angle(outer, joint_col), 0.5, 0.06);
  EXPECT_LT(outer.min_col, 0.5 * kWidth + shape.joint_x(2) * px_per_m + 10);
}

// End to end: a bumpered lab.toml run on Bullet, its first frame as
// `render` writes it. The run records the pole's bending (bend_1) for it.
TEST(RenderRig, AFrameOfABumperedLabRunShowsBothEndStops) {
  test::TempDir tmp;
  Scenario s = load_builtin_scenario(std::string(CARTPOLE_ASSET_DIR) + "/scenarios/lab.toml");
  for (const char* o : {"sim.duration=0.3", "track.half_length=0.5", "track.end_stop=bumper",
                        "track.restitution=0.3"}) {
    apply_override(s, o);
  }
  const RunOutcome run = run_scenario(s);
  const std::string dir = tmp.path() + "/lab";
  write_run(dir, run);
  const std::vector<RunToRender> runs = {load_run(dir)};
  EXPECT_TRUE(runs[0].rig.bumpers);
  EXPECT_DOUBLE_EQ(runs[0].rig.half_length, 0.5);
  EXPECT_DOUBLE_EQ(runs[0].rig.tip_mass, 0.02);
  const auto bend = runs[0].trajectory.column_named("bend_1");
  ASSERT_TRUE(bend.has_value()) << "lab.toml's pole has 2 segments: one bending joint";
  double largest = 0.0;
  for (const double q : *bend) largest = std::max(largest, std::abs(q));
  EXPECT_GT(largest, 0.0);
  EXPECT_LT(largest, 0.1);
  RenderOptions o;
  o.width = kWidth;
  o.height = kHeight;
  o.write_video = false;
  o.fps = 5.0;
  Image first;
  render_each_frame(runs, o, frame_clock_for_runs(runs, o), [&](std::size_t k, const Image& image) {
    if (k == 0) first = image;
  });
  const Blob left = test::find_blob(first, is_end_stop_pixel, 0, kWidth / 2);
  const Blob right = test::find_blob(first, is_end_stop_pixel, kWidth / 2, kWidth);
  EXPECT_GT(left.count, 100U);
  EXPECT_GT(right.count, 100U);
}

}  // namespace
}  // namespace cartpole
