#include "test_render_support.h"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <random>

#include <unistd.h>

#include "cartpole/base/atomic_file.h"

// Mesa's OSMesa keeps a few hundred bytes per destroyed context (seen with
// LeakSanitizer: allocations inside libOSMesa and OSMesaMakeCurrent, one set
// per context, none per frame). Not ours to fix; LSan reads this hook.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace cartpole::test {

namespace fs = std::filesystem;

TempDir::TempDir() {
  std::random_device rd;
  const fs::path base = fs::temp_directory_path();
  for (;;) {
    const fs::path p = base / ("cartpole_render_test_" + std::to_string(getpid()) + "_" +
                               std::to_string(rd()));
    if (fs::create_directory(p)) {
      path_ = p.string();
      return;
    }
  }
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

Trajectory constant_trajectory(const StateSpec& s, double duration, double dt) {
  Trajectory tr;
  const auto n = static_cast<std::size_t>(std::llround(duration / dt));
  tr.reserve(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) * dt;
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kT, t);
    tr.set(r, Column::kX, s.x + s.x_dot * t);
    tr.set(r, Column::kXDot, s.x_dot);
    tr.set(r, Column::kTheta, s.theta);
    tr.set(r, Column::kThetaRef, s.theta_ref);
    tr.set(r, Column::kU, s.u);
  }
  return tr;
}

void write_run_dir(const std::string& dir, const Trajectory& trajectory,
                   const std::string& controller, const std::string& plant,
                   std::optional<double> pole_length) {
  fs::create_directories(dir);
  std::string csv;
  write_trajectory_csv(trajectory, csv);
  write_file_atomically(dir + "/trajectory.csv", csv);
  write_file_atomically(dir + "/summary.json", "{\"status\": \"ok\", \"controller\": \"" +
                                                   controller + "\", \"plant\": \"" + plant +
                                                   "\"}\n");
  if (pole_length) {
    write_file_atomically(dir + "/scenario.toml",
                          "[truth]\npole_length = " + std::to_string(*pole_length) + "\n");
  }
}

SceneSetup one_run_setup(int width, int height, double pole_length, CameraMode camera,
                         double fixed_camera_x, int msaa) {
  SceneSetup setup;
  setup.width = width;
  setup.height = height;
  setup.msaa_samples = msaa;
  setup.camera = camera;
  setup.fixed_camera_x = fixed_camera_x;
  RunStyle style;
  style.title = "AFTSMC-DO";
  style.subtitle = "exact";
  style.pole_length = pole_length;
  style.colour = run_colour(0);
  style.t_end = 10.0;
  setup.runs.push_back(style);
  return setup;
}

RunPose pose_of(const StateSpec& s) {
  RunPose p;
  p.x = s.x;
  p.x_dot = s.x_dot;
  p.theta = s.theta;
  p.theta_ref = s.theta_ref;
  p.u = s.u;
  return p;
}

bool is_pole_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return r > 60 && 2 * r > 3 * g && g > 2 * b;
}

bool is_cart_pixel(const std::uint8_t* p) {
  const int r = p[0], g = p[1], b = p[2];
  return b > 40 && r < 110 && 2 * b > 3 * r && 10 * b > 13 * g && 100 * g < 62 * b;
}

Blob find_blob(const Image& image, const PixelTest& test, int col0, int col1, int row0,
               int row1) {
  if (col1 < 0) col1 = image.width;
  if (row1 < 0) row1 = image.height;
  Blob b;
  double sc = 0, sr = 0, scc = 0, srr = 0, scr = 0;
  b.min_col = image.width;
  b.min_row = image.height;
  for (int row = row0; row < row1; ++row) {
    for (int col = col0; col < col1; ++col) {
      if (!test(image.pixel(col, row))) continue;
      const double c = col + 0.5, r = row + 0.5;
      ++b.count;
      sc += c;
      sr += r;
      scc += c * c;
      srr += r * r;
      scr += c * r;
      b.min_col = std::min(b.min_col, col);
      b.max_col = std::max(b.max_col, col);
      b.min_row = std::min(b.min_row, row);
      b.max_row = std::max(b.max_row, row);
    }
  }
  if (b.count == 0) return b;
  const double n = static_cast<double>(b.count);
  b.mean_col = sc / n;
  b.mean_row = sr / n;
  const double cc = scc / n - b.mean_col * b.mean_col;
  const double rr = srr / n - b.mean_row * b.mean_row;
  const double cr = scr / n - b.mean_col * b.mean_row;
  const double angle = 0.5 * std::atan2(2.0 * cr, cc - rr);  // major axis from +col
  b.axis_col = std::cos(angle);
  b.axis_row = std::sin(angle);
  return b;
}

Blob changed_pixels(const Image& a, const Image& b) {
  Image mask = a;
  for (std::size_t i = 0; i < a.rgb.size(); i += 3) {
    const bool differ = std::abs(a.rgb[i] - b.rgb[i]) + std::abs(a.rgb[i + 1] - b.rgb[i + 1]) +
                            std::abs(a.rgb[i + 2] - b.rgb[i + 2]) > 24;
    mask.rgb[i] = differ ? 255 : 0;
  }
  return find_blob(mask, [](const std::uint8_t* p) { return p[0] == 255; });
}

double pole_angle(const Blob& blob, double pivot_col) {
  double dc = blob.axis_col, dr = blob.axis_row;
  const double side = blob.mean_col - pivot_col;
  if (std::fabs(dc) > 0.2) {
    if (dc * side < 0.0) dc = -dc, dr = -dr;
  } else if (dr > 0.0) {
    dc = -dc, dr = -dr;  // near upright: point up
  }
  // Tip direction on screen (right, up) = (dc, -dr) = (-sin theta, cos theta).
  return std::atan2(-dc, -dr);
}

}  // namespace cartpole::test
