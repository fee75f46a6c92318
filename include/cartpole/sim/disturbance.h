#pragma once
// Lumped disturbance Delta(x, t) in theta_ddot units [rad/s^2], as registered
// components ([disturbance] kind = "<name>", parameters in
// [disturbance.<name>]):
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
#include <functional>
#include <memory>
#include <random>
#include <string>

#include "cartpole/base/params.h"

namespace cartpole {

// Uniform [0, 1) with 53 random bits from one mt19937_64 draw.
[[nodiscard]] double uniform01(std::mt19937_64& engine);

class Disturbance {
 public:
  virtual ~Disturbance() = default;
  // Called at the start of every control period (eq. 33's rand(1) draw).
  virtual void begin_control_period() {}
  // Delta(x, t) [rad/s^2] at pole angle theta [rad], rate theta_dot [rad/s].
  [[nodiscard]] virtual double evaluate(double theta, double theta_dot, double t) const = 0;
};

struct DisturbanceEntry {
  std::string name;         // e.g. "paper"
  std::string description;  // one line
  ParamSet params;          // the defaults; describes every key of [disturbance.<name>]
  // `seed` is disturbance.seed.
  std::function<std::unique_ptr<Disturbance>(const ParamSet&, std::uint64_t seed)> make;
};

struct PaperDisturbanceParams {
  double rand_scale = 1.0;  // weight of rand(1) [rad/s^2]
};
struct ConstantDisturbanceParams {
  double value = 0.0;  // [rad/s^2]
};
struct SineDisturbanceParams {
  double amplitude = 0.5;  // [rad/s^2]
  double omega = 1.0;      // [rad/s]
};
void describe_params(PaperDisturbanceParams& p, ParamVisitor& v);
void describe_params(ConstantDisturbanceParams& p, ParamVisitor& v);
void describe_params(SineDisturbanceParams& p, ParamVisitor& v);

[[nodiscard]] DisturbanceEntry paper_disturbance_entry();
[[nodiscard]] DisturbanceEntry zero_disturbance_entry();
[[nodiscard]] DisturbanceEntry constant_disturbance_entry();
[[nodiscard]] DisturbanceEntry sine_disturbance_entry();

}  // namespace cartpole
