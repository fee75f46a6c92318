#include "yuv420.h"

#include <cstddef>

namespace cartpole {

namespace {

// BT.601 limited range in 16.16 fixed point: rows of the matrix scaled by
// 219/255 (Y) and 224/255 (U, V); the chroma rows sum to exactly 0, so grey
// maps to 128.
constexpr int kYr = 16829, kYg = 33039, kYb = 6416;
constexpr int kUr = -9714, kUg = -19070, kUb = 28784;
constexpr int kVr = 28784, kVg = -24103, kVb = -4681;

std::uint8_t luma(const std::uint8_t* p) {
  return static_cast<std::uint8_t>((kYr * p[0] + kYg * p[1] + kYb * p[2] + (16 << 16) + (1 << 15)) >> 16);
}

// r, g, b: sums over a 2x2 block (4 x 0..255).
std::uint8_t chroma(int cr, int cg, int cb, int r, int g, int b) {
  return static_cast<std::uint8_t>((cr * r + cg * g + cb * b + (128 << 18) + (1 << 17)) >> 18);
}

}  // namespace

std::size_t yuv420_size(int width, int height) {
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  return pixels + pixels / 2;
}

void rgb_to_yuv420(const Image& image, std::uint8_t* out) {
  const auto w = static_cast<std::size_t>(image.width);
  const auto h = static_cast<std::size_t>(image.height);
  std::uint8_t* y_plane = out;
  std::uint8_t* u_plane = out + w * h;
  std::uint8_t* v_plane = u_plane + (w / 2) * (h / 2);
  for (std::size_t row = 0; row < h; row += 2) {
    const std::uint8_t* top = image.rgb.data() + row * w * 3;
    const std::uint8_t* bottom = top + w * 3;
    std::uint8_t* y0 = y_plane + row * w;
    std::uint8_t* y1 = y0 + w;
    std::uint8_t* u = u_plane + (row / 2) * (w / 2);
    std::uint8_t* v = v_plane + (row / 2) * (w / 2);
    for (std::size_t col = 0; col < w; col += 2) {
      const std::uint8_t* a = top + col * 3;
      const std::uint8_t* b = bottom + col * 3;
      y0[col] = luma(a);
      y0[col + 1] = luma(a + 3);
      y1[col] = luma(b);
      y1[col + 1] = luma(b + 3);
      const int r = a[0] + a[3] + b[0] + b[3];
      const int g = a[1] + a[4] + b[1] + b[4];
      const int bl = a[2] + a[5] + b[2] + b[5];
      u[col / 2] = chroma(kUr, kUg, kUb, r, g, bl);
      v[col / 2] = chroma(kVr, kVg, kVb, r, g, bl);
    }
  }
}

}  // namespace cartpole
