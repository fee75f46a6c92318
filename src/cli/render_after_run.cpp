#include "render_after_run.h"

#include <cstdio>

#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "options_note.h"

namespace cartpole::cli {

void render_run_dirs(const std::vector<std::string>& run_dirs, Layout layout,
                     const RenderRequest& request, const std::string& out_dir,
                     const std::atomic<bool>* stop) {
  RenderOptions options;
  options.write_video = request.video;
  options.write_frames = request.frames;
  options.layout = layout;
  options.stop = stop;
  std::vector<RunToRender> runs;
  for (const std::string& dir : run_dirs) runs.push_back(load_run(dir));
  options.options_note = options_note(run_dirs.front());
  const RenderReport report = render_runs(runs, options, out_dir);
  std::printf("rendered %zu frames%s", report.frames, report.interrupted ? " (interrupted)" : "");
  if (!report.video_path.empty()) std::printf(" -> %s", report.video_path.c_str());
  if (!report.frames_dir.empty()) std::printf(" -> %s/", report.frames_dir.c_str());
  std::printf("\n");
}

}  // namespace cartpole::cli
