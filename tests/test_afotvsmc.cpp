// AFOTVSMC: lambda(t) of (4) and the surface (3).
#include <array>
#include <cmath>

#include <gtest/gtest.h>

#include "cartpole/control/afotvsmc.h"

namespace cartpole {
namespace {

TEST(Afotvsmc, LambdaMeetsItsBoundaryConditions) {
  const double t_f = 1.3, e1 = -1.45, e2 = -0.2;
  const Lambda l0 = afotvsmc_lambda(0.0, t_f, e1, e2);
  EXPECT_NEAR(l0.value, -e1, 1e-15);
  EXPECT_NEAR(l0.rate, -e2, 1e-14);
  const Lambda near_end = afotvsmc_lambda(t_f * (1 - 1e-9), t_f, e1, e2);
  EXPECT_NEAR(near_end.value, 0.0, 1e-12);
  EXPECT_NEAR(near_end.rate, 0.0, 1e-12);
  EXPECT_NEAR(near_end.accel, 0.0, 1e-7);
  const Lambda after = afotvsmc_lambda(2.0, t_f, e1, e2);
  EXPECT_EQ(after.value, 0.0);
  EXPECT_EQ(after.rate, 0.0);
  EXPECT_EQ(after.accel, 0.0);
}

TEST(Afotvsmc, LambdaDerivativesAreConsistent) {
  const double t_f = 1.0, e1 = 0.7, e2 = 1.5, h = 1e-6;
  for (double t : {0.1, 0.4, 0.8}) {
    const Lambda l = afotvsmc_lambda(t, t_f, e1, e2);
    const double rate = (afotvsmc_lambda(t + h, t_f, e1, e2).value - afotvsmc_lambda(t - h, t_f, e1, e2).value) / (2 * h);
    const double accel = (afotvsmc_lambda(t + h, t_f, e1, e2).rate - afotvsmc_lambda(t - h, t_f, e1, e2).rate) / (2 * h);
    EXPECT_NEAR(l.rate, rate, 1e-7);
    EXPECT_NEAR(l.accel, accel, 1e-6);
  }
  // By hand at t = t_f / 2: (1/2)^3 (A + B / 2), A = -0.7, B = 3A - e2 = -3.6.
  EXPECT_NEAR(afotvsmc_lambda(0.5, 1.0, e1, e2).value, 0.125 * (-0.7 - 1.8), 1e-15);
}

TEST(Afotvsmc, SurfaceStartsAtZero) {
  const AfotvsmcParams p;
  AfotvsmcController c(p, NominalModel(NominalKind::kPaper, CartPoleParams{}));
  const Observation obs{0.0, 0.0, 0.0, 0.3, -0.2};
  const ReferenceSample ref{1.75, 0.0, -3.0};
  c.reset(obs, ref);
  (void)c.update(obs, ref, 1e-3);
  std::array<double, 3> tel{};
  c.telemetry(tel);
  ASSERT_EQ(c.signals()[0].name, "s");
  EXPECT_NEAR(tel[0], 0.0, 1e-14);  // no reaching phase
}

}  // namespace
}  // namespace cartpole
