#include "render_command.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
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

namespace cartpole::cli {

namespace {

struct RenderCommandOptions {
  std::vector<std::string> run_dirs;
  bool video = false;
  bool frames = false;
  double t0 = 0.0;  // [s], used when given
  double t1 = 0.0;  // [s], used when given
  CLI::Option* t0_option = nullptr;
  CLI::Option* t1_option = nullptr;
  std::string layout = "overlay";
  std::string camera = "follow";
  std::string out;
  RenderOptions render;
};

// One run: inside its folder. Several: a "compare" folder beside the first.
std::string default_out(const std::vector<std::string>& run_dirs) {
  const std::filesystem::path first(run_dirs.front());
  if (run_dirs.size() == 1) return first.string();
  return (std::filesystem::weakly_canonical(first).parent_path() / "compare").string();
}

void run(RenderCommandOptions& o, const std::atomic<bool>* stop) {
  RenderOptions options = o.render;
  // Neither flag: a video. Either flag: exactly what was asked.
  options.write_video = o.video || !o.frames;
  options.write_frames = o.frames;
  if (o.t0_option->count() > 0) options.t0 = o.t0;
  if (o.t1_option->count() > 0) options.t1 = o.t1;
  options.layout = parse_layout(o.layout, "--layout");
  options.camera = parse_camera(o.camera, "--camera");
  options.stop = stop;
  validate_render_options(options);

  std::vector<RunToRender> runs;
  for (const std::string& dir : o.run_dirs) runs.push_back(load_run(dir));
  options.options_note = options_note(o.run_dirs.front());
  const std::string out = o.out.empty() ? default_out(o.run_dirs) : o.out;
  std::optional<analysis::ProgressLine> progress;  // the frame count is known at the first frame
  options.on_frame = [&progress](std::size_t done, std::size_t total) {
    if (!progress) progress.emplace("render", total);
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
}

}  // namespace

void add_render_command(CLI::App& app, const std::atomic<bool>* stop) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render saved runs (trajectory.csv) to an MP4 video and/or PNG frames");
  cmd->add_option("RUN_DIR", o->run_dirs, "Run folders written by `cartpole run`")->required();
  cmd->add_flag("--video", o->video, "Write video.mp4 (H.264; needs ffmpeg). Default if no --frames");
  cmd->add_flag("--frames", o->frames, "Write frames/frame_000001.png ...");
  cmd->add_option("--width", o->render.width, "Image width [px], 16..8192, even for video")
      ->capture_default_str();
  cmd->add_option("--height", o->render.height, "Image height [px], 16..8192, even for video")
      ->capture_default_str();
  cmd->add_option("--fps", o->render.fps, "Output frames per second, (0, 1000]")
      ->capture_default_str();
  o->t0_option = cmd->add_option("--t0", o->t0, "Window start, trajectory time [s] (default: first sample)");
  o->t1_option = cmd->add_option("--t1", o->t1, "Window end, trajectory time [s] (default: last sample)");
  cmd->add_option("--speed", o->render.speed,
                  "Trajectory seconds per video second (0.25 = 4x slow motion), (0, 1000]")
      ->capture_default_str();
  cmd->add_option("--layout", o->layout, "Several runs: overlay (ghosts) or tiles")
      ->capture_default_str();
  cmd->add_option("--camera", o->camera, "follow (cart centred) or fixed")->capture_default_str();
  cmd->add_option("--camera-x", o->render.fixed_camera_x, "Fixed camera position [m]")
      ->capture_default_str();
  cmd->add_option("--crf", o->render.video_crf, "x264 quality 0..51, lower is better")
      ->capture_default_str();
  cmd->add_option("--ffmpeg", o->render.ffmpeg_program, "ffmpeg program to run")
      ->capture_default_str();
  cmd->add_option("--out", o->out,
                  "Output folder (default: the run folder; several runs: <parent>/compare)");
  cmd->callback([o, stop] {
    try {
      run(*o, stop);
    } catch (const InputError& e) {
      std::fprintf(stderr, "error: %s\n", e.what());
      throw CLI::RuntimeError(2);
    }
  });
}

}  // namespace cartpole::cli
