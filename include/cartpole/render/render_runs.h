#pragma once
// render_runs: the whole `cartpole render` pipeline. In: one or more loaded
// runs, options, an output directory. Out, in out_dir:
//   frames/frame_000001.png ...   when options.write_frames
//   video.mp4                     when options.write_video
// Options and runs are validated before anything is written; ffmpeg is
// started before the first frame is rendered, so a missing ffmpeg fails fast.
// frames/ is written in a staging folder and replaces an earlier frames/
// whole when the render ends (base/staged_dir.h); video.mp4 is written as a
// temporary and renamed into place. Each is therefore the old or the new
// one, never a mix.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/image.h"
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

// render_runs into a folder the caller names, as `cartpole render --out`
// does: the folder claimed (base/output_folder.h: the path checked, the
// folder locked for the render, a killed render's debris removed), created
// and marked "render" when new; a folder another command wrote (other than
// a run's, which takes its video beside the trajectory) is refused. `option` names the folder in messages ("--out", "out_dir").
RenderReport render_runs_into_folder(const std::vector<RunToRender>& runs, const RenderOptions& options,
                                     const std::string& out_dir, const std::string& option);

// The frame clock of the runs' common window under `options`. Validates the
// options and every run first (InputError naming the option or the run).
[[nodiscard]] FrameClock frame_clock_for_runs(const std::vector<RunToRender>& runs,
                                              const RenderOptions& options);

// The render loop without the writers: renders frame k = 0 .. clock.count-1
// of the runs and hands each to sink(k, image); the image is reused by the
// next frame. Stops after the current frame when options.stop is set.
// Returns the number of frames rendered. render_runs is this plus PNG and
// video writers; Python's render_frames copies each frame into an array.
using FrameSink = std::function<void(std::size_t, const Image&)>;
std::size_t render_each_frame(const std::vector<RunToRender>& runs, const RenderOptions& options,
                              const FrameClock& clock, const FrameSink& sink);

// The SceneSetup render_runs uses: one RunStyle per run, travel measured over
// the window [t0, t1] [s]. Exposed for tests and benchmarks.
[[nodiscard]] SceneSetup make_scene_setup(const std::vector<RunToRender>& runs,
                                          const RenderOptions& options, double t0, double t1);

}  // namespace cartpole
