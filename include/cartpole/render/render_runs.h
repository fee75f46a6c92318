#pragma once
// render_runs: the whole `cartpole render` pipeline. In: one or more loaded
// runs, options, an output directory. Out, in out_dir:
//   frames/frame_000001.png ...   when options.write_frames
//   video.mp4                     when options.write_video
// Options and runs are validated before anything is written; ffmpeg is
// started before the first frame is rendered, so a missing ffmpeg fails fast.

#include <cstddef>
#include <string>
#include <vector>

#include "cartpole/render/render_options.h"
#include "cartpole/render/run_loader.h"
#include "cartpole/render/scene.h"

namespace cartpole {

struct RenderReport {
  std::size_t frames = 0;   // frames rendered
  std::string frames_dir;   // empty unless frames were written
  std::string video_path;   // empty unless a video was written
  double t0 = 0.0;          // window shown [s]
  double t1 = 0.0;
  bool interrupted = false;  // options.stop was set: frames 1..frames kept, no video
};

// Throws InputError for bad options or runs, std::runtime_error for GL,
// file or ffmpeg failures.
RenderReport render_runs(const std::vector<RunToRender>& runs, const RenderOptions& options,
                         const std::string& out_dir);

// The SceneSetup render_runs uses: one RunStyle per run, travel measured over
// the window [t0, t1] [s]. Exposed for tests and benchmarks.
[[nodiscard]] SceneSetup make_scene_setup(const std::vector<RunToRender>& runs,
                                          const RenderOptions& options, double t0, double t1);

}  // namespace cartpole
