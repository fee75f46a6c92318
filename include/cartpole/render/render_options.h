#pragma once
// RenderOptions: everything `cartpole render` can be told, with a default per
// field. validate_render_options() checks them once and throws InputError
// with one line naming the option, the value and the allowed range.

#include <atomic>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

namespace cartpole {

enum class Layout {
  kOverlay,  // all runs in one scene: the first solid, the others as coloured ghosts
  kTiles,    // one tile per run, each with its own camera and label
};

enum class CameraMode {
  kFollow,  // the camera travels with the (first) cart, which stays centred
  kFixed,   // the camera stays at fixed_camera_x; the cart moves across
};

struct RenderOptions {
  int width = 1280;   // output width [px], 16..8192 (even for video)
  int height = 720;   // output height [px], 16..8192 (even for video)
  double fps = 60.0;  // frames per second of output (video) time [1/s], (0, 1000]
  std::optional<double> t0;  // window start, trajectory time [s]; default: first sample
  std::optional<double> t1;  // window end, trajectory time [s]; default: last sample
  double speed = 1.0;  // trajectory seconds per video second (0.25 = 4x slow motion), (0, 1000]
  Layout layout = Layout::kOverlay;
  CameraMode camera = CameraMode::kFollow;
  double fixed_camera_x = 0.0;  // camera position along the rail for kFixed [m]
  bool write_frames = false;    // frames/frame_000001.png ...
  bool write_video = true;      // video.mp4 (H.264, yuv420p)
  int msaa_samples = 4;         // multisampling, 0 (off) .. 16; clamped to what GL offers
  int png_threads = 0;          // PNG encoder threads, 0 = one per hardware thread, max 64
  int video_crf = 18;           // x264 constant rate factor, 0 (lossless) .. 51
  std::string ffmpeg_program = "ffmpeg";  // looked up on PATH (base/program_path.h)
  const std::atomic<bool>* stop = nullptr;  // set: stop after the current frame (stop_signal.h)
  // The video's corner line of non-default options (SceneSetup::options_note).
  std::string options_note;
  // Called after each frame with (frames done, frames in all); may be empty.
  std::function<void(std::size_t, std::size_t)> on_frame;
};

// Largest accepted --width/--height [px].
inline constexpr int kMaxImageSide = 8192;
// Most frames one render may produce (guards against a tiny --speed).
inline constexpr double kMaxFrames = 1.0e6;

// Memory budget of one frame's buffers: width x height x (19 + 8 x msaa)
// bytes (RGBA colour and depth, multisample colour and depth, the RGB
// image, the backdrop's RGBA image and texture) at most 1 GiB; the PNG
// queue adds at most two RGB frames per encoder thread. E.g. 4096x4096
// with 4x MSAA (816 MiB) is allowed, 8192x8192 with 4x MSAA (3264 MiB) is
// not.
inline constexpr std::size_t kFrameMemoryBudget = std::size_t{1} << 30;
[[nodiscard]] double frame_buffer_bytes(const RenderOptions& options);

// Throws InputError naming the first bad option.
void validate_render_options(const RenderOptions& options);

// "overlay" | "tiles" and "follow" | "fixed"; InputError naming `option`
// (e.g. "--layout") and the allowed words otherwise.
[[nodiscard]] Layout parse_layout(const std::string& word, const std::string& option);
[[nodiscard]] CameraMode parse_camera(const std::string& word, const std::string& option);

}  // namespace cartpole
