// cartpole render RUN_DIR... [options]: saved rollouts to an MP4 video
// and/or PNG frames (see cartpole/render/render_runs.h).
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/analysis/progress.h"
#include "cartpole/render/render_options.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "cartpole/base/errors.h"
#include "options_note.h"
#include "cartpole/base/output_folder.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

// One run: inside its folder. Several: a "compare" folder beside the first.
std::string default_out(const std::vector<std::string>& run_dirs) {
  const std::filesystem::path first(run_dirs.front());
  if (run_dirs.size() == 1) return first.string();
  return (std::filesystem::weakly_canonical(first).parent_path() / "compare").string();
}

}  // namespace

int render_command(const RenderCommandOptions& o, const std::atomic<bool>* stop) {
  RenderOptions options = o.render;
  // Neither flag: a video. Either flag: exactly what was asked.
  options.write_video = o.video || !o.frames;
  options.write_frames = o.frames;
  options.layout = parse_layout(o.layout, "--layout");
  options.camera = parse_camera(o.camera, "--camera");
  options.stop = stop;
  validate_render_options(options);

  std::vector<RunToRender> runs;
  for (const std::string& dir : o.run_dirs) runs.push_back(load_run(dir));
  if (!o.no_note) options.options_note = options_note(o.run_dirs.front());
  const std::string out = o.out.empty() ? default_out(o.run_dirs) : o.out;
  std::optional<analysis::ProgressLine> progress;  // the frame count is known at the first frame
  options.on_frame = [&progress](std::size_t done, std::size_t total) {
    if (!progress) progress.emplace("render", total).count_as("frames");
    progress->update(done);
  };
  const RenderReport report = render_runs_into_folder(runs, options, out, "--out");
  if (progress) progress->finish(report.frames);

  std::printf("rendered %zu frames of t = [%.3f, %.3f] s at %dx%d, %g frames/s, speed %g",
              report.frames, report.t0, report.t1, options.width, options.height, options.fps,
              options.speed);
  if (!report.video_path.empty()) std::printf(" -> %s", report.video_path.c_str());
  if (!report.frames_dir.empty()) std::printf(" -> %s/", report.frames_dir.c_str());
  std::printf("\n");
  if (report.interrupted) std::printf("interrupted: kept %zu finished frames, no video\n", report.frames);
  return 0;
}

}  // namespace cartpole::cli
