#pragma once
// RGB to planar YUV 4:2:0 (yuv420p: the Y plane, then U, then V), BT.601
// matrix, limited range (Y 16..235, U and V 16..240): the conversion ffmpeg's
// swscale applies by default to rgb24 input, done on our side so that
// ffmpeg's single main thread only hands frames to libx264. Chroma is the
// average of each 2x2 block. Width and height must be even.

#include <cstdint>

#include "cartpole/render/image.h"

namespace cartpole {

// Bytes of a yuv420p frame of an image of this size.
[[nodiscard]] std::size_t yuv420_size(int width, int height);

// Writes yuv420_size(image.width, image.height) bytes to `out`.
void rgb_to_yuv420(const Image& image, std::uint8_t* out);

}  // namespace cartpole
