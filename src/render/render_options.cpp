#include <algorithm>
#include "cartpole/render/render_options.h"

#include <cmath>
#include <string>

#include "cartpole/base/number_format.h"
#include "cartpole/base/errors.h"
#include "cartpole/render/scene.h"

namespace cartpole {

namespace {

void check_side(const char* option, int value) {
  if (value < 16 || value > kMaxImageSide) {
    throw InputError(std::string(option) + " must be an integer in [16, " +
                     std::to_string(kMaxImageSide) + "] px, got " + std::to_string(value));
  }
}

void check_positive(const char* option, double value, double max, const char* unit) {
  if (!(value > 0.0) || !(value <= max)) {
    throw InputError(std::string(option) + " must be in (0, " + format_number(max) + "]" + unit +
                     ", got " + format_number(value));
  }
}

}  // namespace

double frame_buffer_bytes(const RenderOptions& options) {
  const double pixels = static_cast<double>(options.width) * static_cast<double>(options.height);
  return pixels * (19.0 + 8.0 * std::max(0, options.msaa_samples));
}

void validate_render_options(const RenderOptions& options) {
  check_side("--width", options.width);
  check_side("--height", options.height);
  const double frame_bytes = frame_buffer_bytes(options);
  if (frame_bytes > static_cast<double>(kFrameMemoryBudget)) {
    throw InputError("--width/--height " + std::to_string(options.width) + "x" + std::to_string(options.height) +
                     " with " + std::to_string(options.msaa_samples) + "x multisampling needs " +
                     std::to_string(static_cast<long long>(frame_bytes / (1 << 20))) +
                     " MiB of frame buffers; at most " + std::to_string(kFrameMemoryBudget >> 20) + " MiB are allowed");
  }
  check_positive("--fps", options.fps, 1000.0, " frames/s");
  check_positive("--speed", options.speed, 1000.0, " (trajectory seconds per video second)");
  for (const auto& [name, value] : {std::pair{"--t0", options.t0}, std::pair{"--t1", options.t1}}) {
    if (value && !std::isfinite(*value)) {
      throw InputError(std::string(name) + " must be a finite time in s, got " +
                       format_number(*value));
    }
  }
  if (options.t0 && options.t1 && !(*options.t0 < *options.t1)) {
    throw InputError("--t0/--t1: the window [" + format_number(*options.t0) + ", " +
                     format_number(*options.t1) + "] s is empty; need t0 < t1");
  }
  if (!(std::fabs(options.fixed_camera_x) <= kMaxDrawableX)) {
    throw InputError("--camera-x must be a position that can be drawn, |x| <= " + format_number(kMaxDrawableX) +
                     " m, got " + format_number(options.fixed_camera_x));
  }
  if (options.write_video && (options.width % 2 != 0 || options.height % 2 != 0)) {
    throw InputError("--video needs an even --width and --height (H.264 yuv420p), got " +
                     std::to_string(options.width) + "x" + std::to_string(options.height));
  }
  if (options.msaa_samples < 0 || options.msaa_samples > 16) {
    throw InputError("msaa samples must be in [0, 16], got " +
                     std::to_string(options.msaa_samples));
  }
  if (options.png_threads < 0 || options.png_threads > 64) {
    throw InputError("png threads must be in [0, 64] (0 = one per core), got " +
                     std::to_string(options.png_threads));
  }
  if (options.video_crf < 0 || options.video_crf > 51) {
    throw InputError("--crf must be an integer in [0, 51], got " +
                     std::to_string(options.video_crf));
  }
  if (options.ffmpeg_program.empty()) {
    throw InputError("--ffmpeg must name a program, got an empty string");
  }
}

Layout parse_layout(const std::string& word, const std::string& option) {
  if (word == "overlay") return Layout::kOverlay;
  if (word == "tiles") return Layout::kTiles;
  throw InputError(option + " must be overlay or tiles, got '" + word + "'");
}

CameraMode parse_camera(const std::string& word, const std::string& option) {
  if (word == "follow") return CameraMode::kFollow;
  if (word == "fixed") return CameraMode::kFixed;
  throw InputError(option + " must be follow or fixed, got '" + word + "'");
}

}  // namespace cartpole
