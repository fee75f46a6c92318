// rgb_to_yuv420 against reference values and against ffmpeg's own rgb24 ->
// yuv420p conversion (swscale), which it replaces in the video pipe.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cartpole/render/renderer.h"
#include "cartpole/render/subprocess.h"
#include "test_render_support.h"
#include "yuv420.h"

namespace cartpole {
namespace {

Image solid(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  Image image{width, height, {}};
  for (int i = 0; i < width * height; ++i) image.rgb.insert(image.rgb.end(), {r, g, b});
  return image;
}

std::vector<std::uint8_t> convert(const Image& image) {
  std::vector<std::uint8_t> out(yuv420_size(image.width, image.height));
  rgb_to_yuv420(image, out.data());
  return out;
}

TEST(RenderYuv, Bt601LimitedRangeOfPrimaries) {
  struct Case {
    std::uint8_t r, g, b;
    int y, u, v;  // BT.601 limited range
  };
  const Case cases[] = {{0, 0, 0, 16, 128, 128},     {255, 255, 255, 235, 128, 128},
                        {128, 128, 128, 126, 128, 128}, {255, 0, 0, 81, 90, 240},
                        {0, 255, 0, 145, 54, 34},      {0, 0, 255, 41, 240, 110}};
  for (const Case& c : cases) {
    const std::vector<std::uint8_t> yuv = convert(solid(4, 2, c.r, c.g, c.b));
    EXPECT_NEAR(yuv[0], c.y, 1) << int(c.r) << "," << int(c.g) << "," << int(c.b);
    EXPECT_NEAR(yuv[8], c.u, 1);
    EXPECT_NEAR(yuv[10], c.v, 1);
  }
}

TEST(RenderYuv, MatchesFfmpegOnARenderedFrame) {
  test::TempDir tmp;
  test::StateSpec state;
  state.theta = 0.4;
  state.theta_ref = -0.2;
  state.x_dot = 1.0;
  FrameState frame;
  frame.t = 1.0;
  frame.frame_step = 1.0 / 60.0;
  frame.poses = {test::pose_of(state)};
  const Image image = make_osmesa_renderer(test::one_run_setup(320, 240, 0.5))->render(frame);
  const std::string rgb_path = tmp.path() + "/frame.rgb";
  const std::string yuv_path = tmp.path() + "/frame.yuv";
  std::ofstream(rgb_path, std::ios::binary)
      .write(reinterpret_cast<const char*>(image.rgb.data()), static_cast<std::streamsize>(image.rgb.size()));
  const std::vector<std::string> argv = {"ffmpeg", "-v", "error", "-f", "rawvideo", "-pixel_format",
                                         "rgb24", "-video_size", "320x240", "-i", rgb_path,
                                         "-pix_fmt", "yuv420p", "-f", "rawvideo", "-y", yuv_path};
  int exit_code = -1;
  try {
    exit_code = Subprocess(argv, SpawnOptions{}).wait();
  } catch (const SpawnError&) {
    GTEST_SKIP() << "ffmpeg not installed";
  }
  ASSERT_EQ(exit_code, 0) << "ffmpeg could not convert the frame";
  std::ifstream in(yuv_path, std::ios::binary);
  const std::vector<std::uint8_t> expected{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::vector<std::uint8_t> ours = convert(image);
  ASSERT_EQ(expected.size(), ours.size());
  const std::size_t luma = 320 * 240;
  double luma_sum = 0.0, chroma_sum = 0.0;
  int luma_max = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const int d = std::abs(int(ours[i]) - int(expected[i]));
    if (i < luma) {
      luma_sum += d;
      luma_max = std::max(luma_max, d);
    } else {
      chroma_sum += d;
    }
  }
  const double luma_mean = luma_sum / luma;
  const double chroma_mean = chroma_sum / static_cast<double>(ours.size() - luma);
  std::printf("vs ffmpeg: luma mean %.3f max %d, chroma mean %.3f\n", luma_mean, luma_max, chroma_mean);
  // Same matrix: luma within rounding; chroma differs only by the filter
  // (a 2x2 box here, swscale's bicubic) at edges.
  EXPECT_LE(luma_max, 2);
  EXPECT_LE(luma_mean, 0.5);
  EXPECT_LE(chroma_mean, 1.0);
}

}  // namespace
}  // namespace cartpole
