#include "cartpole/render/render_runs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <thread>

#include "cartpole/render/frame_sampler.h"
#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/video_writer.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"

namespace cartpole {

namespace {

namespace fs = std::filesystem;

void make_output_directory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError("--out " + dir.string() + ": cannot create the directory (" + ec.message() + ")");
  }
}

int png_threads(const RenderOptions& options) {
  if (options.png_threads > 0) return options.png_threads;
  return static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
}

}  // namespace

SceneSetup make_scene_setup(const std::vector<RunToRender>& runs, const RenderOptions& options,
                            double t0, double t1) {
  SceneSetup setup;
  setup.width = options.width;
  setup.height = options.height;
  setup.msaa_samples = options.msaa_samples;
  setup.layout = options.layout;
  setup.camera = options.camera;
  setup.fixed_camera_x = options.fixed_camera_x;
  setup.options_note = options.options_note;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunToRender& run = runs[i];
    RunStyle style;
    style.title = run.controller.empty() ? run.name : run.controller;
    style.subtitle = run.plant;
    style.pole_length = run.pole_length;
    style.rig = run.rig;
    if (style.rig.bumpers) style.rig.impacts = find_impacts(run.trajectory, style.rig.half_length);
    style.colour = run_colour(i);
    style.has_cart_position = has_cart_position(run.trajectory);
    const Trajectory& tr = run.trajectory;
    style.t_end = tr.column(Column::kT).back();
    if (run.status != "ok") style.end_note = run.status;
    // Travel within the window: the sampled ends plus every row inside.
    const double a = sample_pose(tr, t0).x;
    const double b = sample_pose(tr, t1).x;
    style.x_min = std::min(a, b);
    style.x_max = std::max(a, b);
    for (std::size_t r = 0; r < tr.rows(); ++r) {
      const double t = tr.get(r, Column::kT);
      if (t < t0 || t > t1 || !style.has_cart_position) continue;
      style.x_min = std::min(style.x_min, tr.get(r, Column::kX));
      style.x_max = std::max(style.x_max, tr.get(r, Column::kX));
    }
    setup.runs.push_back(std::move(style));
  }
  return setup;
}

FrameClock frame_clock_for_runs(const std::vector<RunToRender>& runs, const RenderOptions& options) {
  validate_render_options(options);
  if (runs.empty()) throw InputError("RUN_DIR: give at least one run folder");
  double data_t0 = 0.0, data_t1 = 0.0;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    validate_run_trajectory(runs[i].trajectory, "run " + runs[i].name);
    const auto& t = runs[i].trajectory.column(Column::kT);
    data_t0 = i == 0 ? t.front() : std::min(data_t0, t.front());
    data_t1 = i == 0 ? t.back() : std::max(data_t1, t.back());
  }
  return make_frame_clock(options, data_t0, data_t1);
}

std::size_t render_each_frame(const std::vector<RunToRender>& runs, const RenderOptions& options,
                              const FrameClock& clock, const FrameSink& sink) {
  const std::unique_ptr<Renderer> renderer =
      make_osmesa_renderer(make_scene_setup(runs, options, clock.t0, clock.time(clock.count - 1)));
  // In an overlay a run without a cart (the paper plant) rides on the solid
  // run's cart, so its pole is compared where the eye is, not left at x = 0.
  std::vector<bool> rides_on_first(runs.size(), false);
  std::vector<std::vector<std::size_t>> bends(runs.size());
  for (std::size_t i = 0; i < runs.size(); ++i) bends[i] = bending_columns(runs[i].trajectory);
  for (std::size_t i = 1; i < runs.size(); ++i) {
    rides_on_first[i] = options.layout == Layout::kOverlay && !has_cart_position(runs[i].trajectory);
  }
  FrameState frame;
  frame.frame_step = clock.step;
  frame.poses.resize(runs.size());
  std::size_t rendered = 0;
  for (std::size_t k = 0; k < clock.count; ++k, ++rendered) {
    if (options.stop != nullptr && options.stop->load()) break;
    frame.t = clock.time(k);
    for (std::size_t i = 0; i < runs.size(); ++i) {
      frame.poses[i] = sample_pose(runs[i].trajectory, frame.t, bends[i]);
      if (rides_on_first[i]) {
        frame.poses[i].x = frame.poses[0].x;
        frame.poses[i].x_dot = frame.poses[0].x_dot;
      }
    }
    sink(k, renderer->render(frame));
    if (options.on_frame) options.on_frame(k + 1, clock.count);
  }
  return rendered;
}

RenderReport render_runs(const std::vector<RunToRender>& runs, const RenderOptions& options,
                         const std::string& out_dir) {
  if (!options.write_frames && !options.write_video) {
    throw InputError("nothing to write: pass --video, --frames or both");
  }
  const FrameClock clock = frame_clock_for_runs(runs, options);

  RenderReport report;
  report.t0 = clock.t0;
  report.t1 = clock.time(clock.count - 1);
  const fs::path out(out_dir);
  make_output_directory(out);

  // Start ffmpeg first: a missing program fails before any work.
  std::unique_ptr<VideoWriter> video;
  if (options.write_video) {
    VideoSettings settings;
    settings.width = options.width;
    settings.height = options.height;
    settings.fps = options.fps;
    settings.crf = options.video_crf;
    settings.ffmpeg_program = options.ffmpeg_program;
    settings.stop = options.stop;
    report.video_path = (out / "video.mp4").string();
    video = std::make_unique<VideoWriter>(settings, report.video_path);
  }
  // The frames are written in a staging folder and replace frames/ whole
  // (an interrupted render's too, with the frames it finished): never new
  // frames beside an earlier render's.
  std::optional<StagedDir> staged_frames;
  std::unique_ptr<PngSequenceWriter> frames;
  if (options.write_frames) {
    report.frames_dir = (out / "frames").string();
    staged_frames.emplace(report.frames_dir, "--out");
    frames = std::make_unique<PngSequenceWriter>(staged_frames->path(), png_threads(options), report.frames_dir);
  }

  const std::size_t rendered = render_each_frame(runs, options, clock, [&](std::size_t k, const Image& image) {
    if (video) video->write(image);
    if (frames) frames->push(k + 1, image);
  });
  report.interrupted = rendered < clock.count;
  if (frames) {
    frames->finish();
    staged_frames->publish();
  }
  if (video && !report.interrupted) video->finish();
  if (report.interrupted) report.video_path.clear();
  video.reset();  // an unfinished video is discarded with its temporaries
  report.frames = rendered;
  return report;
}

RenderReport render_runs_into_folder(const std::vector<RunToRender>& runs, const RenderOptions& options,
                                     const std::string& out_dir, const std::string& option) {
  if (options.write_video) require_video_encoder(options.ffmpeg_program);  // before a folder is made
  if (out_dir.empty()) throw InputError(option + ": the folder name is empty");
  // Checked, locked (no other cartpole writes it meanwhile), its kind "run"
  // or "render", what killed renders left removed.
  const OutputFolder folder = claim_output_folder({out_dir, "", "render", option});
  std::error_code ec;
  const bool created = !fs::exists(folder.path, ec);
  if (created) {
    fs::create_directories(folder.path, ec);
    if (!ec) write_output_marker(folder.path, "render");
  }
  try {
    return render_runs(runs, options, folder.path);
  } catch (...) {
    if (created) fs::remove_all(folder.path, ec);  // a failed render leaves no folder of its own
    throw;
  }
}

}  // namespace cartpole
