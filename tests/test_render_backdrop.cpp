// Backdrop (src/render/backdrop.h): the sky and the ground computed on the
// CPU, checked against values worked out by hand from the camera, the fog
// and the tile pattern. No GL: the golden frame (test_render_golden.cpp)
// holds the whole picture.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "backdrop.h"
#include "palette.h"

namespace cartpole {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr double kEyeHeight = 0.9;
constexpr double kDistance = 4.0;
const double kTanHalfFov = std::tan(15.0 * std::numbers::pi / 180.0);

CameraFraming framing() {
  CameraFraming f;
  f.fov_y = 30.0 * std::numbers::pi / 180.0;
  f.distance = kDistance;
  f.half_height = kDistance * kTanHalfFov;
  f.eye_height = kEyeHeight;
  return f;
}

std::vector<std::uint8_t> paint(double camera_x, double blur) {
  const Backdrop backdrop(SceneGeometry{}, framing(), kWidth, kHeight, 0);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kHeight * 4);
  backdrop.paint(camera_x, blur, rgba.data(), kWidth * 4);
  return rgba;
}

const std::uint8_t* pixel(const std::vector<std::uint8_t>& rgba, int column, int row) {
  return &rgba[(static_cast<std::size_t>(row) * kWidth + column) * 4];
}

// Eye depth of the ground seen at the centre of `row` (bottom row 0).
double row_depth(int row) {
  const double ndc_y = (2.0 * (row + 0.5)) / kHeight - 1.0;
  return kEyeHeight / (-ndc_y * kTanHalfFov);
}

double fog_weight(double depth) {
  return std::clamp((kDistance + kFogEnd - depth) / (kFogEnd - kFogStart), 0.0, 1.0);
}

// The tile pattern's mean colour, counted by hand: of 512 x 512 texels,
// 7 columns and 7 rows are the tile edge (512^2 - 505^2 = 7119 texels); of
// the remaining 505 x 505, 9 columns and 9 rows are minor lines (505^2 -
// 496^2 = 9009); 496^2 = 246016 are the base colour. Each in 8 bits.
double hand_mean(float base, float minor, float major) {
  const auto level = [](float c) { return std::lround(c * 255.0F); };
  return (246016.0 * level(base) + 9009.0 * level(minor) + 7119.0 * level(major)) / (262144.0 * 255.0);
}

TEST(Backdrop, GroundMeanIsThePatternsMeanColour) {
  const Backdrop backdrop(SceneGeometry{}, framing(), kWidth, kHeight, 0);
  const Rgb& b = palette::kGround;
  const Rgb& n = palette::kGroundMinor;
  const Rgb& j = palette::kGroundMajor;
  EXPECT_NEAR(backdrop.ground_mean()[0], hand_mean(b.r, n.r, j.r), 1e-6);
  EXPECT_NEAR(backdrop.ground_mean()[1], hand_mean(b.g, n.g, j.g), 1e-6);
  EXPECT_NEAR(backdrop.ground_mean()[2], hand_mean(b.b, n.b, j.b), 1e-6);
}

TEST(Backdrop, SkyRunsFromTheHorizonAtMidHeightToTheSkyColourAtTheTop) {
  const std::vector<std::uint8_t> rgba = paint(0.0, 0.0);
  const Rgb& h = palette::kHorizon;
  const Rgb& t = palette::kSkyTop;
  for (const int row : {24, 35, 47}) {
    const double s = ((row + 0.5) / kHeight - 0.5) / 0.5;
    const double expected[3] = {255.0 * (h.r + s * (t.r - h.r)), 255.0 * (h.g + s * (t.g - h.g)),
                                255.0 * (h.b + s * (t.b - h.b))};
    for (const int column : {0, 31, 63}) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_EQ(pixel(rgba, column, row)[k], std::lround(expected[k])) << "row " << row << " channel " << k;
      }
      EXPECT_EQ(pixel(rgba, column, row)[3], 255);
    }
  }
}

// With a blur of a whole band period the pattern and the bands are gone:
// a ground row is its mean colour fogged towards the horizon by its depth.
TEST(Backdrop, FullyBlurredGroundIsTheMeanColourFoggedByDepth) {
  const std::vector<std::uint8_t> rgba = paint(12.34, 20.0);
  const Backdrop backdrop(SceneGeometry{}, framing(), kWidth, kHeight, 0);
  const float* mean = backdrop.ground_mean();
  const float horizon[3] = {palette::kHorizon.r, palette::kHorizon.g, palette::kHorizon.b};
  // Row 10: depth 5.97 m, nearer than the fog start (no fog). Row 22: 53.7 m,
  // fog weight 0.468. Row 23: 161 m, beyond the fog end (the horizon colour).
  EXPECT_NEAR(row_depth(10), 5.9713, 1e-4);
  EXPECT_NEAR(fog_weight(row_depth(22)), 0.4681, 1e-4);
  EXPECT_EQ(fog_weight(row_depth(23)), 0.0);
  for (const int row : {0, 10, 22, 23}) {
    const double fog = fog_weight(row_depth(row));
    for (int column = 0; column < kWidth; ++column) {
      for (int k = 0; k < 3; ++k) {
        const double expected = 255.0 * (fog * mean[k] + (1.0 - fog) * horizon[k]);
        EXPECT_EQ(pixel(rgba, column, row)[k], std::lround(expected))
            << "row " << row << " column " << column << " channel " << k;
      }
    }
  }
}

// A blur of one tile hides the tiles but leaves the 5 m bands at 90% of
// their 7% darkening: each pixel is the mean colour, darkened where the
// world x under its centre lies in an even band.
TEST(Backdrop, EvenBandsAreDarkerByTheirBlurredAlpha) {
  const double camera_x = -5.5;
  const std::vector<std::uint8_t> rgba = paint(camera_x, 1.0);
  const Backdrop backdrop(SceneGeometry{}, framing(), kWidth, kHeight, 0);
  const double band_alpha = 0.07 * (1.0 - 1.0 / 10.0);
  const int row = 4;  // 4.13 m from the eye, no fog
  const double x_per_ndc = kTanHalfFov * (static_cast<double>(kWidth) / kHeight) * row_depth(row);
  int dark_pixels = 0;
  for (int column = 0; column < kWidth; ++column) {
    const double x_world = camera_x + ((2.0 * (column + 0.5)) / kWidth - 1.0) * x_per_ndc;
    const bool dark = static_cast<long long>(std::floor(x_world / 5.0)) % 2 == 0;
    dark_pixels += dark ? 1 : 0;
    const double shade = dark ? 1.0 - band_alpha : 1.0;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(pixel(rgba, column, row)[k], std::lround(255.0 * shade * backdrop.ground_mean()[k]))
          << "column " << column << " x " << x_world << " channel " << k;
    }
  }
  // The row spans x in [-6.98, -4.02] m (1.48 m either side of the camera):
  // band -2, dark, up to -5 m, where x_ndc = 0.5 / 1.48 = 0.339, i.e. the
  // centres of columns 0 to 42.
  EXPECT_EQ(dark_pixels, 43);
}

// The ground repeats every band period (10 m = 10 tiles): a camera 10 m
// further on sees the same picture.
TEST(Backdrop, GroundRepeatsEveryTenMetres) {
  const std::vector<std::uint8_t> here = paint(0.3, 0.0);
  const std::vector<std::uint8_t> there = paint(10.3, 0.0);
  int largest = 0;
  for (std::size_t i = 0; i < here.size(); ++i) largest = std::max(largest, std::abs(here[i] - there[i]));
  EXPECT_LE(largest, 1);
  // And the tiles show: a still camera's rows are not uniform.
  const std::uint8_t* first = pixel(here, 0, 4);
  bool varies = false;
  for (int column = 1; column < kWidth; ++column) varies = varies || pixel(here, column, 4)[0] != first[0];
  EXPECT_TRUE(varies);
}

// An odd height puts a row's centre exactly on the horizon (row 23 of 47):
// the ground row under it pairs with it in a 2x2 quad, at infinite depth.
// Its level of detail is then the coarsest, and the horizon row is the
// horizon colour.
TEST(Backdrop, ARowOnTheHorizonOfAnOddHeightIsTheHorizonColour) {
  constexpr int kOddHeight = 47;
  const Backdrop backdrop(SceneGeometry{}, framing(), kWidth, kOddHeight, 0);
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(kWidth) * kOddHeight * 4);
  backdrop.paint(0.0, 0.0, rgba.data(), kWidth * 4);
  const Rgb& h = palette::kHorizon;
  const std::uint8_t* on_horizon = &rgba[23 * kWidth * 4];
  EXPECT_EQ(on_horizon[0], std::lround(255.0F * h.r));
  EXPECT_EQ(on_horizon[1], std::lround(255.0F * h.g));
  EXPECT_EQ(on_horizon[2], std::lround(255.0F * h.b));
  // Row 22: 78.9 m away, fog weight 0.175: between the mean ground colour and the horizon.
  const std::uint8_t* below = &rgba[22 * kWidth * 4];
  const double mean_red = 255.0 * backdrop.ground_mean()[0];
  EXPECT_GE(below[0], std::lround(mean_red) - 8);
  EXPECT_LE(below[0], std::lround(255.0F * h.r));
}

}  // namespace
}  // namespace cartpole
