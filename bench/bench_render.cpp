// Frame rates of the render pipeline at 640x480 and 1280x720:
//   RenderOnly      draw + read back (llvmpipe, 4x MSAA)
//   RenderPngEncode draw + PNG encode on this thread (the raw encode cost)
//   RenderPngFiles  draw + PngSequenceWriter (encode and write on worker threads)
//   RenderVideo     draw + pipe to ffmpeg/libx264 (skipped without ffmpeg)
// "fps" is frames per wall-clock second.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <thread>

#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/video_writer.h"
#include "cartpole/base/errors.h"

namespace cartpole {
namespace {

SceneSetup setup_for(const benchmark::State& state) {
  SceneSetup setup;
  setup.width = static_cast<int>(state.range(0));
  setup.height = static_cast<int>(state.range(1));
  RunStyle style;
  style.title = "AFTSMC-DO";
  style.subtitle = "bullet";
  style.pole_length = 0.5;
  style.colour = run_colour(0);
  style.x_max = 1000.0;
  style.t_end = 10.0;
  setup.runs.push_back(style);
  return setup;
}

// A moving, swinging cart-pole at frame k.
FrameState frame_at(std::size_t k) {
  FrameState f;
  f.t = static_cast<double>(k) / 60.0;
  f.frame_step = 1.0 / 60.0;
  RunPose p;
  p.x = 0.5 * f.t * f.t;
  p.x_dot = f.t;
  p.theta = 0.6 * std::sin(3.0 * f.t);
  p.theta_ref = 0.5 * std::sin(3.0 * f.t);
  p.u = 10.0 * std::cos(3.0 * f.t);
  f.poses = {p};
  return f;
}

std::string scratch_dir(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("cartpole_bench_render_" + name);
  std::filesystem::create_directories(dir);
  return dir.string();
}

void set_rate(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void RenderOnly(benchmark::State& state) {
  const auto renderer = make_osmesa_renderer(setup_for(state));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(frame_at(k++)).rgb.data());
  set_rate(state);
}

void RenderPngEncode(benchmark::State& state) {
  const auto renderer = make_osmesa_renderer(setup_for(state));
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(encode_png(renderer->render(frame_at(k++))).size());
  set_rate(state);
}

void RenderPngFiles(benchmark::State& state) {
  const auto renderer = make_osmesa_renderer(setup_for(state));
  const std::string dir = scratch_dir("png");
  const int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  std::size_t k = 0;
  {
    PngSequenceWriter writer(dir, threads);
    for (auto _ : state) {
      writer.push(k + 1, renderer->render(frame_at(k)));
      ++k;
    }
    writer.finish();  // inside the timing: the last frames are on disk
  }
  std::filesystem::remove_all(dir);
  set_rate(state);
  state.counters["threads"] = threads;
}

void RenderVideo(benchmark::State& state) {
  const auto renderer = make_osmesa_renderer(setup_for(state));
  const std::string dir = scratch_dir("video");
  VideoSettings settings;
  settings.width = static_cast<int>(state.range(0));
  settings.height = static_cast<int>(state.range(1));
  std::unique_ptr<VideoWriter> video;
  try {
    video = std::make_unique<VideoWriter>(settings, dir + "/bench.mp4");
  } catch (const InputError& e) {
    state.SkipWithError(e.what());
    for (auto _ : state) {
    }
    return;
  }
  std::size_t k = 0;
  for (auto _ : state) video->write(renderer->render(frame_at(k++)));
  video->finish();
  std::filesystem::remove_all(dir);
  set_rate(state);
}

#define CARTPOLE_SIZES ->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime()
BENCHMARK(RenderOnly) CARTPOLE_SIZES;
BENCHMARK(RenderPngEncode) CARTPOLE_SIZES;
BENCHMARK(RenderPngFiles) CARTPOLE_SIZES;
BENCHMARK(RenderVideo) CARTPOLE_SIZES;

}  // namespace
}  // namespace cartpole

BENCHMARK_MAIN();
