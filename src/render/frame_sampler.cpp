#include "cartpole/render/frame_sampler.h"

#include <algorithm>
#include <optional>
#include <cmath>

#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole {

namespace {

// "[a, b] s"
std::string interval(double a, double b) {
  std::string s = "[";
  s += format_number(a);
  s += ", ";
  s += format_number(b);
  s += "] s";
  return s;
}

}  // namespace

FrameClock make_frame_clock(const RenderOptions& options, double data_t0, double data_t1) {
  const double t0 = options.t0.value_or(data_t0);
  const double t1 = options.t1.value_or(data_t1);
  const std::string window = "--t0/--t1: the window " + interval(t0, t1);
  const std::string data = interval(data_t0, data_t1);
  if (!(t0 < t1)) {
    throw InputError(window + " is empty; need t0 < t1 (the trajectory covers " + data + ")");
  }
  if (t1 < data_t0 || t0 > data_t1) {
    throw InputError(window + " lies outside the trajectory's " + data);
  }
  FrameClock clock;
  clock.t0 = t0;
  clock.step = options.speed / options.fps;
  // 1e-9 absorbs rounding so that a window of exactly n steps gives n + 1 frames.
  const double frames = std::floor((t1 - t0) / clock.step + 1e-9) + 1.0;
  if (frames > kMaxFrames) {
    std::string message = window;
    message += " at " + format_number(options.fps) + " frames/s and --speed ";
    message += format_number(options.speed) + " needs " + format_number(frames);
    message += " frames; at most " + format_number(kMaxFrames) + " are allowed";
    throw InputError(message);
  }
  clock.count = static_cast<std::size_t>(frames);
  return clock;
}

namespace {

double lerp(double a, double b, double w) { return a + (b - a) * w; }

}  // namespace

std::vector<std::size_t> bending_columns(const Trajectory& trajectory) {
  std::vector<std::size_t> columns;
  while (columns.size() < kMaxPoleBends) {
    const std::optional<std::size_t> column = trajectory.find(bending_column_name(columns.size()));
    if (!column) break;
    columns.push_back(*column);
  }
  return columns;
}

RunPose sample_pose(const Trajectory& trajectory, double t, std::span<const std::size_t> bends) {
  const auto& times = trajectory.column(Column::kT);
  const std::size_t n = times.size();
  // Rows i, i + 1 bracket t; w is the weight of row i + 1.
  std::size_t i = 0;
  double w = 0.0;
  if (n >= 2 && t > times.front()) {
    if (t >= times.back()) {
      i = n - 2;
      w = 1.0;
    } else {
      const auto upper = std::upper_bound(times.begin(), times.end(), t);
      i = static_cast<std::size_t>(upper - times.begin()) - 1;
      w = (t - times[i]) / (times[i + 1] - times[i]);
    }
  }
  const std::size_t j = n >= 2 ? i + 1 : i;
  const auto value = [&](Column c) { return lerp(trajectory.get(i, c), trajectory.get(j, c), w); };

  RunPose pose;
  pose.x = value(Column::kX);
  if (!std::isfinite(pose.x)) pose.x = 0.0;
  pose.x_dot = value(Column::kXDot);
  if (!std::isfinite(pose.x_dot)) pose.x_dot = 0.0;
  pose.theta = value(Column::kTheta);
  pose.theta_ref = value(Column::kThetaRef);
  pose.u = value(Column::kU);
  pose.ended = t > times.back();
  pose.bends = std::min(bends.size(), kMaxPoleBends);
  for (std::size_t b = 0; b < pose.bends; ++b) {
    const auto column = trajectory.column(bends[b]);
    pose.bend[b] = lerp(column[i], column[j], w);
    if (!std::isfinite(pose.bend[b])) pose.bend[b] = 0.0;
  }
  return pose;
}

}  // namespace cartpole
