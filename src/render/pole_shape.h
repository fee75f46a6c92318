#pragma once
// PoleShape: the pole as a video draws it, pure arithmetic (no GL). A rigid
// pole is one segment at theta; a flexible one (truth.pole_segments = N)
// N equal segments, segment k turned from the one before by the pose's
// bend[k - 1] (docs/truth.md, Flexible pole), so segment k lies at
// theta + bend[0] + ... + bend[k - 1]. Ends are relative to the pivot, in
// the project's convention: a segment at angle a runs along (-sin a, cos a).

#include <array>
#include <cstddef>

#include "cartpole/render/frame_sampler.h"

namespace cartpole {

struct PoleShape {
  std::size_t segments = 1;
  double segment_length = 0.0;                   // [m]
  std::array<double, kMaxPoleBends + 1> angle{};  // of each segment from upright [rad]

  // Where segment k starts (k = segments: the tip), from the pivot [m].
  [[nodiscard]] double joint_x(std::size_t k) const;
  [[nodiscard]] double joint_y(std::size_t k) const;
};

// The shape of the pose's pole, of full length pole_length [m].
[[nodiscard]] PoleShape pole_shape(const RunPose& pose, double pole_length);
// A rigid pole at theta [rad].
[[nodiscard]] PoleShape rigid_pole(double theta, double pole_length);

}  // namespace cartpole
