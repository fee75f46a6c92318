#pragma once
// Lumped disturbance Delta(x, t) in theta_ddot units [rad/s^2].
//
//   paper:    Delta = 0.01 sin(10 x1) + 0.05 cos(x2) + 0.25 sin(t)
//                     + rand_scale * rand(1)                         (33)
//             rand(1) is a uniform [0, 1) sample drawn at the start of each
//             control period and held over it.
//   zero:     Delta = 0
//   constant: Delta = value
//   sine:     Delta = amplitude sin(omega t)
//
// Randomness: std::mt19937_64 (its output sequence is fixed by the C++
// standard) mapped to [0, 1) by taking its top 53 bits, so the same seed gives
// the same samples with any standard library. std::uniform_real_distribution
// is not used: its algorithm is implementation-defined.

#include <cstdint>
#include <random>

namespace cartpole {

enum class DisturbanceKind { kPaper, kZero, kConstant, kSine };

struct DisturbanceParams {
  DisturbanceKind kind = DisturbanceKind::kPaper;
  std::uint64_t seed = 0;   // seed of rand(1)
  double rand_scale = 1.0;  // paper: weight of rand(1) [rad/s^2]
  double value = 0.0;       // constant [rad/s^2]
  double amplitude = 0.5;   // sine [rad/s^2]
  double omega = 1.0;       // sine [rad/s]
};

// Uniform [0, 1) with 53 random bits from one mt19937_64 draw.
[[nodiscard]] double uniform01(std::mt19937_64& engine);

class Disturbance {
 public:
  explicit Disturbance(const DisturbanceParams& params);
  // Draws the per-period random sample (eq. 33's rand(1)).
  void begin_control_period();
  // Delta(x, t) [rad/s^2] at pole angle theta [rad], rate theta_dot [rad/s].
  [[nodiscard]] double evaluate(double theta, double theta_dot, double t) const;

 private:
  DisturbanceParams params_;
  std::mt19937_64 engine_;
  double held_sample_ = 0.0;
};

}  // namespace cartpole
