#pragma once
// Frame sampling: which trajectory time each output frame shows, and the
// state at that time.
//
//   frame k (k = 0 .. count-1) shows trajectory time t_k = t0 + k * speed / fps,
//   count = floor((t1 - t0) * fps / speed) + 1,
//
// so a video played at fps shows the window at `speed` times real time.
// Between logged rows the state is interpolated linearly in t; outside the
// logged time it holds the first/last row.

#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "cartpole/render/render_options.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

struct FrameClock {
  double t0 = 0.0;    // trajectory time of frame 0 [s]
  double step = 0.0;  // trajectory time between frames, speed / fps [s]
  std::size_t count = 0;  // number of frames

  [[nodiscard]] double time(std::size_t k) const { return t0 + static_cast<double>(k) * step; }
};

// Builds the clock for the options' window; the default window is
// [data_t0, data_t1]. Throws InputError for an empty window, one outside
// [data_t0, data_t1], or one that would need more than kMaxFrames frames.
[[nodiscard]] FrameClock make_frame_clock(const RenderOptions& options, double data_t0,
                                          double data_t1);

// Most bending joints a pose holds: truth.pole_segments is at most 32.
inline constexpr std::size_t kMaxPoleBends = 31;

// The state of one run at one frame time.
struct RunPose {
  double x = 0.0;          // cart position [m] (0 when not logged)
  double x_dot = 0.0;      // cart velocity [m/s] (0 when not logged)
  double theta = 0.0;      // pole angle from upright, CCW positive [rad]
  double theta_ref = 0.0;  // reference [rad]; NaN when not logged
  double u = 0.0;          // applied force [N]; NaN when not logged
  bool ended = false;      // the frame time is after the run's last row
  // A flexible pole's bending joints, pivot outwards: each segment turns by
  // bend[i] from the one before it (bending_column_name) [rad].
  std::array<double, kMaxPoleBends> bend{};
  std::size_t bends = 0;   // joints in bend (0: a rigid pole)
};

// The trajectory's bending columns bend_1, bend_2, ... while they follow on
// (at most kMaxPoleBends).
[[nodiscard]] std::vector<std::size_t> bending_columns(const Trajectory& trajectory);

// Interpolates the trajectory (t strictly increasing, at least one row) at t [s].
// With `bends` (bending_columns), the pose has those joints' angles too.
[[nodiscard]] RunPose sample_pose(const Trajectory& trajectory, double t,
                                  std::span<const std::size_t> bends = {});

}  // namespace cartpole
