#include "validate_engine_truth.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cartpole/model/flexible_pole.h"
#include "cartpole/plant/bullet_plant.h"

namespace cartpole {

namespace {

// Holds a joint with a stiction motor that nothing in these checks can
// overcome [N or N m].
constexpr double kClamp = 1e9;

}  // namespace

std::string check_label(const char* format, double v) {
  char text[128];
  std::snprintf(text, sizeof text, format, v);
  return text;
}

void UpwardCrossings::add(long k, double value, double dt) {
  if (previous_ < 0.0 && value >= 0.0) {
    const double t = (static_cast<double>(k) + previous_ / (previous_ - value)) * dt;
    if (first_ < 0.0) first_ = t;
    last_ = t;
    ++count_;
  }
  previous_ = value;
}

double UpwardCrossings::mean_period() const { return count_ > 1 ? (last_ - first_) / (count_ - 1) : 0.0; }

// Bumpers against Newton's impact law: a cart coasting at v0 into the stop
// (pole hanging at rest, so nothing else pushes) leaves it at e v0, for
// e = 0, 1/2, 1; then pushed into the stop by a steady force it stays within
// 1 mm of it (bouncing, then resting against it).
void add_end_stop_checks(const CartPoleParams& truth, double dt, ValidationReport& report) {
  const double pi = std::numbers::pi;
  constexpr double kHalfLength = 0.2;  // [m]
  constexpr double kSpeed = 0.5;       // [m/s]
  for (double e : {0.0, 0.5, 1.0}) {
    EngineTruth stops;
    stops.end_stop_half_length = kHalfLength;
    stops.restitution = e;
    BulletPlant plant(truth, Friction{}, BulletIntegrator::kRk4, stops);
    plant.reset({0.0, kSpeed, pi, 0.0});
    double before = kSpeed, after = kSpeed, beyond = 0.0;
    const long steps = std::llround((2.0 * kHalfLength / kSpeed) / dt);
    for (long k = 0; k < steps && plant.impacts().count == 0; ++k) {
      before = plant.state().x_dot;
      plant.step({0.0, 0.0}, dt);
      after = plant.state().x_dot;
    }
    const bool one_impact = plant.impacts().count == 1;
    // Then pushed into the stop for a second (it bounces, less each time,
    // and rests against it).
    const double push = 0.5 * truth.total_mass() * truth.gravity;
    for (long k = 0; k < std::llround(1.0 / dt); ++k) {
      plant.step({push, 0.0}, dt);
      beyond = std::max(beyond, std::abs(plant.state().x) - kHalfLength);
    }
    report.checks.push_back({check_label("bumper, restitution %.1f: rebound speed vs e v0 (first impact)", e),
                             one_impact ? std::abs(-after - e * before) / kSpeed : 1.0, 1e-9, "relative"});
    report.checks.push_back({check_label("bumper, restitution %.1f, then pushed by 0.5 (m_c+m_p) g: max abs x - half_length", e),
                             beyond, 1e-3, "m"});
  }
}

// The flexible pole: its first bending frequency measured in the engine
// (pivot and cart clamped by stiction, no gravity, every joint bent by 0.01
// rad, the faster modes left to decay for a second) against the one asked
// for; and, unclamped with gravity, its swing approaches the rigid pole's as
// the stiffness grows.
void add_flexible_pole_checks(const CartPoleParams& truth, double dt, double duration, ValidationReport& report) {
  constexpr int kSegments = 3;
  constexpr double kDamping = 0.02;
  CartPoleParams weightless = truth;
  weightless.gravity = 0.0;
  EngineTruth flex;
  flex.pole_segments = kSegments;
  flex.pole_damping_ratio = kDamping;
  flex.pole_bending_hz =
      std::min(10.0, 0.5 * max_bending_hz({truth.pole_mass, truth.pole_length, 0.0}, kSegments, kDamping, dt));
  flex.cart_coulomb = flex.cart_static = kClamp;
  flex.pivot_coulomb = kClamp;
  BulletPlant clamped(weightless, Friction{}, BulletIntegrator::kRk4, flex);
  clamped.reset({0.0, 0.0, 0.0, 0.0});
  for (int joint = 0; joint + 1 < kSegments; ++joint) clamped.set_bending_angle(joint, 0.01);
  for (long k = 0; k < std::llround(1.0 / dt); ++k) clamped.step({0.0, 0.0}, dt);
  UpwardCrossings crossings(clamped.bending_angle(kSegments - 2));
  const double window = std::max(duration, 20.0 / flex.pole_bending_hz);
  for (long k = 0; k < std::llround(window / dt); ++k) {
    clamped.step({0.0, 0.0}, dt);
    crossings.add(k, clamped.bending_angle(kSegments - 2), dt);
  }
  const double measured_hz = crossings.mean_period() > 0.0 ? 1.0 / crossings.mean_period() : 0.0;
  report.checks.push_back({check_label("flexible pole, 3 segments, pivot clamped: first mode vs pole_bending_hz = %.2f Hz",
                                 flex.pole_bending_hz),
                           std::abs(measured_hz - flex.pole_bending_hz) / flex.pole_bending_hz, 0.03, "relative"});

  BulletPlant rigid(truth, Friction{}, BulletIntegrator::kRk4);
  const CartPoleState start{0.0, 0.0, 0.3, 0.0};
  double previous_gap = 0.0, first_gap = 0.0, last_gap = 0.0;
  bool shrinking = true;
  for (double hz : {5.0, 10.0, 20.0, 40.0}) {
    EngineTruth bending;
    bending.pole_segments = 2;
    bending.pole_bending_hz = hz;
    BulletPlant flexible(truth, Friction{}, BulletIntegrator::kRk4, bending);
    last_gap = compare_plants(flexible, rigid, start, dt, std::min(duration, 5.0), [](double) { return 0.0; }).theta;
    if (hz == 5.0) first_gap = last_gap;
    shrinking = shrinking && (hz == 5.0 || last_gap < previous_gap);
    previous_gap = last_gap;
  }
  report.checks.push_back({"flexible pole, 2 segments, swing from 0.3: theta gap to rigid, 40 Hz / 5 Hz",
                           shrinking ? last_gap / first_gap : 1.0, 1.0 / 16.0, "ratio"});
}

// Pole-rail contact: cart clamped, the pole falls from near upright onto the
// rail pivot_height below the pivot and rests where its tip's capsule
// touches the rail's top: 2l cos(theta) = -(pivot_height - radius).
void add_pole_contact_check(const CartPoleParams& truth, double dt, ValidationReport& report) {
  EngineTruth contact;
  contact.pole_contact = true;
  contact.pivot_height = 0.4 * truth.pole_length;
  contact.cart_coulomb = contact.cart_static = kClamp;
  BulletPlant plant(truth, Friction{}, BulletIntegrator::kRk4, contact);
  plant.reset({0.0, 0.0, 0.05, 0.0});
  double deepest = 0.0;
  for (long k = 0; k < std::llround(3.0 / dt); ++k) {
    plant.step({0.0, 0.0}, dt);
    deepest = std::max(deepest, plant.state().theta);
  }
  const double rest =
      std::acos(-(contact.pivot_height - BulletPlant::kPoleRadius) / truth.pole_length);
  report.checks.push_back({check_label("pole falls onto the rail: resting theta vs %.4f rad", rest),
                           std::abs(plant.state().theta - rest), 2e-3, "rad"});
  report.checks.push_back({"pole falls onto the rail: deepest theta past the resting angle",
                           std::max(0.0, deepest - rest), 0.02, "rad"});
}

}  // namespace cartpole
