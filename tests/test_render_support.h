#pragma once
// Helpers for the render tests: temporary folders, tiny trajectories and run
// folders written by hand, and pixel measurements (objects found by colour).

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>

#include "cartpole/render/image.h"
#include "cartpole/render/scene.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole::test {

// A fresh folder under the system temp dir, removed with its contents.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

struct StateSpec {
  double x = 0.0;      // [m]
  double x_dot = 0.0;  // [m/s]
  double theta = 0.0;  // [rad]
  double theta_ref = std::numeric_limits<double>::quiet_NaN();  // [rad]
  double u = 0.0;      // [N]
};

// Rows at t = 0, dt, ..., duration holding one state (x advances by x_dot t).
[[nodiscard]] Trajectory constant_trajectory(const StateSpec& state, double duration = 1.0,
                                             double dt = 0.01);
// A run folder: trajectory.csv, summary.json and, if given, scenario.toml
// with truth.pole_length.
void write_run_dir(const std::string& dir, const Trajectory& trajectory,
                   const std::string& controller = "aftsmc_do",
                   const std::string& plant = "exact",
                   std::optional<double> pole_length = std::nullopt);

// One run, given pole length, no MSAA unless asked.
[[nodiscard]] SceneSetup one_run_setup(int width, int height, double pole_length,
                                       CameraMode camera = CameraMode::kFollow,
                                       double fixed_camera_x = 0.0, int msaa = 4);
[[nodiscard]] RunPose pose_of(const StateSpec& state);

using PixelTest = std::function<bool(const std::uint8_t* rgb)>;
[[nodiscard]] bool is_pole_pixel(const std::uint8_t* rgb);  // the solid pole's orange
[[nodiscard]] bool is_cart_pixel(const std::uint8_t* rgb);  // the cart's slate blue

struct Blob {
  std::size_t count = 0;
  double mean_col = 0.0;  // [px], pixel centres at integer + 0.5
  double mean_row = 0.0;  // [px], 0 = top
  double axis_col = 0.0;  // unit major axis (principal component)
  double axis_row = 0.0;
  int min_col = 0, max_col = -1, min_row = 0, max_row = -1;
};
// Pixels passing `test` inside columns [col0, col1) and rows [row0, row1).
[[nodiscard]] Blob find_blob(const Image& image, const PixelTest& test, int col0 = 0,
                             int col1 = -1, int row0 = 0, int row1 = -1);
// Pixels that differ between two images of the same size.
[[nodiscard]] Blob changed_pixels(const Image& a, const Image& b);

// The screen angle of a pole blob, in the project's convention (0 = up,
// positive = tip to the left) [rad]. The pivot is at column pivot_col; the
// axis' sign is chosen so that it points from the pivot to the blob.
[[nodiscard]] double pole_angle(const Blob& blob, double pivot_col);

}  // namespace cartpole::test
