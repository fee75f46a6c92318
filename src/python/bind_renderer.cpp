// Rendering from Python: Renderer (one frame from a pose, for CartPoleEnv),
// render_frames (saved or in-memory runs as an (N, H, W, 3) uint8 array) and
// render_video (the `cartpole render` pipeline into a folder).
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/render/render_runs.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/run_loader.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

class PyRenderer {
 public:
  PyRenderer(int width, int height, double pole_length, double track_half_length, const std::string& title) {
    SceneSetup setup;
    setup.width = width;
    setup.height = height;
    RunStyle style;
    style.title = title;
    style.pole_length = pole_length;
    style.colour = run_colour(0);
    style.x_min = track_half_length > 0.0 ? -track_half_length : -1.0;
    style.x_max = -style.x_min;
    setup.runs.push_back(style);
    renderer_ = make_osmesa_renderer(setup);
  }

  py::array_t<std::uint8_t> render(double t, double x, double x_dot, double theta, double theta_ref, double u) {
    if (std::fabs(x) > kMaxDrawableX) {
      throw InputError("Renderer.render: x = " + format_number(x) + " m cannot be drawn; allowed: |x| <= " +
                       format_number(kMaxDrawableX) + " m");
    }
    FrameState frame;
    frame.t = t;
    frame.poses.push_back(RunPose{std::isfinite(x) ? x : 0.0, std::isfinite(x_dot) ? x_dot : 0.0, theta,
                                  theta_ref, u, false});
    const Image& image = renderer_->render(frame);
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::copy(image.rgb.begin(), image.rgb.end(), out.mutable_data());
    return out;
  }

 private:
  std::unique_ptr<Renderer> renderer_;
};

// Largest array render_frames returns [bytes]: beyond it, render a video or
// fewer frames.
constexpr double kMaxFramesArrayBytes = 2.0 * 1024 * 1024 * 1024;

// A Result, or a run folder's path (str or os.PathLike).
RunToRender to_run(const py::handle& item) {
  if (py::isinstance<PyResult>(item)) {
    const PyResult& r = item.cast<const PyResult&>();
    RunToRender run;
    run.controller = r.outcome.controller;
    run.plant = r.outcome.scenario.plant.name;
    run.name = run.controller;
    run.status = std::string(to_string(r.outcome.result.status));
    const double length = r.outcome.scenario.truth.params.pole_length;
    run.pole_length = std::isfinite(length) && length > 0.0 ? length : kDefaultPoleLength;
    const Scenario& scenario = r.outcome.scenario;
    run.rig.half_length = scenario.track.half_length;
    run.rig.bumpers = scenario.track.end_stop == EndStop::kBumper;
    const double tip = scenario.truth.engine.tip_mass;
    run.rig.tip_mass = std::isfinite(tip) && tip > 0.0 ? tip : 0.0;
    run.trajectory = r.trajectory();
    return run;
  }
  if (py::isinstance<py::str>(item) || py::hasattr(item, "__fspath__")) {
    return load_run(fspath(item));
  }
  throw InputError("runs: each item must be a Result or a run folder's path, got " +
                   py::str(py::type::of(item).attr("__name__")).cast<std::string>());
}

std::vector<RunToRender> to_runs(const py::object& runs) {
  std::vector<RunToRender> out;
  if (py::isinstance<PyResult>(runs) || py::isinstance<py::str>(runs) || py::hasattr(runs, "__fspath__")) {
    out.push_back(to_run(runs));
  } else {
    for (const py::handle item : runs) out.push_back(to_run(item));
  }
  return out;
}

RenderOptions render_options(int width, int height, double fps, const std::optional<double>& t0,
                             const std::optional<double>& t1, double speed, const std::string& layout,
                             const std::string& camera, double camera_x, int msaa) {
  RenderOptions options;
  options.width = width;
  options.height = height;
  options.fps = fps;
  options.t0 = t0;
  options.t1 = t1;
  options.speed = speed;
  options.layout = parse_layout(layout, "layout");
  options.camera = parse_camera(camera, "camera");
  options.fixed_camera_x = camera_x;
  options.msaa_samples = msaa;
  return options;
}

py::array_t<std::uint8_t> render_frames(const py::object& runs_in, int width, int height, double fps,
                                        const std::optional<double>& t0, const std::optional<double>& t1,
                                        double speed, const std::string& layout, const std::string& camera,
                                        double camera_x, int msaa) {
  const std::vector<RunToRender> runs = to_runs(runs_in);
  RenderOptions options = render_options(width, height, fps, t0, t1, speed, layout, camera, camera_x, msaa);
  const FrameClock clock = frame_clock_for_runs(runs, options);
  const std::size_t frame_bytes = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3;
  const double bytes = static_cast<double>(clock.count) * static_cast<double>(frame_bytes);
  if (bytes > kMaxFramesArrayBytes) {
    throw InputError("render_frames: " + std::to_string(clock.count) + " frames of " + std::to_string(width) +
                     "x" + std::to_string(height) + " need " + std::to_string(static_cast<long long>(bytes / 1048576)) +
                     " MiB, more than the 2048 MiB allowed: lower fps, size or the window, or use render_video");
  }
  py::array_t<std::uint8_t> frames({static_cast<py::ssize_t>(clock.count), static_cast<py::ssize_t>(height),
                                    static_cast<py::ssize_t>(width), py::ssize_t{3}});
  std::uint8_t* data = frames.mutable_data();
  {
    py::gil_scoped_release release;
    render_each_frame(runs, options, clock, [&](std::size_t k, const Image& image) {
      std::memcpy(data + k * frame_bytes, image.rgb.data(), frame_bytes);
    });
  }
  return frames;
}

py::dict render_video(const py::object& runs_in, const py::object& out_path, int width, int height, double fps,
                      const std::optional<double>& t0, const std::optional<double>& t1, double speed,
                      const std::string& layout, const std::string& camera, double camera_x, int msaa, int crf,
                      bool frames, const std::string& ffmpeg) {
  const std::vector<RunToRender> runs = to_runs(runs_in);
  const std::string out_dir = py::module_::import("os").attr("fspath")(out_path).cast<std::string>();
  RenderOptions options = render_options(width, height, fps, t0, t1, speed, layout, camera, camera_x, msaa);
  options.video_crf = crf;
  options.write_frames = frames;
  options.ffmpeg_program = ffmpeg;
  RenderReport report;
  {
    py::gil_scoped_release release;
    report = render_runs_into_folder(runs, options, out_dir, "out_dir");
  }
  py::dict out;
  out["video"] = report.video_path;
  out["frames_dir"] = report.frames_dir.empty() ? py::object(py::none()) : py::object(py::str(report.frames_dir));
  out["frames"] = report.frames;
  out["t0"] = report.t0;
  out["t1"] = report.t1;
  return out;
}

}  // namespace

void bind_renderer(py::module_& m) {
  py::class_<PyRenderer>(m, "Renderer",
                         "The OSMesa offscreen renderer of `cartpole render`, one frame at a time (CPU, headless).\n"
                         "Use it on the thread that created it.")
      .def(py::init<int, int, double, double, const std::string&>(), py::arg("width") = 640,
           py::arg("height") = 480, py::arg("pole_length") = 0.5, py::arg("track_half_length") = 0.0,
           py::arg("title") = "")
      .def("render", &PyRenderer::render, py::arg("t"), py::arg("x"), py::arg("x_dot"), py::arg("theta"),
           py::arg("theta_ref") = std::nan(""), py::arg("u") = std::nan(""),
           "The frame as an (height, width, 3) uint8 RGB array, row 0 at the top.");

  m.def("render_frames", &render_frames, py::arg("runs"), py::arg("width") = 640, py::arg("height") = 480,
        py::arg("fps") = 30.0, py::arg("t0") = py::none(), py::arg("t1") = py::none(), py::arg("speed") = 1.0,
        py::arg("layout") = "overlay", py::arg("camera") = "follow", py::arg("camera_x") = 0.0,
        py::arg("msaa") = 4,
        "The frames of `cartpole render` as an (N, height, width, 3) uint8 array, for matplotlib or imageio.\n"
        "runs: a Result, a run folder's path, or a list of them (several: one overlay or tiles).\n"
        "Frame k shows trajectory time t0 + k * speed / fps; bad options raise ValueError with the\n"
        "CLI's message; more than 2 GiB of frames is refused.");
  m.def("render_video", &render_video, py::arg("runs"), py::arg("out_dir"), py::arg("width") = 1280,
        py::arg("height") = 720, py::arg("fps") = 60.0, py::arg("t0") = py::none(), py::arg("t1") = py::none(),
        py::arg("speed") = 1.0, py::arg("layout") = "overlay", py::arg("camera") = "follow",
        py::arg("camera_x") = 0.0, py::arg("msaa") = 4, py::arg("crf") = 18, py::arg("frames") = false,
        py::arg("ffmpeg") = "ffmpeg",
        "`cartpole render RUN... --out out_dir`: out_dir/video.mp4 (H.264, needs ffmpeg) and, with\n"
        "frames=True, out_dir/frames/frame_000001.png ... Returns {'video', 'frames_dir', 'frames', 't0', 't1'}.");
}

}  // namespace cartpole::python
