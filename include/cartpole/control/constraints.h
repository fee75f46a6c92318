#pragma once
// The scenario's [constraints]: bounds a controller should respect, as
// magnitudes (0 = none). The run reports each violation (sim/constraint_monitor.h);
// a controller reads them from its ControllerContext (an MPC or a
// barrier-function design needs them). They stop nothing: the track's
// length and sim.max_abs_u are what end a run.

#include <array>
#include <cstddef>

namespace cartpole {

enum class Bound : std::size_t { kX, kXDot, kTheta, kThetaDot, kU, kDu, kCount };

inline constexpr std::size_t kBoundCount = static_cast<std::size_t>(Bound::kCount);

struct BoundInfo {
  Bound bound;
  const char* key;   // constraints.<key>
  const char* unit;
  const char* what;  // the magnitude it bounds
};

// In Bound order.
inline constexpr std::array<BoundInfo, kBoundCount> kBounds = {{
    {Bound::kX, "x_max", "m", "|x|"},
    {Bound::kXDot, "x_dot_max", "m/s", "|x_dot|"},
    {Bound::kTheta, "theta_max", "rad", "|theta| wrapped to (-pi, pi]"},
    {Bound::kThetaDot, "theta_dot_max", "rad/s", "|theta_dot|"},
    {Bound::kU, "u_max", "N", "|u| applied"},
    {Bound::kDu, "du_max", "N/s", "|u_k - u_k-1| / T, applied"},
}};

struct Constraints {
  std::array<double, kBoundCount> max{};  // 0 = no bound
  [[nodiscard]] double operator[](Bound b) const { return max[static_cast<std::size_t>(b)]; }
  [[nodiscard]] double& operator[](Bound b) { return max[static_cast<std::size_t>(b)]; }
  [[nodiscard]] bool any() const {
    for (double m : max) {
      if (m > 0.0) return true;
    }
    return false;
  }
};

}  // namespace cartpole
