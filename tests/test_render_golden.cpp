// Golden frame: a fixed reference scene (two runs in the overlay layout, the
// solid one moving fast enough for motion blur, a reference ghost, the info
// panel, the legend and the travel bar) rendered at 320x240 and compared
// with tests/golden/overlay_320x240.png, so that a speed-up cannot quietly
// change the picture.
//
// Budget, per pixel the largest channel difference d (0..255):
//   mean d <= 0.5, and at most 0.5% of pixels with d > 16.
// That absorbs rounding differences between llvmpipe builds (vector width,
// LLVM version) but not the loss of anti-aliasing: the same scene rendered
// without MSAA by the renderer that made the reference has mean d 0.68 and
// 1.7% of pixels over 16.
//
// The reference was made again when the sky and the ground moved from GL
// to the CPU (backdrop.h): against the previous renderer's frame of this
// scene the new one has mean d 0.43 and no pixel over 16 (the ground one or
// two levels darker in places, GL's 8-bit texture combine against the
// CPU's rounding); against the previous reference, made by a renderer that
// multisampled the whole frame, 0.54 (the earlier renderer: 0.40).
//
// CARTPOLE_UPDATE_GOLDEN=1 rewrites the reference instead of comparing.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <stb_image.h>

#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/renderer.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kMeanBudget = 0.5;          // mean largest-channel difference [levels]
constexpr int kLargeDifference = 16;         // [levels]
constexpr double kLargeFractionBudget = 0.005;

const std::string kGoldenPath = std::string(CARTPOLE_GOLDEN_DIR) + "/overlay_320x240.png";

SceneSetup reference_setup() {
  SceneSetup setup = test::one_run_setup(320, 240, 0.5);
  setup.runs[0].x_min = -3.0;
  setup.runs[0].x_max = 6.0;
  RunStyle ghost = setup.runs[0];
  ghost.title = "AFOTVSMC";
  ghost.subtitle = "bullet";
  ghost.colour = run_colour(1);
  setup.runs.push_back(ghost);
  return setup;
}

FrameState reference_frame() {
  test::StateSpec solid;
  solid.x = 1.3;
  solid.x_dot = 1.8;
  solid.theta = 20.0 * kDeg;
  solid.theta_ref = -10.0 * kDeg;
  solid.u = -4.2;
  test::StateSpec ghost = solid;
  ghost.x = 1.45;
  ghost.theta = -35.0 * kDeg;
  FrameState frame;
  frame.t = 2.5;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {test::pose_of(solid), test::pose_of(ghost)};
  return frame;
}

Image load_rgb(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                                static_cast<int>(bytes.size()), &w, &h, &n, 3);
  Image image;
  if (pixels == nullptr) return image;
  image.width = w;
  image.height = h;
  image.rgb.assign(pixels, pixels + static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  stbi_image_free(pixels);
  return image;
}

TEST(RenderGolden, ReferenceSceneMatchesTheCommittedFrame) {
  const auto renderer = make_osmesa_renderer(reference_setup());
  const Image& frame = renderer->render(reference_frame());
  if (const char* update = std::getenv("CARTPOLE_UPDATE_GOLDEN"); update != nullptr && *update == '1') {
    std::ofstream(kGoldenPath, std::ios::binary) << encode_png(frame);
    GTEST_SKIP() << "wrote " << kGoldenPath;
  }
  const Image golden = load_rgb(kGoldenPath);
  ASSERT_EQ(golden.width, frame.width) << "cannot read " << kGoldenPath;
  ASSERT_EQ(golden.height, frame.height);

  double sum = 0.0;
  std::size_t large = 0;
  const std::size_t pixels = frame.rgb.size() / 3;
  for (std::size_t i = 0; i < frame.rgb.size(); i += 3) {
    int d = 0;
    for (std::size_t k = 0; k < 3; ++k) d = std::max(d, std::abs(frame.rgb[i + k] - golden.rgb[i + k]));
    sum += d;
    if (d > kLargeDifference) ++large;
  }
  const double mean = sum / static_cast<double>(pixels);
  const double large_fraction = static_cast<double>(large) / static_cast<double>(pixels);
  std::printf("golden: mean difference %.3f levels, %.3f%% of pixels over %d\n", mean,
              100.0 * large_fraction, kLargeDifference);
  EXPECT_LE(mean, kMeanBudget);
  EXPECT_LE(large_fraction, kLargeFractionBudget);
}

}  // namespace
}  // namespace cartpole
