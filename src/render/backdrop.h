#pragma once
// Backdrop: the sky and the ground of one viewport, computed on the CPU into
// an RGBA8 picture (pure arithmetic, no GL). The renderer uploads it and
// copies it under the scene, which is drawn on top with GL.
//
// Why on the CPU: the level camera sees each row of the ground at one depth,
// so a row of ground is the tile pattern along x at one texture row, scaled
// by that depth and shifted by the camera. Drawn by llvmpipe as a
// trilinear-mipmapped texture with fog, the ground cost about half of a
// 1280x720 frame (6.8 of 16.5 ms of CPU, and 1.7 more again inside the
// multisampled rectangles). Here each row's trilinear filtering is worked
// out once per viewport (its depth, mip level and weight, and the filtered
// profile along x), and a frame only looks each pixel up in its row's
// profile: 1.3 ms a 720p frame. tests/test_render_backdrop.cpp checks it
// against values worked out by hand; the golden frame differs from the GL
// ground's by 0.43 levels on average, none by more than 16.
//
// Ground motion: the ground carries a 1 m tile pattern and 5 m bands that
// pass under a following camera. When the camera moves more than a pattern
// period during one exposure (the paper's cart reaches ~150 m/s), a still
// frame of the pattern would alias (it can even seem to move backwards), so
// each pattern fades by its exposure blur, as a box filter over the
// exposure would: contrast * clamp(1 - blur / period, 0, 1).
//
// What a frame shows, per pixel (GL's fixed-function ground, as it was):
//   sky:    horizon colour at mid-height to the sky colour at the top,
//           linear in the row; the horizon colour below it where no ground is;
//   ground: shade * (w * texture + (1 - w) * mean), then linear fog to the
//           horizon colour by eye depth; w = 1 - tile blur (the pattern fades
//           by the distance it moves in one exposure), shade = 1 on light
//           bands and 1 - band alpha on dark ones (5 m bands, even ones dark).
// Trilinear filtering as GL defines it: the level of detail is log2 of the
// larger texel step, across a pixel along u or between the two rows of a
// 2x2 quad along v (|du/dy| = |x_ndc| tan(fov/2) aspect |dv/dy| is smaller
// whenever tan(fov/2) aspect < 1: 0.48 for 16:9 at 30 degrees); bilinear at
// the two nearest levels of a box-filtered mip chain, mixed by its fraction.

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cartpole/render/camera.h"

namespace cartpole {

// Linear fog (the ground's and the scene's) from this far beyond the eye's
// distance to the pole plane to this far, where all is the horizon colour [m].
inline constexpr double kFogStart = 4.0;
inline constexpr double kFogEnd = 90.0;

// Opacity of a pattern of `period` [m] blurred over `blur` [m]: the ground's
// tiles and bands here, the rail's ticks in ScenePainter.
inline double pattern_contrast(double blur, double period) {
  return std::clamp(1.0 - blur / period, 0.0, 1.0);
}

class Backdrop {
 public:
  // A viewport of width x height pixels whose bottom row is row y_origin of
  // the framebuffer (2x2 quads pair framebuffer rows 2k and 2k + 1).
  Backdrop(const SceneGeometry& geometry, const CameraFraming& framing, int width, int height,
           int y_origin);

  // Writes the viewport's pixels, bottom row first as GL stores them, into
  // rgba: row r at rgba + r * row_stride bytes, 4 bytes a pixel (alpha 255).
  // camera_x: the camera's position along the rail [m]; ground_blur: the
  // distance the ground moves during one exposure [m].
  void paint(double camera_x, double ground_blur, std::uint8_t* rgba, std::size_t row_stride) const;

  // Average colour of the tile pattern (linear 0..1).
  [[nodiscard]] const float* ground_mean() const { return mean_; }

 private:
  // One row of ground: where it is and its filtered profile along u.
  struct GroundRow {
    double x_per_ndc = 0.0;     // world x at the right edge of the viewport, relative to the camera [m]
    float fog = 0.0F;           // weight of the ground colour against the horizon colour
    int samples = 0;            // profile samples per tile
    std::size_t offset = 0;     // first sample in profiles_ (3 floats each)
  };

  int width_ = 0;
  int height_ = 0;
  std::vector<GroundRow> rows_;    // one per ground row; sky rows have samples == 0
  std::vector<std::array<std::uint8_t, 4>> sky_;  // RGBA per row (below the horizon: its colour)
  std::vector<float> profiles_;    // per ground row, samples x rgb, 0..255
  float mean_[3] = {0.0F, 0.0F, 0.0F};
};

}  // namespace cartpole
