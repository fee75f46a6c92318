#pragma once
// Image: an 8-bit RGB picture as it goes to PNG and to ffmpeg. Rows run top
// to bottom (OpenGL and OSMesa hand rows out bottom-up; the renderer flips
// them once at read-back), 3 bytes per pixel, no row padding.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace cartpole {

struct Image {
  int width = 0;                  // [px]
  int height = 0;                 // [px]
  std::vector<std::uint8_t> rgb;  // width * height * 3 bytes, row 0 = top

  // First byte (red) of the pixel in column `col`, row `row` (0 = top).
  [[nodiscard]] const std::uint8_t* pixel(int col, int row) const {
    return rgb.data() + (static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                         static_cast<std::size_t>(col)) * 3;
  }
};

}  // namespace cartpole
