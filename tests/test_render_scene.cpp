// The rendered scene checked by its pixels: the pole lies along theta on
// screen (sign convention: positive theta leans the tip to the LEFT), it has
// its true length, and the cart sits where x and the camera mode put it.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include <unistd.h>

#include "cartpole/render/camera.h"
#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/renderer.h"
#include "cartpole/base/atomic_file.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

using test::Blob;
using test::StateSpec;

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr int kWidth = 640;
constexpr int kHeight = 480;

Image render_one(const SceneSetup& setup, const StateSpec& state) {
  const auto renderer = make_osmesa_renderer(setup);
  FrameState frame;
  frame.t = 1.25;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {test::pose_of(state)};
  return renderer->render(frame);
}

struct AngleCase {
  double theta_deg;
  double pole_length;  // [m]
};

class PoleAngle : public ::testing::TestWithParam<AngleCase> {};

TEST_P(PoleAngle, PoleLiesAlongThetaOnScreen) {
  const AngleCase c = GetParam();
  StateSpec state;
  state.x = 12.5;  // follow camera: the pivot is at the centre column
  state.theta = c.theta_deg * kDeg;
  const Image image = render_one(test::one_run_setup(kWidth, kHeight, c.pole_length), state);
  const Blob pole = test::find_blob(image, test::is_pole_pixel);
  ASSERT_GT(pole.count, 200U) << "pole not found";
  const double measured = test::pole_angle(pole, 0.5 * kWidth) / kDeg;
  std::printf("theta %+6.1f deg, 2l %.2f m: measured %+7.2f deg from %zu pixels\n", c.theta_deg,
              c.pole_length, measured, pole.count);
  EXPECT_NEAR(measured, c.theta_deg, 2.0);
  if (c.theta_deg > 3.0) {
    EXPECT_LT(pole.mean_col, 0.5 * kWidth) << "positive theta leans left";
  }
  if (c.theta_deg < -3.0) {
    EXPECT_GT(pole.mean_col, 0.5 * kWidth) << "negative theta leans right";
  }
}

INSTANTIATE_TEST_SUITE_P(
    SeveralAnglesBothSigns, PoleAngle,
    ::testing::Values(AngleCase{0.0, 0.5}, AngleCase{10.0, 0.5}, AngleCase{-10.0, 0.5},
                      AngleCase{30.0, 0.5}, AngleCase{-30.0, 0.5}, AngleCase{60.0, 0.5},
                      AngleCase{-60.0, 0.5}, AngleCase{90.0, 0.5}, AngleCase{-90.0, 0.5},
                      AngleCase{135.0, 0.5}, AngleCase{-135.0, 0.5}, AngleCase{45.0, 1.2},
                      AngleCase{-20.0, 0.3}));

TEST(RenderScene, ReferenceGhostDoesNotDisturbThePoleAndLiesAlongThetaRef) {
  StateSpec state;
  state.theta = 15.0 * kDeg;
  const SceneSetup setup = test::one_run_setup(kWidth, kHeight, 0.5);
  const Image without = render_one(setup, state);
  state.theta_ref = -25.0 * kDeg;
  const Image with = render_one(setup, state);

  const Blob pole = test::find_blob(with, test::is_pole_pixel);
  EXPECT_NEAR(test::pole_angle(pole, 0.5 * kWidth) / kDeg, 15.0, 2.0);
  // The ghost is what the reference adds to the picture; restrict to the
  // scene area (the panel's theta_ref value changes too).
  Image a = without, b = with;
  const int panel_right = kWidth / 3;
  const int panel_bottom = kHeight / 3;
  for (int row = 0; row < panel_bottom; ++row) {
    for (int col = 0; col < panel_right; ++col) {
      for (int k = 0; k < 3; ++k) {
        const std::size_t i = (static_cast<std::size_t>(row) * kWidth + col) * 3 + k;
        a.rgb[i] = b.rgb[i] = 0;
      }
    }
  }
  const Blob ghost = test::changed_pixels(a, b);
  ASSERT_GT(ghost.count, 200U);
  const double ghost_deg = test::pole_angle(ghost, 0.5 * kWidth) / kDeg;
  std::printf("ghost at theta_ref -25 deg: measured %+.2f deg\n", ghost_deg);
  EXPECT_NEAR(ghost_deg, -25.0, 2.0);
}

TEST(RenderScene, PoleHasItsTrueLength) {
  // theta = 90 deg: the pole points left from the pivot (the centre column).
  // Its length in pixels against the cart's width (0.30 m) gives 2l.
  for (const double length : {0.5, 0.8}) {
    StateSpec state;
    state.theta = 90.0 * kDeg;
    const Image image = render_one(test::one_run_setup(kWidth, kHeight, length), state);
    const Blob pole = test::find_blob(image, test::is_pole_pixel);
    const Blob cart = test::find_blob(image, test::is_cart_pixel);
    ASSERT_GT(cart.count, 100U);
    const double pole_px = 0.5 * kWidth - pole.min_col;
    // The cart body's front face is 0.035 m behind the pole plane; scale its
    // width to the pole plane (perspective) before comparing.
    const SceneGeometry g = make_scene_geometry(length);
    const CameraFraming f = frame_camera(g, length, static_cast<double>(kWidth) / kHeight);
    const double to_pole_plane = (f.distance + g.pole_plane_z - 0.5 * g.cart_depth) / f.distance;
    const Blob body = test::find_blob(image, test::is_cart_pixel, 0, kWidth,
                                      static_cast<int>(cart.mean_row), cart.max_row + 1);
    const double cart_px = (body.max_col - body.min_col + 1) * to_pole_plane;
    const double measured = pole_px / cart_px * g.cart_width;
    std::printf("2l = %.2f m: measured %.3f m (pole %.1f px, cart %.1f px)\n", length, measured,
                pole_px, cart_px);
    EXPECT_NEAR(measured, length, 0.04 * length);
  }
}

TEST(RenderScene, FollowCameraKeepsTheCartCentred) {
  for (const double x : {0.0, 3.7, -250.0, 1000.0}) {
    StateSpec state;
    state.x = x;
    state.x_dot = x > 100.0 ? 150.0 : 0.0;  // also with the ground blurred by speed
    const Image image = render_one(test::one_run_setup(kWidth, kHeight, 0.5), state);
    const Blob cart = test::find_blob(image, test::is_cart_pixel);
    ASSERT_GT(cart.count, 100U) << "x = " << x;
    EXPECT_NEAR(cart.mean_col, 0.5 * kWidth, 1.0) << "x = " << x;
  }
}

TEST(RenderScene, FixedCameraShowsTheCartOffsetByX) {
  const double camera_x = 2.0;
  const SceneGeometry g = make_scene_geometry(0.5);
  const CameraFraming f = frame_camera(g, 0.5, static_cast<double>(kWidth) / kHeight);
  // Pixels per metre at the cart's front face.
  const double depth = f.distance + g.pole_plane_z - 0.5 * g.cart_depth;
  const double px_per_m = 0.5 * kHeight / (f.half_height * depth / f.distance);
  for (const double dx : {-0.6, -0.25, 0.3, 0.7}) {
    StateSpec state;
    state.x = camera_x + dx;
    const Image image =
        render_one(test::one_run_setup(kWidth, kHeight, 0.5, CameraMode::kFixed, camera_x), state);
    const Blob cart = test::find_blob(image, test::is_cart_pixel);
    ASSERT_GT(cart.count, 100U);
    const double offset = cart.mean_col - 0.5 * kWidth;
    std::printf("x - camera_x = %+.2f m: cart at %+.1f px (expected %+.1f)\n", dx, offset,
                dx * px_per_m);
    EXPECT_GT(offset * dx, 0.0) << "+x is to the right";
    EXPECT_NEAR(offset, dx * px_per_m, 0.03 * std::fabs(dx * px_per_m) + 2.0);
  }
}

TEST(RenderScene, OverlayKeepsTheSolidPoleAndTilesSplitTheRuns) {
  SceneSetup setup = test::one_run_setup(kWidth, kHeight, 0.5);
  RunStyle second = setup.runs[0];
  second.title = "AFOTVSMC";
  second.colour = run_colour(1);
  setup.runs.push_back(second);
  StateSpec a, b;
  a.theta = 20.0 * kDeg;
  b.theta = -40.0 * kDeg;
  b.x = 0.1;
  FrameState frame;
  frame.t = 0.5;
  frame.poses = {test::pose_of(a), test::pose_of(b)};

  {  // overlay: the solid (orange) pole is run 0; run 1 is a teal ghost
    const auto renderer = make_osmesa_renderer(setup);
    const Image image = renderer->render(frame);
    const Blob pole = test::find_blob(image, test::is_pole_pixel, 0, kWidth, kHeight / 4, kHeight);
    EXPECT_NEAR(test::pole_angle(pole, 0.5 * kWidth) / kDeg, 20.0, 2.0);
  }
  {  // tiles: left tile run 0, right tile run 1, each pivot at its tile's centre
    setup.layout = Layout::kTiles;
    const auto renderer = make_osmesa_renderer(setup);
    const Image image = renderer->render(frame);
    const int half = kWidth / 2;
    const Blob left = test::find_blob(image, test::is_pole_pixel, 0, half);
    const Blob right = test::find_blob(image, test::is_pole_pixel, half, kWidth);
    EXPECT_NEAR(test::pole_angle(left, 0.5 * half) / kDeg, 20.0, 2.0);
    EXPECT_NEAR(test::pole_angle(right, half + 0.5 * half) / kDeg, -40.0, 2.0);
  }
}

TEST(RenderScene, SameStateGivesTheSameBytes) {
  StateSpec state;
  state.x = 3.0;
  state.x_dot = 2.0;
  state.theta = 0.3;
  state.theta_ref = 0.25;
  const SceneSetup setup = test::one_run_setup(320, 240, 0.5);
  const Image first = render_one(setup, state);
  const Image second = render_one(setup, state);
  EXPECT_EQ(first.rgb, second.rgb);
  EXPECT_EQ(encode_png(first), encode_png(second));
}

TEST(RenderScene, RenderersLiveSideBySide) {
  // Destroying one renderer must not delete GL objects of another one whose
  // context happens to be current.
  StateSpec state;
  state.theta = -0.4;
  const SceneSetup setup = test::one_run_setup(200, 150, 0.5);
  const Image expected = render_one(setup, state);
  FrameState frame;
  frame.t = 1.25;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {test::pose_of(state)};
  auto first = make_osmesa_renderer(setup);
  auto second = make_osmesa_renderer(setup);
  EXPECT_EQ(first->render(frame).rgb, expected.rgb);
  first.reset();
  EXPECT_EQ(second->render(frame).rgb, expected.rgb);
}

// A full-size two-run overlay frame with titles, as the render command draws
// it: the solid pole and the cart are drawn, the titles put text pixels on the
// frame, and the frame encodes to a PNG (written into a temporary folder
// that is removed again).
TEST(RenderScene, SampleFrameHasThePoleAndTheTitleText) {
  SceneSetup setup = test::one_run_setup(1280, 720, 0.5);
  setup.runs[0].x_min = 0.0;
  setup.runs[0].x_max = 1012.0;
  RunStyle second = setup.runs[0];
  second.title = "AFOTVSMC";
  second.subtitle = "bullet";
  second.colour = run_colour(1);
  setup.runs[0].subtitle = "bullet";
  setup.runs.push_back(second);
  StateSpec a, b;
  a.x = 41.3;
  a.x_dot = 21.0;
  a.theta = 0.62;
  a.theta_ref = 0.58;
  a.u = -12.4;
  b = a;
  b.x = 41.15;
  b.theta = 0.80;
  FrameState frame;
  frame.t = 2.35;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {test::pose_of(a), test::pose_of(b)};
  const Image image = make_osmesa_renderer(setup)->render(frame);

  const Blob pole = test::find_blob(image, test::is_pole_pixel, 0, 1280, 720 / 4, 720);
  ASSERT_GT(pole.count, 100u);
  EXPECT_GT(test::find_blob(image, test::is_cart_pixel).count, 100u);

  SceneSetup untitled = setup;
  for (RunStyle& r : untitled.runs) r.title = r.subtitle = "";
  const Blob text = test::changed_pixels(image, make_osmesa_renderer(untitled)->render(frame));
  std::printf("title text: %zu pixels in columns %d..%d, rows %d..%d\n", text.count, text.min_col, text.max_col,
              text.min_row, text.max_row);
  EXPECT_GT(text.count, 50u);

  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cartpole_render_sample_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string png = encode_png(image);
  write_file_atomically((dir / "frame.png").string(), png);
  EXPECT_EQ(png.substr(0, 4), "\x89PNG");
  EXPECT_EQ(std::filesystem::file_size(dir / "frame.png"), png.size());
  std::filesystem::remove_all(dir);
  EXPECT_FALSE(std::filesystem::exists(dir));
}

}  // namespace
}  // namespace cartpole
