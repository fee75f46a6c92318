#include "cartpole/sim/disturbance.h"

#include <cmath>

namespace cartpole {

double uniform01(std::mt19937_64& engine) {
  return static_cast<double>(engine() >> 11) * 0x1.0p-53;
}

namespace {

class PaperDisturbance final : public Disturbance {
 public:
  PaperDisturbance(const PaperDisturbanceParams& p, std::uint64_t seed) : p_(p), engine_(seed) {}
  void begin_control_period() override { held_sample_ = uniform01(engine_); }
  [[nodiscard]] double evaluate(double theta, double theta_dot, double t) const override {
    return 0.01 * std::sin(10.0 * theta) + 0.05 * std::cos(theta_dot) + 0.25 * std::sin(t) +
           p_.rand_scale * held_sample_;  // (33)
  }

 private:
  PaperDisturbanceParams p_;
  std::mt19937_64 engine_;
  double held_sample_ = 0.0;
};

class ZeroDisturbance final : public Disturbance {
 public:
  [[nodiscard]] double evaluate(double, double, double) const override { return 0.0; }
};

class ConstantDisturbance final : public Disturbance {
 public:
  explicit ConstantDisturbance(const ConstantDisturbanceParams& p) : p_(p) {}
  [[nodiscard]] double evaluate(double, double, double) const override { return p_.value; }

 private:
  ConstantDisturbanceParams p_;
};

class SineDisturbance final : public Disturbance {
 public:
  explicit SineDisturbance(const SineDisturbanceParams& p) : p_(p) {}
  [[nodiscard]] double evaluate(double, double, double t) const override {
    return p_.amplitude * std::sin(p_.omega * t);
  }

 private:
  SineDisturbanceParams p_;
};

}  // namespace

void describe_params(PaperDisturbanceParams& p, ParamVisitor& v) {
  v.real("rand_scale", p.rand_scale, kAnyReal, "rad/s^2, weight of rand(1) in (33)");
}

void describe_params(ConstantDisturbanceParams& p, ParamVisitor& v) {
  v.real("value", p.value, kAnyReal, "rad/s^2");
}

void describe_params(SineDisturbanceParams& p, ParamVisitor& v) {
  v.real("amplitude", p.amplitude, kAnyReal, "rad/s^2");
  v.real("omega", p.omega, kNonNegative, "rad/s");
}

DisturbanceEntry paper_disturbance_entry() {
  return {"paper", "the paper's eq. (33), rand(1) drawn once per control period",
          ParamSet(PaperDisturbanceParams{}),
          [](const ParamSet& p, std::uint64_t seed) -> std::unique_ptr<Disturbance> {
            return std::make_unique<PaperDisturbance>(p.get<PaperDisturbanceParams>(), seed);
          }};
}

DisturbanceEntry zero_disturbance_entry() {
  return {"zero", "Delta = 0", ParamSet{},
          [](const ParamSet&, std::uint64_t) -> std::unique_ptr<Disturbance> {
            return std::make_unique<ZeroDisturbance>();
          }};
}

DisturbanceEntry constant_disturbance_entry() {
  return {"constant", "Delta = value", ParamSet(ConstantDisturbanceParams{}),
          [](const ParamSet& p, std::uint64_t) -> std::unique_ptr<Disturbance> {
            return std::make_unique<ConstantDisturbance>(p.get<ConstantDisturbanceParams>());
          }};
}

DisturbanceEntry sine_disturbance_entry() {
  return {"sine", "Delta = amplitude sin(omega t)", ParamSet(SineDisturbanceParams{}),
          [](const ParamSet& p, std::uint64_t) -> std::unique_ptr<Disturbance> {
            return std::make_unique<SineDisturbance>(p.get<SineDisturbanceParams>());
          }};
}

}  // namespace cartpole
