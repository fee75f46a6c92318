// The claim OsmesaRenderer's speed rests on: multisampling changes a frame
// only inside the rectangles that ScenePainter's edge boxes project to.
// Each scene is drawn twice, into the whole multisampled FBO (resolved) and
// single-sampled; every pixel that differs by more than the ground's band
// step must lie in one of the rectangles. Then the renderer's own frames,
// which put the two together: multisampling may change a pixel only next
// to an edge of the single-sampled frame, so no seam of a rectangle shows.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <vector>

#include "cartpole/render/camera.h"
#include "cartpole/render/image.h"
#include "cartpole/render/offscreen_target.h"
#include "cartpole/render/osmesa_context.h"
#include "cartpole/render/pixel_rect.h"
#include "cartpole/render/renderer.h"
#include "gl_headers.h"
#include "gl_shapes.h"
#include "palette.h"
#include "scene_painter.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

constexpr int kWidth = 480;
constexpr int kHeight = 270;
constexpr double kPole = 0.5;  // [m]
// The dark ground bands are 7% darker; a pixel on their boundary moves by
// at most that much of the ground's brightness with multisampling.
constexpr int kBandStep = 16;  // [levels]

struct Case {
  const char* name;
  RunPose pose;
  bool ghost = false;  // a second cart-pole drawn as a ghost 0.3 m to the right
};

struct Frame {
  Image image;
  std::vector<PixelRect> rects;
};

Frame draw(OffscreenTarget& target, ScenePainter& scene, const SceneGeometry& geometry,
           const Case& c, bool multisampled) {
  if (multisampled) {
    target.bind_multisampled();
  } else {
    target.bind();
  }
  glClearColor(palette::kHorizon.r, palette::kHorizon.g, palette::kHorizon.b, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
  View view;
  view.aspect = static_cast<double>(kWidth) / kHeight;
  view.framing = frame_camera(geometry, kPole, view.aspect);
  view.camera_x = c.pose.x;
  view.frame_step = 1.0 / 60.0;
  view.ground_blur = 0.5 * std::fabs(c.pose.x_dot) * view.frame_step;
  scene.begin(view);
  std::array<double, 16> projection{}, modelview{};
  glGetDoublev(GL_PROJECTION_MATRIX, projection.data());
  glGetDoublev(GL_MODELVIEW_MATRIX, modelview.data());
  scene.cart_pole(view, c.pose, kPole, Appearance{});
  if (c.ghost) {
    RunPose other = c.pose;
    other.x += 0.3;
    other.theta = -c.pose.theta;
    Appearance ghost;
    ghost.ghost = true;
    ghost.colour = Rgb{0.2F, 0.6F, 0.9F};
    scene.cart_pole(view, other, kPole, ghost);
  }
  scene.reference_pole(view, c.pose.x, c.pose.theta_ref, kPole);
  Frame frame;
  const PixelRect viewport{0, 0, kWidth, kHeight};
  for (const Box3& box : scene.edge_boxes()) frame.rects.push_back(project_box(box, projection, modelview, viewport, 1));
  if (multisampled) target.resolve(viewport);
  target.read_rgb(frame.image);
  return frame;
}

class EdgeRects : public ::testing::TestWithParam<Case> {};

TEST_P(EdgeRects, MultisamplingChangesNothingOutsideThem) {
  OsmesaContext context(kWidth, kHeight);
  OffscreenTarget target(kWidth, kHeight, 4);
  if (target.samples() == 0) GTEST_SKIP() << "no MSAA here";
  const SceneGeometry geometry = make_scene_geometry(kPole);
  ShapeLibrary shapes;
  ScenePainter scene(geometry, shapes);
  const Case& c = GetParam();
  const Frame single = draw(target, scene, geometry, c, false);
  const Frame multi = draw(target, scene, geometry, c, true);
  ASSERT_EQ(single.rects, multi.rects);

  int inside = 0, outside = 0, worst_outside = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const unsigned char* a = single.image.pixel(col, row);
      const unsigned char* b = multi.image.pixel(col, row);
      int d = 0;
      for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a[k] - b[k]));
      if (d <= kBandStep) continue;
      const int gl_y = kHeight - 1 - row;  // rectangles count rows from the bottom
      const bool in_rect = std::any_of(single.rects.begin(), single.rects.end(), [&](const PixelRect& r) {
        return col >= r.x && col < r.x + r.width && gl_y >= r.y && gl_y < r.y + r.height;
      });
      if (in_rect) {
        ++inside;
      } else {
        ++outside;
        worst_outside = std::max(worst_outside, d);
      }
    }
  }
  std::printf("%s: %d pixels changed by MSAA inside the edge rectangles, %d outside (worst %d)\n",
              c.name, inside, outside, worst_outside);
  EXPECT_GT(inside, 100) << "multisampling should smooth the cart-pole's and rail's edges";
  EXPECT_EQ(outside, 0) << "an edge outside every rectangle would stay aliased";
}

RunPose pose(double x, double x_dot, double theta, double theta_ref) {
  RunPose p;
  p.x = x;
  p.x_dot = x_dot;
  p.theta = theta;
  p.theta_ref = theta_ref;
  return p;
}

INSTANTIATE_TEST_SUITE_P(
    Poses, EdgeRects,
    ::testing::Values(Case{"upright", pose(0.0, 0.0, 0.0, 0.1)},
                      Case{"leaning_fast", pose(37.3, 120.0, 1.2, 0.3)},
                      Case{"hanging", pose(-3.1, -2.0, std::numbers::pi - 0.2, std::nan(""))},
                      Case{"ghost", pose(1.0, 0.5, 0.4, -0.2), true}),
    [](const ::testing::TestParamInfo<Case>& info) { return info.param.name; });

// The posts and the rail's ticks are counted from the camera, so how many
// are drawn is set by the frame alone: a camera past 2^53 m (where a double
// stepped by 1 stands still) or 1e300 m away draws the posts a camera at
// the origin draws, give or take one (3 edge boxes), and a ground smeared by
// any speed, even an infinite one, a bounded number more.
TEST(ScenePosts, HowManyAreDrawnIsSetByTheFrameNotByThePosition) {
  OsmesaContext context(kWidth, kHeight);
  OffscreenTarget target(kWidth, kHeight, 0);
  const SceneGeometry geometry = make_scene_geometry(kPole);
  ShapeLibrary shapes;
  ScenePainter scene(geometry, shapes);
  const auto edge_boxes = [&](double camera_x, double ground_blur) {
    target.bind();
    View view;
    view.aspect = static_cast<double>(kWidth) / kHeight;
    view.framing = frame_camera(geometry, kPole, view.aspect);
    view.camera_x = camera_x;
    view.frame_step = 1.0 / 60.0;
    view.ground_blur = ground_blur;
    scene.begin(view);
    scene.posts(view);
    scene.rail(view);
    return static_cast<double>(scene.edge_boxes().size());
  };
  const double at_origin = edge_boxes(0.0, 0.0);
  EXPECT_GE(at_origin, 1.0 + 3.0 * 5.0);  // the rail and at least five posts
  for (const double x : {0x1p53 + 2.0, 0x1p55, 1e16, 1e300, -1e300, 3.7e9}) {
    EXPECT_NEAR(edge_boxes(x, 0.0), at_origin, 3.0) << x;
  }
  for (const double blur : {10.0, 1e6, 1e300, std::numeric_limits<double>::infinity()}) {
    EXPECT_LE(edge_boxes(0.0, blur), 3.0 * at_origin) << blur;
  }
}

// Largest channel difference between the pixels at (c0, r0) and (c1, r1).
int difference(const Image& a, int c0, int r0, const Image& b, int c1, int r1) {
  int d = 0;
  for (int k = 0; k < 3; ++k) d = std::max(d, std::abs(a.pixel(c0, r0)[k] - b.pixel(c1, r1)[k]));
  return d;
}

// One run (ghosts tint their inside differently with and without MSAA:
// the EdgeRects case "ghost" covers them), the cart fast enough to smear
// the posts, the pole leaning over the rail, the panels and the travel
// bar: frames with 4x MSAA against the same frames without.
TEST(RenderedFrames, MultisamplingChangesOnlyPixelsNextToAnEdge) {
  SceneSetup setup = test::one_run_setup(kWidth, kHeight, kPole);
  setup.runs[0].x_min = -80.0;
  setup.runs[0].x_max = 0.0;
  SceneSetup single = setup;
  single.msaa_samples = 0;
  setup.msaa_samples = 4;
  const auto multi_renderer = make_osmesa_renderer(setup);
  const auto single_renderer = make_osmesa_renderer(single);
  for (const double t : {0.5, 2.0, 3.25}) {
    FrameState frame;
    frame.t = t;
    frame.frame_step = 1.0 / 60.0;
    RunPose p;
    p.x = -20.0 * t;
    p.x_dot = -40.0 * t;
    p.theta = 1.1 + 0.3 * t;
    p.theta_ref = std::nan("");
    p.u = -20.0;
    frame.poses = {p};
    const Image a = single_renderer->render(frame);
    const Image& b = multi_renderer->render(frame);
    int changed = 0, seams = 0;
    for (int row = 1; row + 1 < kHeight; ++row) {
      for (int col = 1; col + 1 < kWidth; ++col) {
        if (difference(a, col, row, b, col, row) <= kBandStep) continue;
        ++changed;
        int contrast = 0;  // of the single-sampled frame around the pixel
        for (int dr = -1; dr <= 1; ++dr) {
          for (int dc = -1; dc <= 1; ++dc) contrast = std::max(contrast, difference(a, col, row, a, col + dc, row + dr));
        }
        if (contrast <= kBandStep) {
          if (seams < 5) std::printf("t %.2f: pixel (%d, %d) changed on a flat patch: %d %d %d -> %d %d %d\n", t, col, row, a.pixel(col, row)[0], a.pixel(col, row)[1], a.pixel(col, row)[2], b.pixel(col, row)[0], b.pixel(col, row)[1], b.pixel(col, row)[2]);
          ++seams;
        }
      }
    }
    std::printf("t %.2f: %d pixels changed by MSAA, %d of them away from any edge\n", t, changed, seams);
    EXPECT_GT(changed, 100);
    EXPECT_EQ(seams, 0);
  }
}

}  // namespace
}  // namespace cartpole
