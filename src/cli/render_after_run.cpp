#include "render_after_run.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include "cartpole/analysis/parallel.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/run_loader.h"
#include "cartpole/render/video_writer.h"
#include "options_note.h"

namespace cartpole::cli {

namespace {

struct LoadedJob {
  std::vector<RunToRender> runs;
  RenderOptions options;
  std::string out_dir;
};

LoadedJob load_job(const RenderJob& job, const RenderRequest& request, const std::atomic<bool>* stop) {
  LoadedJob loaded;
  loaded.options.write_video = request.video;
  loaded.options.write_frames = request.frames;
  loaded.options.layout = job.layout;
  loaded.options.stop = stop;
  for (const std::string& dir : job.run_dirs) loaded.runs.push_back(load_run(dir));
  if (!request.no_note) loaded.options.options_note = options_note(job.run_dirs.front());
  loaded.out_dir = job.out_dir;
  return loaded;
}

// `path` as it will be once the staging folder is published.
std::string published(const std::string& path, const StagedPaths& staged) {
  if (staged.staging.empty() || path.rfind(staged.staging, 0) != 0) return path;
  return staged.target + path.substr(staged.staging.size());
}

}  // namespace

void check_render_tools(const RenderRequest& request) {
  if (request.video) require_video_encoder(RenderOptions{}.ffmpeg_program);
}

void render_jobs(const std::vector<RenderJob>& jobs, const RenderRequest& request, const std::atomic<bool>* stop,
                 const StagedPaths& staged) {
  std::vector<LoadedJob> loaded;
  for (const RenderJob& job : jobs) loaded.push_back(load_job(job, request, stop));
  std::vector<RenderReport> reports(loaded.size());
  std::vector<char> started(loaded.size(), 0);
  // One 1280x720 video keeps ~1.6 cores busy (the render thread,
  // llvmpipe's, x264's): on 2 cores a compare's three videos side by side
  // took 0.90-1.01x the time of one after the other; with more cores they
  // all render at once.
  const unsigned parallel = std::max(1U, std::thread::hardware_concurrency());
  analysis::ProgressLine no_progress("render", loaded.size(), false);
  analysis::run_parallel(
      loaded.size(), parallel,
      [&](std::size_t i) {
        if (stop != nullptr && stop->load()) return;  // interrupted: the jobs not begun stay so
        started[i] = 1;
        reports[i] = render_runs(loaded[i].runs, loaded[i].options, loaded[i].out_dir);
      },
      no_progress);
  for (std::size_t i = 0; i < reports.size(); ++i) {
    const RenderReport& report = reports[i];
    if (!started[i]) {
      std::printf("not rendered (interrupted): %s\n", published(loaded[i].out_dir, staged).c_str());
      continue;
    }
    std::printf("rendered %zu frames", report.frames);
    if (report.interrupted) {
      std::printf(" (interrupted%s): %s", request.video ? ", no video" : "",
                  published(loaded[i].out_dir, staged).c_str());
    }
    if (!report.video_path.empty()) std::printf(" -> %s", published(report.video_path, staged).c_str());
    if (!report.frames_dir.empty()) std::printf(" -> %s/", published(report.frames_dir, staged).c_str());
    std::printf("\n");
  }
}

}  // namespace cartpole::cli
