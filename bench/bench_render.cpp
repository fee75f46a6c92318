// Frame rates of the render pipeline, each export against a floor timed in
// the same run: ffmpeg encoding its own generated source (testsrc2) of the
// same size with the same encoder settings.
//   RenderOnly/W/H/S  draw + read back (llvmpipe), S-sample MSAA (4 as the
//                     renderer draws; 0 shows what multisampling costs)
//   EncodePng/W/H     encode_png alone (libpng, kPngZlibLevel, kPngFilter), on
//                     this thread, of one rendered frame; beside it the same
//                     frame through Debian's precompiled stb_image_write:
//   EncodePngStbDefault/W/H      its defaults (own deflate at level 8, filter per row)
//   EncodePngStbFixedFilter/W/H  kPngFilter forced (its deflate's fastest level is 5;
//                     a zlib compressor needs STBIW_ZLIB_COMPRESS at compile time)
//   PngExport/W/H     draw + PngSequenceWriter (encode and write on worker threads)
//                     vs ffmpeg -c:v png at the same zlib level and filter
//   VideoExport/W/H   draw + VideoWriter (ffmpeg/libx264 over a pipe)
//                     vs ffmpeg -c:v libx264 with VideoWriter's encoder arguments
// Counters: fps (frames per wall-clock second), cpu_ms_per_frame (RenderOnly:
// CPU time of all threads per frame), floor_fps (ffmpeg's) and
// ratio_vs_ffmpeg = fps / floor_fps. Without ffmpeg on PATH the exports are
// skipped.

#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>

#include <stb_image_write.h>

#include "cartpole/render/png_encode.h"
#include "cartpole/render/png_sequence_writer.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/subprocess.h"
#include "cartpole/render/video_writer.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr int kExportFrames = 240;  // frames per export run, ours and ffmpeg's
constexpr double kFps = 60.0;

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
  f.t = static_cast<double>(k) / kFps;
  f.frame_step = 1.0 / kFps;
  RunPose p;
  p.x = 0.5 * f.t * f.t;
  p.x_dot = f.t;
  p.theta = 0.6 * std::sin(3.0 * f.t);
  p.theta_ref = 0.5 * std::sin(3.0 * f.t);
  p.u = 10.0 * std::cos(3.0 * f.t);
  f.poses = {p};
  return f;
}

// A fresh, empty folder under the temp dir, removed by the destructor.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("cartpole_bench_render_" + name)) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  [[nodiscard]] std::string path() const { return path_.string(); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string size_text(const benchmark::State& state) {
  return std::to_string(state.range(0)) + "x" + std::to_string(state.range(1));
}

// Frames per second of ffmpeg encoding kExportFrames of testsrc2 with the
// given output arguments; 0 if ffmpeg failed.
double ffmpeg_floor_fps(const benchmark::State& state, const std::vector<std::string>& output) {
  std::vector<std::string> argv = {
      "ffmpeg", "-hide_banner", "-nostats", "-loglevel", "error", "-y", "-f", "lavfi", "-i",
      "testsrc2=size=" + size_text(state) + ":rate=" + std::to_string(static_cast<int>(kFps)),
      "-frames:v", std::to_string(kExportFrames)};
  argv.insert(argv.end(), output.begin(), output.end());
  const Clock::time_point start = Clock::now();
  Subprocess ffmpeg(argv, SpawnOptions{});
  if (ffmpeg.wait() != 0) return 0.0;
  return kExportFrames / seconds_since(start);
}

void report(benchmark::State& state, double fps, double floor_fps) {
  state.counters["fps"] = fps;
  state.counters["floor_fps"] = floor_fps;
  state.counters["ratio_vs_ffmpeg"] = floor_fps > 0.0 ? fps / floor_fps : 0.0;
}

// CPU time of the whole process (every thread: llvmpipe rasterizes on its
// own) [ms]; steadier than wall time on a shared machine.
double process_cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return 1e3 * static_cast<double>(t.tv_sec) + 1e-3 * static_cast<double>(t.tv_usec); };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

void RenderOnly(benchmark::State& state) {
  SceneSetup setup = setup_for(state);
  setup.msaa_samples = static_cast<int>(state.range(2));
  const auto renderer = make_osmesa_renderer(setup);
  renderer->render(frame_at(0));  // shaders compiled before the clock starts
  std::size_t k = 0;
  const double cpu_start = process_cpu_ms();
  for (auto _ : state) benchmark::DoNotOptimize(renderer->render(frame_at(k++)).rgb.data());
  const double cpu_ms = process_cpu_ms() - cpu_start;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["cpu_ms_per_frame"] = cpu_ms / static_cast<double>(state.iterations());
}

void EncodePng(benchmark::State& state) {
  const Image frame = make_osmesa_renderer(setup_for(state))->render(frame_at(90));
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode_png(frame).size();
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["kB"] = static_cast<double>(bytes) / 1000.0;
}

void append_bytes(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<std::size_t>(size));
}

std::size_t encode_png_stb(const Image& image) {
  std::string out;
  stbi_write_png_to_func(append_bytes, &out, image.width, image.height, 3, image.rgb.data(),
                         image.width * 3);
  return out.size();
}

void EncodePngStb(benchmark::State& state, int filter, int level) {
  const Image frame = make_osmesa_renderer(setup_for(state))->render(frame_at(90));
  // libstb's settings are its globals: set for this benchmark, then restored.
  const int saved_filter = stbi_write_force_png_filter;
  const int saved_level = stbi_write_png_compression_level;
  stbi_write_force_png_filter = filter;
  stbi_write_png_compression_level = level;
  std::size_t bytes = 0;
  for (auto _ : state) bytes = encode_png_stb(frame);
  stbi_write_force_png_filter = saved_filter;
  stbi_write_png_compression_level = saved_level;
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["kB"] = static_cast<double>(bytes) / 1000.0;
}

void EncodePngStbDefault(benchmark::State& state) { EncodePngStb(state, -1, 8); }
void EncodePngStbFixedFilter(benchmark::State& state) { EncodePngStb(state, kPngFilter, 5); }

void PngExport(benchmark::State& state) {
  const int threads = static_cast<int>(std::max(1U, std::thread::hardware_concurrency()));
  const char* pred[] = {"none", "sub", "up", "avg", "paeth"};
  for (auto _ : state) {
    double floor_fps = 0.0;
    try {
      const ScratchDir dir("png_floor");
      floor_fps = ffmpeg_floor_fps(
          state, {"-c:v", "png", "-compression_level", std::to_string(kPngZlibLevel), "-pred",
                  pred[kPngFilter], "-f", "image2", dir.file("frame_%06d.png")});
    } catch (const SpawnError& e) {
      state.SkipWithError(e.what());
      break;
    }
    const ScratchDir dir("png");
    const Clock::time_point start = Clock::now();
    const auto renderer = make_osmesa_renderer(setup_for(state));
    PngSequenceWriter writer(dir.path(), threads);
    for (int k = 0; k < kExportFrames; ++k) {
      writer.push(static_cast<std::size_t>(k) + 1, renderer->render(frame_at(static_cast<std::size_t>(k))));
    }
    writer.finish();  // inside the timing: the last frames are on disk
    const double elapsed = seconds_since(start);
    state.SetIterationTime(elapsed);
    report(state, kExportFrames / elapsed, floor_fps);
  }
  state.counters["threads"] = threads;
}

void VideoExport(benchmark::State& state) {
  VideoSettings settings;
  settings.width = static_cast<int>(state.range(0));
  settings.height = static_cast<int>(state.range(1));
  settings.fps = kFps;
  for (auto _ : state) {
    double floor_fps = 0.0;
    try {
      const ScratchDir dir("video_floor");
      floor_fps = ffmpeg_floor_fps(state, mp4_encoder_arguments(settings, dir.file("floor.mp4")));
    } catch (const SpawnError& e) {
      state.SkipWithError(e.what());
      break;
    }
    const ScratchDir dir("video");
    const Clock::time_point start = Clock::now();
    const auto renderer = make_osmesa_renderer(setup_for(state));
    VideoWriter video(settings, dir.file("bench.mp4"));
    for (int k = 0; k < kExportFrames; ++k) video.write(renderer->render(frame_at(static_cast<std::size_t>(k))));
    video.finish();
    const double elapsed = seconds_since(start);
    state.SetIterationTime(elapsed);
    report(state, kExportFrames / elapsed, floor_fps);
  }
}

#define CARTPOLE_SIZES ->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)
// The third argument is the multisampling: 4 as rendered, 0 to show what it costs.
BENCHMARK(RenderOnly)
    ->Args({640, 480, 4})
    ->Args({1280, 720, 4})
    ->Args({1280, 720, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK(EncodePng) CARTPOLE_SIZES->UseRealTime();
BENCHMARK(EncodePngStbDefault) CARTPOLE_SIZES->UseRealTime();
BENCHMARK(EncodePngStbFixedFilter) CARTPOLE_SIZES->UseRealTime();
BENCHMARK(PngExport) CARTPOLE_SIZES->UseManualTime()->Iterations(1);
BENCHMARK(VideoExport) CARTPOLE_SIZES->UseManualTime()->Iterations(1);

}  // namespace
}  // namespace cartpole

BENCHMARK_MAIN();
