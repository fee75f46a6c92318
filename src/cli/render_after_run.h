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
  bool no_note = false; // --no-note: no options note in the frames
  [[nodiscard]] bool any() const { return video || frames; }
};

// Throws InputError when the request needs a program that is missing
// (ffmpeg for --video): called before the first rollout, so that nothing is
// run or written for a render that cannot be made.
void check_render_tools(const RenderRequest& request);

// One picture: these run folders, drawn with this layout, into out_dir.
struct RenderJob {
  std::vector<std::string> run_dirs;
  Layout layout = Layout::kOverlay;
  std::string out_dir;
};

// Renders the jobs, one per hardware thread at a time (each its own
// renderer, on its own thread, and its own ffmpeg), then prints where each
// one's outputs went, in the jobs' order. `stop` (may be null) ends every
// render early, keeping finished frames. The runs are loaded first: a bad
// run folder fails before any rendering starts.
// When the jobs write into a staging folder (base/staged_dir.h), `staged`
// names it and the folder it is published as, and the paths are printed as
// they will be once published.
struct StagedPaths {
  std::string staging;
  std::string target;
};
void render_jobs(const std::vector<RenderJob>& jobs, const RenderRequest& request,
                 const std::atomic<bool>* stop = nullptr, const StagedPaths& staged = {});

}  // namespace cartpole::cli
