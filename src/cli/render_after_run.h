#pragma once
// `run --video/--render` and `compare --video/--render`: render the run
// folders just written, with the render command's default options.

#include <atomic>
#include <string>
#include <vector>

#include "cartpole/render/render_options.h"

namespace cartpole::cli {

struct RenderRequest {
  bool video = false;   // --video: video.mp4
  bool frames = false;  // --render: frames/frame_000001.png ...
  [[nodiscard]] bool any() const { return video || frames; }
};

// Renders `run_dirs` into `out_dir` and prints where the outputs went.
// `stop` (may be null) ends the render early, keeping finished frames.
void render_run_dirs(const std::vector<std::string>& run_dirs, Layout layout,
                     const RenderRequest& request, const std::string& out_dir,
                     const std::atomic<bool>* stop = nullptr);

}  // namespace cartpole::cli
