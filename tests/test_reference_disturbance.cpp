// Reference (34) and disturbance (33) against hand-computed values.
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"

namespace cartpole {
namespace {

// Each reference is reached through its registry entry, as the loop does.
ReferenceSample sample(const ReferenceEntry& entry, const ParamSet& params, double t) {
  return entry.make(params)->evaluate(t);
}
ReferenceSample paper_at(double t) {
  static const ReferenceEntry entry = paper_reference_entry();
  return sample(entry, entry.params, t);
}

TEST(Reference, PaperReferenceAndDerivativesByHand) {
  const ReferenceSample r0 = paper_at(0.0);
  EXPECT_DOUBLE_EQ(r0.value, 1.75);  // 1 + 1 - 0.25
  EXPECT_DOUBLE_EQ(r0.rate, 0.0);    // -1 + 1
  EXPECT_DOUBLE_EQ(r0.accel, -3.0);  // 1 - 4
  const ReferenceSample r1 = paper_at(1.0);
  EXPECT_NEAR(r1.value, 1.0 + 0.36787944117144233 - 0.25 * 0.018315638888734179, 1e-15);
  EXPECT_NEAR(r1.rate, -0.36787944117144233 + 0.018315638888734179, 1e-15);
  EXPECT_NEAR(r1.accel, 0.36787944117144233 - 4 * 0.018315638888734179, 1e-15);
  // The rate is the derivative of the value (central difference).
  for (double t : {0.2, 0.5, 3.0}) {
    const double h = 1e-6;
    const double numeric = (paper_at(t + h).value - paper_at(t - h).value) / (2 * h);
    EXPECT_NEAR(paper_at(t).rate, numeric, 1e-8);
    const double numeric2 = (paper_at(t + h).rate - paper_at(t - h).rate) / (2 * h);
    EXPECT_NEAR(paper_at(t).accel, numeric2, 1e-8);
  }
}

TEST(Reference, PaperReferenceCrossesHalfPiNearHalfASecond) {
  EXPECT_GT(paper_at(0.49).value, M_PI / 2);
  EXPECT_LT(paper_at(0.52).value, M_PI / 2);
}

TEST(Reference, ConstantStepAndSine) {
  const ReferenceEntry constant = constant_reference_entry();
  EXPECT_DOUBLE_EQ(sample(constant, ParamSet(ConstantReferenceParams{0.4}), 7.0).value, 0.4);
  const ReferenceEntry step = step_reference_entry();
  const StepReferenceParams sp;
  EXPECT_DOUBLE_EQ(sample(step, ParamSet(sp), 0.99).value, sp.before);
  EXPECT_DOUBLE_EQ(sample(step, ParamSet(sp), 1.0).value, sp.after);
  const ReferenceEntry sine = sine_reference_entry();
  const ReferenceSample r = sample(sine, ParamSet(SineReferenceParams{0.1, 0.2, 3.0}), 0.5);
  EXPECT_NEAR(r.value, 0.1 + 0.2 * std::sin(1.5), 1e-15);
  EXPECT_NEAR(r.rate, 0.6 * std::cos(1.5), 1e-15);
  EXPECT_NEAR(r.accel, -1.8 * std::sin(1.5), 1e-15);
}

TEST(Disturbance, PaperFormulaWithoutRandomPartByHand) {
  const std::unique_ptr<Disturbance> paper =
      paper_disturbance_entry().make(ParamSet(PaperDisturbanceParams{0.0}), 0);
  Disturbance& d = *paper;
  d.begin_control_period();
  // 0.01 sin(10 * 0.2) + 0.05 cos(-1.5) + 0.25 sin(2)
  EXPECT_NEAR(d.evaluate(0.2, -1.5, 2.0),
              0.01 * 0.90929742682568171 + 0.05 * 0.070737201667702906 + 0.25 * 0.90929742682568171,
              1e-15);
}

TEST(Disturbance, RandomPartIsHeldOverAPeriodInUnitIntervalAndSeeded) {
  const DisturbanceEntry entry = paper_disturbance_entry();
  const std::unique_ptr<Disturbance> pa = entry.make(entry.params, 42), pb = entry.make(entry.params, 42);
  const std::unique_ptr<Disturbance> pc = entry.make(entry.params, 43);
  Disturbance &a = *pa, &b = *pb, &c = *pc;
  double sum = 0.0;
  bool differs = false;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    a.begin_control_period();
    b.begin_control_period();
    c.begin_control_period();
    const double base = 0.01 * std::sin(0.0) + 0.05 + 0.0;
    const double r = a.evaluate(0.0, 0.0, 0.0) - base;
    EXPECT_EQ(a.evaluate(0.0, 0.0, 0.0), a.evaluate(0.0, 0.0, 0.0));  // held
    EXPECT_EQ(a.evaluate(0.0, 0.0, 0.0), b.evaluate(0.0, 0.0, 0.0));  // same seed
    differs = differs || a.evaluate(0, 0, 0) != c.evaluate(0, 0, 0);
    ASSERT_GE(r, -1e-15);
    ASSERT_LT(r, 1.0);
    sum += r;
  }
  EXPECT_TRUE(differs);
  EXPECT_NEAR(sum / n, 0.5, 0.01);  // mean of U[0, 1): 3 sigma = 0.006
}

TEST(Disturbance, Uniform01IsTheTop53BitsOfMt19937_64) {
  // The standard fixes mt19937_64's sequence: the 10000th output of a
  // default-seeded engine is 9981545732273789042 (C++ [rand.predef]).
  std::mt19937_64 engine;
  engine.discard(9999);
  std::mt19937_64 copy = engine;
  EXPECT_EQ(copy(), 9981545732273789042ULL);
  EXPECT_EQ(uniform01(engine), static_cast<double>(9981545732273789042ULL >> 11) * 0x1.0p-53);
}

}  // namespace
}  // namespace cartpole
