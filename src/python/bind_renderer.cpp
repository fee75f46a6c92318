// Renderer: one frame of the OSMesa scene from a pose, as an (H, W, 3) uint8 array.
#include <cmath>
#include <memory>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cartpole/render/renderer.h"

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
}

}  // namespace cartpole::python
