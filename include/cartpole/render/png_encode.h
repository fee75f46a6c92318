#pragma once
// encode_png: PNG file bytes of an RGB image (libpng, zlib). A pure function
// of the pixels, so a frame's bytes never depend on threads or timing.
//
// One fixed row filter and a low zlib level: measured on rendered frames
// (bench_render EncodePng*), stb_image_write's defaults (level 8, a filter
// chosen per row by trying all five) cost ~20 ms at 640x480; stb with a
// zlib-backed compressor and a forced filter ~5.5 ms; libpng with the same
// settings ~2.4 ms, for the same bytes within 0.2%. "None" is the best
// filter here (flat sky and panels, a tiled ground): smallest and fastest.

#include <string>

#include "cartpole/render/image.h"

namespace cartpole {

// zlib level and PNG row filter (0 none, 1 sub, 2 up, 3 average, 4 Paeth)
// encode_png uses; the benchmark gives ffmpeg's PNG encoder the same ones.
inline constexpr int kPngZlibLevel = 3;
inline constexpr int kPngFilter = 0;

// Throws std::runtime_error if libpng fails.
[[nodiscard]] std::string encode_png(const Image& image);

}  // namespace cartpole
