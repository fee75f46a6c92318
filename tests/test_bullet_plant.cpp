// BulletPlant against the exact equations, and the Bullet behaviours it
// relies on, each pinned down by an experiment on a raw btMultiBody.
//
// Every test prints the numbers it judges. "Raw" tests build the same
// cart-pole by hand with Bullet's defaults left as they are, to show what each
// default does and that BulletPlant's settings are needed.
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <new>
#include <stdexcept>
#include <vector>

#include <Eigen/LU>
#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <LinearMath/btAlignedAllocator.h>
#include <gtest/gtest.h>

#include "cartpole/model/exact_model.h"
#include "cartpole/model/nominal_model.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"

// ---------------------------------------------------------------------------
// Allocation counters (test-only): every operator new in this program, and
// every allocation Bullet makes through btAlignedAlloc.
namespace {
std::atomic<long> g_new_calls{0};
std::atomic<long> g_bullet_allocs{0};

void* counting_bullet_alloc(size_t size) {
  g_bullet_allocs.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(size);
}
void counting_bullet_free(void* p) { std::free(p); }
}  // namespace

void* operator new(std::size_t size) {
  g_new_calls.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace cartpole {
namespace {

constexpr double kPi = 3.14159265358979323846;
const CartPoleParams kTruth{};  // m_c = 1 kg, m_p = 0.1 kg, 2l = 0.5 m, g = 9.81

// Free-swing starts: at rest, and with cart and pole velocities, one of them
// fast enough for full pole revolutions.
const std::vector<CartPoleState> kStarts = {
    {0.0, 0.0, 0.3, 0.0},
    {0.2, -0.5, 1.0, 2.0},
    {0.0, 1.0, 2.8, -3.0},
    {-1.0, 0.3, -0.5, 9.0},
};

// ---------------------------------------------------------------------------
// A raw Bullet cart-pole, same geometry as BulletPlant, Bullet defaults kept
// unless an option changes them.
struct RawOptions {
  bool rk4 = false;
  bool keep_damping = true;   // Bullet default 0.04 linear and angular
  bool keep_clamp = true;     // Bullet default max coordinate velocity 100
  bool can_sleep = true;
};

class RawCartPole {
 public:
  explicit RawCartPole(const RawOptions& o) : body_(2, 0.0, btVector3(0, 0, 0), true, o.can_sleep) {
    world_.setGravity(btVector3(0, 0, -kTruth.gravity));
    const double rod = kTruth.pole_inertia_com();
    body_.setupPrismatic(0, kTruth.cart_mass, btVector3(0, 0, 0), -1, btQuaternion::getIdentity(),
                         btVector3(1, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
    body_.setupRevolute(1, kTruth.pole_mass, btVector3(rod, rod, 0), 0, btQuaternion::getIdentity(),
                        btVector3(0, -1, 0), btVector3(0, 0, 0),
                        btVector3(0, 0, kTruth.half_length()), true);
    body_.finalizeMultiDof();
    if (!o.keep_damping) {
      body_.setLinearDamping(0.0);
      body_.setAngularDamping(0.0);
    }
    if (!o.keep_clamp) body_.setMaxCoordinateVelocity(std::numeric_limits<double>::infinity());
    body_.useRK4Integration(o.rk4);
    world_.addMultiBody(&body_);
  }
  ~RawCartPole() { world_.removeMultiBody(&body_); }
  RawCartPole(const RawCartPole&) = delete;
  RawCartPole& operator=(const RawCartPole&) = delete;

  void set(const CartPoleState& s) {
    body_.setJointPos(0, s.x);
    body_.setJointPos(1, s.theta);
    body_.setJointVel(0, s.x_dot);
    body_.setJointVel(1, s.theta_dot);
  }
  [[nodiscard]] CartPoleState state() const {
    return {body_.getJointPos(0), body_.getJointVel(0), body_.getJointPos(1), body_.getJointVel(1)};
  }
  btMultiBody& body() { return body_; }
  btMultiBodyDynamicsWorld& world() { return world_; }

 private:
  btDefaultCollisionConfiguration config_;
  btCollisionDispatcher dispatcher_{&config_};
  btDbvtBroadphase broadphase_;
  btMultiBodyConstraintSolver solver_;
  btMultiBodyDynamicsWorld world_{&dispatcher_, &broadphase_, &solver_, &config_};
  btMultiBody body_;
};

// ---------------------------------------------------------------------------
// Helpers.

struct Deviation {
  double theta = 0.0;  // max |theta_a - theta_b| over the run [rad]
  double x = 0.0;      // max |x_a - x_b| [m]
};

Deviation run_side_by_side(Plant& a, Plant& b, const CartPoleState& start, double dt,
                           double duration, const PlantInput& input = {}) {
  a.reset(start);
  b.reset(start);
  Deviation d;
  const long steps = std::lround(duration / dt);
  for (long i = 0; i < steps; ++i) {
    a.step(input, dt);
    b.step(input, dt);
    d.theta = std::max(d.theta, std::abs(a.state().theta - b.state().theta));
    d.x = std::max(d.x, std::abs(a.state().x - b.state().x));
  }
  return d;
}

double bullet_vs_exact_theta(BulletIntegrator integrator, const CartPoleState& start, double dt,
                             const Friction& friction = {}) {
  BulletPlant bullet(kTruth, friction, integrator);
  ExactPlant exact(kTruth, friction);
  return run_side_by_side(bullet, exact, start, dt, 10.0).theta;
}

// Max |E(t) - E(0)| / |E(0)| over a free swing of `duration` seconds.
double max_energy_drift(BulletPlant& plant, const CartPoleState& start, double dt,
                        double duration) {
  plant.reset(start);
  const double e0 = plant.model().energy(start);
  double worst = 0.0;
  const long steps = std::lround(duration / dt);
  for (long i = 0; i < steps; ++i) {
    plant.step({}, dt);
    worst = std::max(worst, std::abs(plant.model().energy(plant.state()) - e0) / std::abs(e0));
  }
  return worst;
}

// One step's theta_ddot as the engine sees it: with semi-implicit Euler the
// velocity update is exactly dt * a(q, v) at the start state.
double euler_theta_accel(BulletPlant& plant, const CartPoleState& s, const PlantInput& in,
                         double dt) {
  plant.reset(s);
  plant.step(in, dt);
  return (plant.state().theta_dot - s.theta_dot) / dt;
}

double euler_x_accel(BulletPlant& plant, const CartPoleState& s, const PlantInput& in, double dt) {
  plant.reset(s);
  plant.step(in, dt);
  return (plant.state().x_dot - s.x_dot) / dt;
}

CartPoleState semi_implicit_euler(const ExactModel& m, const CartPoleState& s, double dt) {
  const CartPoleDerivative d = m.derivative(s, {});
  const double x_dot = s.x_dot + dt * d.x_ddot;
  const double theta_dot = s.theta_dot + dt * d.theta_ddot;
  return {s.x + dt * x_dot, x_dot, s.theta + dt * theta_dot, theta_dot};
}

// ===========================================================================
// Geometry and sign convention.

TEST(BulletPlant, PoleTipFollowsTheProjectSignConvention) {
  // Tip at (x - 2l sin(theta), 0, 2l cos(theta)), world z up (cartpole_params.h).
  BulletPlant plant(kTruth, {}, BulletIntegrator::kRk4);
  for (double theta : {0.0, 0.3, -1.1, 2.5}) {
    plant.reset({0.4, 0.0, theta, 0.0});
    const Eigen::Vector3d tip = plant.pole_tip_position();
    std::printf("theta %+.2f: tip (%+.15f, %+.1e, %+.15f), expected (%+.15f, 0, %+.15f)\n", theta,
                tip.x(), tip.y(), tip.z(), 0.4 - 0.5 * std::sin(theta), 0.5 * std::cos(theta));
    EXPECT_NEAR(tip.x(), 0.4 - 0.5 * std::sin(theta), 1e-15);
    EXPECT_NEAR(tip.y(), 0.0, 1e-15);
    EXPECT_NEAR(tip.z(), 0.5 * std::cos(theta), 1e-15);
  }
  // A pole released at theta = 0.3 (tip left of the pivot) falls further
  // left: theta grows, and the cart recoils to +x.
  plant.reset({0.0, 0.0, 0.3, 0.0});
  for (int i = 0; i < 100; ++i) plant.step({}, 1e-3);
  std::printf("after 0.1 s: theta %.6f, x %.3e\n", plant.state().theta, plant.state().x);
  EXPECT_GT(plant.state().theta, 0.3);
  EXPECT_GT(plant.state().x, 0.0);
  // The tip still matches the state after stepping (caches follow the step).
  const CartPoleState s = plant.state();
  EXPECT_NEAR(plant.pole_tip_position().x(), s.x - 0.5 * std::sin(s.theta), 1e-15);
}

// ===========================================================================
// Free swing: agreement with the exact equations, energy.

TEST(BulletPlant, Rk4FreeSwingMatchesExactPlant) {
  // Bullet's RK4 (same stages as rk4_step, forces held over the step) on the
  // articulated-body algorithm vs RK4 of the Lagrangian equations: they
  // differ only by rounding.
  for (double dt : {1e-3, 5e-4}) {
    for (const CartPoleState& s : kStarts) {
      BulletPlant bullet(kTruth, {}, BulletIntegrator::kRk4);
      ExactPlant exact(kTruth, {});
      const Deviation d = run_side_by_side(bullet, exact, s, dt, 10.0);
      std::printf("RK4 dt %.0e start (%+.1f %+.1f %+.1f %+.1f): max |dtheta| %.3e rad, |dx| %.3e m\n",
                  dt, s.x, s.x_dot, s.theta, s.theta_dot, d.theta, d.x);
      EXPECT_LT(d.theta, 1e-9);
      EXPECT_LT(d.x, 1e-9);
    }
  }
}

TEST(BulletPlant, Rk4FreeSwingConservesEnergy) {
  // RK4 is not symplectic: its energy error drifts like t dt^4 (local error
  // O(dt^5) per step). Measured over 10 s at dt = 1e-3: up to 3.8e-11
  // relative, 16.0x less at dt = 5e-4 (fourth order). Bound: 1e-10 at
  // dt = 1e-3 (2.6x headroom) and the fourth-order ratio, with 1.5x and
  // 1e-13 of rounding headroom, at dt = 5e-4.
  for (const CartPoleState& s : kStarts) {
    BulletPlant plant(kTruth, {}, BulletIntegrator::kRk4);
    const double coarse = max_energy_drift(plant, s, 1e-3, 10.0);
    const double fine = max_energy_drift(plant, s, 5e-4, 10.0);
    std::printf("RK4 start theta %+.1f theta_dot %+.1f: max rel energy drift %.3e (dt 1e-3), "
                "%.3e (dt 5e-4), ratio %.1f\n",
                s.theta, s.theta_dot, coarse, fine, coarse / fine);
    EXPECT_LT(coarse, 1e-10);
    EXPECT_LT(fine, coarse / 16.0 * 1.5 + 1e-13);
  }
}

TEST(BulletPlant, EulerIsBulletsSemiImplicitEuler) {
  // Bullet's default integrator: v1 = v0 + dt a(q0, v0), then q1 = q0 + dt v1.
  // A hand-written semi-implicit Euler of the exact equations reproduces it.
  BulletPlant plant(kTruth, {}, BulletIntegrator::kEuler);
  const ExactModel model(kTruth);
  for (const CartPoleState& start : kStarts) {
    plant.reset(start);
    CartPoleState hand = start;
    double worst = 0.0;
    for (int i = 0; i < 10000; ++i) {
      plant.step({}, 1e-3);
      hand = semi_implicit_euler(model, hand, 1e-3);
      worst = std::max(worst, std::abs(plant.state().theta - hand.theta));
    }
    std::printf("Euler vs hand semi-implicit Euler, start theta %+.1f: max |dtheta| %.3e rad\n",
                start.theta, worst);
    EXPECT_LT(worst, 1e-9);
  }
  // One step from rest under a force: x moves by dt^2 a (explicit Euler would give 0).
  plant.reset({});
  plant.step({1.1, 0.0}, 1e-3);
  const double a = model.derivative({}, {1.1, 0.0}).x_ddot;
  EXPECT_NEAR(plant.state().x, 1e-6 * a, 1e-18);
}

TEST(BulletPlant, EulerErrorIsFirstOrder) {
  // Global error of a first-order method: halving dt halves the error.
  // Documented bound: max |theta_Euler - theta_exact| over 10 s < 500 rad/s * dt
  // (measured up to 394 rad/s * dt, from the start that swings near the top).
  for (const CartPoleState& s : kStarts) {
    const double coarse = bullet_vs_exact_theta(BulletIntegrator::kEuler, s, 1e-3);
    const double fine = bullet_vs_exact_theta(BulletIntegrator::kEuler, s, 5e-4);
    std::printf("Euler start theta %+.1f theta_dot %+.1f: max |dtheta| vs exact %.3e (dt 1e-3), "
                "%.3e (dt 5e-4), ratio %.3f\n",
                s.theta, s.theta_dot, coarse, fine, coarse / fine);
    EXPECT_GT(coarse / fine, 1.8);
    EXPECT_LT(coarse / fine, 2.2);
    EXPECT_LT(coarse / 1e-3, 500.0);  // error constant [rad/s]; measured up to 394
  }
}

TEST(BulletPlant, EulerEnergyErrorIsFirstOrderAndDrifts) {
  // Bullet's semi-implicit Euler updates velocities, not momenta; with the
  // configuration-dependent M(theta) that is not a symplectic method, so the
  // energy error is not bounded: it drifts, about linearly in time and in dt.
  // Measured: swings lose energy, a spinning pole gains it.
  // Bound at dt = 1e-3 over 10 s: 1.5e-2 relative (measured up to 9.4e-3).
  for (const CartPoleState& s : kStarts) {
    BulletPlant plant(kTruth, {}, BulletIntegrator::kEuler);
    const double coarse = max_energy_drift(plant, s, 1e-3, 10.0);
    const double fine = max_energy_drift(plant, s, 5e-4, 10.0);
    const double long_run = max_energy_drift(plant, s, 1e-3, 100.0);
    std::printf("Euler start theta %+.1f theta_dot %+.1f: max rel energy error %.3e (dt 1e-3, "
                "10 s), %.3e (dt 5e-4, 10 s), ratio %.2f; %.3e (dt 1e-3, 100 s)\n",
                s.theta, s.theta_dot, coarse, fine, coarse / fine, long_run);
    EXPECT_LT(coarse, 1.5e-2);
    EXPECT_GT(coarse / fine, 1.8);
    EXPECT_LT(coarse / fine, 2.3);
    EXPECT_GT(long_run, 2.0 * coarse);  // no bound: it keeps drifting
  }
  // The spinning pole gains energy.
  BulletPlant spin(kTruth, {}, BulletIntegrator::kEuler);
  const CartPoleState start = kStarts.back();
  spin.reset(start);
  for (int i = 0; i < 100000; ++i) spin.step({}, 1e-3);
  const double gain = spin.model().energy(spin.state()) / spin.model().energy(start) - 1.0;
  std::printf("Euler, spinning pole, 100 s at dt 1e-3: energy %+.3e relative\n", gain);
  EXPECT_GT(gain, 0.1);
}

// ===========================================================================
// Input gain and disturbance.

TEST(BulletPlant, InputGainInTheEngineEqualsExactModelGain) {
  // d(theta_ddot)/dF measured in the engine: two one-step runs from the same
  // state with and without F. With kEuler the velocity update is exactly
  // dt * theta_ddot, so the difference is exact up to rounding; with kRk4 it
  // is a finite difference over dt = 1e-6 s (error O(dt)).
  BulletPlant euler(kTruth, {}, BulletIntegrator::kEuler);
  BulletPlant rk4(kTruth, {}, BulletIntegrator::kRk4);
  const ExactModel model(kTruth);
  const NominalModel paper(NominalKind::kPaper, kTruth);
  constexpr double kForce = 10.0;  // [N]
  std::printf("  theta   engine(Euler)    engine(RK4)      ExactModel      paper b\n");
  for (double theta : {-1.2, -0.5, 0.0, 0.5, 1.2, 2.0}) {
    const CartPoleState s{0.1, -0.4, theta, 1.5};
    const double g_euler = (euler_theta_accel(euler, s, {kForce, 0.0}, 1e-3) -
                            euler_theta_accel(euler, s, {0.0, 0.0}, 1e-3)) / kForce;
    rk4.reset(s);
    rk4.step({kForce, 0.0}, 1e-6);
    const double with_force = rk4.state().theta_dot;
    rk4.reset(s);
    rk4.step({}, 1e-6);
    const double g_rk4 = (with_force - rk4.state().theta_dot) / 1e-6 / kForce;
    const double expected = model.input_gain(theta);
    std::printf("  %+.1f  %+.12f  %+.12f  %+.12f  %+.6f\n", theta, g_euler, g_rk4, expected,
                paper.b(theta));
    EXPECT_NEAR(g_euler, expected, 1e-10 * std::abs(expected) + 1e-12) << theta;
    EXPECT_NEAR(g_rk4, expected, 1e-5 * std::abs(expected)) << theta;
    EXPECT_EQ(std::signbit(g_euler), std::signbit(paper.b(theta))) << theta;
    if (std::abs(theta) < kPi / 2) {
      EXPECT_GT(g_euler, 0.0) << theta;
    }
  }
}

TEST(BulletPlant, PoleDisturbanceAddsExactlyDeltaToThetaAcceleration) {
  BulletPlant plant(kTruth, {}, BulletIntegrator::kEuler);
  const ExactModel model(kTruth);
  for (const CartPoleState& s : {CartPoleState{0, 0, 0, 0}, CartPoleState{0.3, 1.2, -0.9, 2.5},
                                 CartPoleState{-2, -0.7, 1.4, -4.0}, CartPoleState{0, 0, 2.9, 0.5}}) {
    for (double delta : {-3.0, 0.77, 12.0}) {
      const PlantInput with{2.0, delta};
      const PlantInput without{2.0, 0.0};
      const double added = euler_theta_accel(plant, s, with, 1e-3) -
                           euler_theta_accel(plant, s, without, 1e-3);
      // The torque that does it also pushes the cart by (M^-1)_{x theta} tau.
      const double tau = model.pole_torque_for_theta_accel(s.theta, delta);
      const double x_added = euler_x_accel(plant, s, with, 1e-3) -
                             euler_x_accel(plant, s, without, 1e-3);
      const double x_expected = model.mass_matrix(s.theta).inverse()(0, 1) * tau;
      std::printf("theta %+.1f Delta %+.2f: added theta_ddot %+.13f (error %.1e), x_ddot %+.6f "
                  "(expected %+.6f)\n",
                  s.theta, delta, added, added - delta, x_added, x_expected);
      EXPECT_NEAR(added, delta, 1e-10 * std::max(1.0, std::abs(delta)));
      EXPECT_NEAR(x_added, x_expected, 1e-10);
    }
  }
}

TEST(BulletPlant, Rk4WithForceAndDisturbanceMatchesExactPlant) {
  // Constant F and Delta for 2 s: both plants hold the disturbance torque of
  // the step's start state, so they agree to rounding again.
  for (const CartPoleState& s : kStarts) {
    BulletPlant bullet(kTruth, {}, BulletIntegrator::kRk4);
    ExactPlant exact(kTruth, {});
    const Deviation d = run_side_by_side(bullet, exact, s, 1e-3, 2.0, {-3.0, 4.0});
    std::printf("RK4 F = -3 N, Delta = 4 rad/s^2, start theta %+.1f: max |dtheta| %.3e, |dx| %.3e\n",
                s.theta, d.theta, d.x);
    EXPECT_LT(d.theta, 1e-9);
    EXPECT_LT(d.x, 1e-9);
  }
}

TEST(BulletRaw, EnginesInverseInertiaEqualsExactModel) {
  // Bullet's own joint-space M^-1 (calcAccelerationDeltasMultiDof after an
  // articulated-body pass at the state) equals ExactModel's, so scaling the
  // disturbance torque with the analytic (M^-1)_{theta theta} is the same as
  // scaling it with Bullet's.
  RawCartPole raw(RawOptions{});
  const ExactModel model(kTruth);
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  for (double theta : {-2.0, -0.7, 0.0, 0.4, 1.5}) {
    raw.set({0.0, 0.0, theta, 0.0});
    raw.body().computeAccelerationsArticulatedBodyAlgorithmMultiDof(0.0, r, v, m, false, false,
                                                                    false);
    const Eigen::Matrix2d expected = model.mass_matrix(theta).inverse();
    double worst = 0.0;
    for (int col = 0; col < 2; ++col) {
      btScalar force[8] = {0, 0, 0, 0, 0, 0, 0, 0};
      btScalar out[8] = {};
      force[6 + col] = 1.0;
      raw.body().calcAccelerationDeltasMultiDof(force, out, r, v);
      for (int row = 0; row < 2; ++row) {
        worst = std::max(worst, std::abs(out[6 + row] - expected(row, col)) /
                                    expected.cwiseAbs().maxCoeff());
      }
    }
    std::printf("theta %+.1f: Bullet M^-1 vs exact, max rel error %.2e; (M^-1)_tt = %.12f\n", theta,
                worst, expected(1, 1));
    EXPECT_LT(worst, 1e-13);
  }
}

// ===========================================================================
// Bullet defaults that corrupt a ground truth.

TEST(BulletRaw, DefaultsAreTheOnesBulletPlantTurnsOff) {
  RawCartPole raw(RawOptions{});
  std::printf("Bullet defaults: linear damping %.3f, angular damping %.3f, max coordinate "
              "velocity %.1f, can sleep %d\n",
              raw.body().getLinearDamping(), raw.body().getAngularDamping(),
              raw.body().getMaxCoordinateVelocity(), raw.body().getCanSleep());
  EXPECT_NEAR(raw.body().getLinearDamping(), 0.04, 1e-9);
  EXPECT_NEAR(raw.body().getAngularDamping(), 0.04, 1e-9);
  EXPECT_NEAR(raw.body().getMaxCoordinateVelocity(), 100.0, 1e-9);
}

TEST(BulletPlant, NoVelocityClampLargeForceTakesCartPast100MetresPerSecond) {
  // 150 N for 1 s: x_dot passes 100 m/s and still agrees with the exact plant.
  BulletPlant bullet(kTruth, {}, BulletIntegrator::kRk4);
  ExactPlant exact(kTruth, {});
  const Deviation d = run_side_by_side(bullet, exact, {}, 1e-3, 1.0, {150.0, 0.0});
  const double v = bullet.state().x_dot;
  const double v_exact = exact.state().x_dot;
  std::printf("after 1 s at 150 N: x_dot %.9f m/s (exact %.9f), |dx| %.2e, |dtheta| %.2e\n", v,
              v_exact, d.x, d.theta);
  EXPECT_GT(v, 100.0);
  EXPECT_NEAR(v, v_exact, 1e-9 * v_exact);

  // Control: Bullet's default clamp (damping off to isolate it) stops at 100.
  RawCartPole raw(RawOptions{.keep_damping = false, .keep_clamp = true});
  raw.set({});
  for (int i = 0; i < 1000; ++i) {
    raw.body().addJointTorque(0, 150.0);
    raw.world().stepSimulation(1e-3, 0, 1e-3);
  }
  std::printf("raw Bullet with the default clamp: x_dot %.9f m/s\n", raw.state().x_dot);
  EXPECT_EQ(raw.state().x_dot, 100.0);
}

TEST(BulletPlant, NoDampingFreeSlidingCartKeepsItsVelocityExactly) {
  // Pole exactly upright at rest, cart sliding at 3 m/s, no force: nothing
  // acts along x, so x_dot must stay 3 m/s to the last bit.
  BulletPlant plant(kTruth, {}, BulletIntegrator::kRk4);
  plant.reset({0.0, 3.0, 0.0, 0.0});
  for (int i = 0; i < 10000; ++i) plant.step({}, 1e-3);
  std::printf("plant after 10 s: x_dot %.17g m/s, x %.15f m, theta %.3e\n", plant.state().x_dot,
              plant.state().x, plant.state().theta);
  EXPECT_EQ(plant.state().x_dot, 3.0);
  EXPECT_EQ(plant.state().theta, 0.0);
  EXPECT_NEAR(plant.state().x, 30.0, 1e-10);

  // Control: with Bullet's default damping the cart slows down.
  RawCartPole raw(RawOptions{.keep_damping = true, .keep_clamp = false});
  raw.set({0.0, 3.0, 0.0, 0.0});
  for (int i = 0; i < 10000; ++i) raw.world().stepSimulation(1e-3, 0, 1e-3);
  std::printf("raw Bullet with default damping after 10 s: x_dot %.6f m/s\n", raw.state().x_dot);
  EXPECT_LT(raw.state().x_dot, 1.0);
}

TEST(BulletRaw, DefaultDampingDrainsFreeSwingEnergy) {
  // The same swing as Rk4FreeSwingConservesEnergy on a raw body with Bullet's
  // default damping: energy is lost at a rate no physical pendulum here has.
  RawCartPole raw(RawOptions{.rk4 = true, .keep_damping = true, .keep_clamp = false});
  const ExactModel model(kTruth);
  const CartPoleState start{0.0, 0.0, 2.8, 0.0};  // near the bottom: energy well above the minimum
  raw.set(start);
  for (int i = 0; i < 10000; ++i) raw.world().stepSimulation(1e-3, 0, 1e-3);
  const double e0 = model.energy(start);
  const double e1 = model.energy(raw.state());
  const double e_min = -kTruth.pole_mass * kTruth.gravity * kTruth.half_length();
  std::printf("raw Bullet with default damping, 10 s swing: energy above minimum %.6f J -> "
              "%.6f J\n",
              e0 - e_min, e1 - e_min);
  EXPECT_LT(e1 - e_min, 0.9 * (e0 - e_min));
}

TEST(BulletPlant, NoSleepForceMovesTheCartAfterALongRest) {
  // Rest at the upright equilibrium for 10 s (Bullet's sleep timeout is 2 s
  // below a squared speed of 0.05), then push: the cart moves at once.
  BulletPlant plant(kTruth, {}, BulletIntegrator::kEuler);
  plant.reset({});
  for (int i = 0; i < 10000; ++i) plant.step({}, 1e-3);
  plant.step({1.0, 0.0}, 1e-3);
  const double expected = 1e-3 * ExactModel(kTruth).derivative({}, {1.0, 0.0}).x_ddot;
  std::printf("after 10 s at rest, one 1 N step: x_dot %.15e (expected %.15e)\n",
              plant.state().x_dot, expected);
  EXPECT_NEAR(plant.state().x_dot, expected, 1e-18);

  // What sleeping does in raw Bullet: with canSleep the body falls asleep
  // after 2 s at rest. Without collision objects Bullet's step only skips
  // bodies whose *colliders* sleep, so this body still moves; BulletPlant
  // switches sleeping off anyway so that adding colliders later stays safe.
  RawCartPole raw(RawOptions{.keep_damping = false, .keep_clamp = false, .can_sleep = true});
  raw.set({});
  for (int i = 0; i < 3000; ++i) raw.world().stepSimulation(1e-3, 0, 1e-3);
  const bool awake_after_rest = raw.body().isAwake();
  raw.body().addJointTorque(0, 1.0);
  raw.world().stepSimulation(1e-3, 0, 1e-3);
  std::printf("raw Bullet canSleep: awake after 3 s rest %d, x_dot after a push %.3e\n",
              awake_after_rest, raw.state().x_dot);
  EXPECT_FALSE(awake_after_rest);
  EXPECT_NEAR(raw.state().x_dot, expected, 1e-18);
}

TEST(BulletRaw, StepSimulationTakesExactlyOneSubstepOfDtOnlyWithMaxSubStepsZero) {
  RawCartPole raw(RawOptions{.keep_damping = false, .keep_clamp = false});
  // stepSimulation(dt, 0, dt): one internal step of dt, for any dt.
  for (double dt : {1e-3, 7.3e-4, 1.0 / 60.0, 0.05}) {
    raw.set({0.0, 2.0, 0.0, 0.0});
    int substeps = 0;
    for (int i = 0; i < 100; ++i) substeps += raw.world().stepSimulation(dt, 0, dt);
    std::printf("stepSimulation(%.2e, 0, dt) x100: %d substeps, x = %.15f (v t = %.15f)\n", dt,
                substeps, raw.state().x, 2.0 * 100 * dt);
    EXPECT_EQ(substeps, 100);
    EXPECT_NEAR(raw.state().x, 2.0 * 100 * dt, 1e-12);
  }
  // Bullet's defaults, stepSimulation(1e-3) = (1e-3, 1, 1/60): the first 16
  // calls do nothing (time accumulates below 1/60 s), the 17th takes one
  // 1/60 s step. A 1 kHz control loop would silently run at 60 Hz.
  raw.set({0.0, 2.0, 0.0, 0.0});
  int first_substep_call = -1;
  for (int i = 1; i <= 20 && first_substep_call < 0; ++i) {
    if (raw.world().stepSimulation(1e-3) > 0) first_substep_call = i;
  }
  std::printf("stepSimulation(1e-3) with Bullet's defaults: first substep at call %d, x = %.6f "
              "(= 2 m/s * 1/60 s = %.6f)\n",
              first_substep_call, raw.state().x, 2.0 / 60.0);
  EXPECT_EQ(first_substep_call, 17);
  EXPECT_NEAR(raw.state().x, 2.0 / 60.0, 1e-12);
  // A dt below DBL_EPSILON is "fuzzy zero": no step at all, silently.
  EXPECT_EQ(raw.world().stepSimulation(1e-17, 0, 1e-17), 0);
}

TEST(BulletPlant, RejectsStepsBulletWouldSilentlySkip) {
  BulletPlant plant(kTruth, {}, BulletIntegrator::kRk4);
  EXPECT_THROW(plant.step({}, 1e-17), std::invalid_argument);
  EXPECT_THROW(plant.step({}, 0.0), std::invalid_argument);
  EXPECT_THROW(plant.step({}, -1e-3), std::invalid_argument);
  EXPECT_THROW(plant.step({}, std::numeric_limits<double>::quiet_NaN()), std::invalid_argument);
}

TEST(BulletPlant, RejectsParametersBulletWouldSilentlyMisuse) {
  for (const CartPoleParams& bad :
       {CartPoleParams{0.0, 0.1, 0.5, 9.81}, CartPoleParams{1.0, -0.1, 0.5, 9.81},
        CartPoleParams{1.0, 0.1, 0.0, 9.81}, CartPoleParams{1.0, 0.1, 0.5, std::nan("")}}) {
    EXPECT_THROW(BulletPlant(bad, {}, BulletIntegrator::kRk4), std::invalid_argument);
  }
}

TEST(BulletRaw, JointForcesAreClearedAfterEveryStep) {
  RawCartPole raw(RawOptions{.keep_damping = false, .keep_clamp = false});
  raw.set({});
  raw.body().addJointTorque(0, 5.0);
  raw.world().stepSimulation(1e-3, 0, 1e-3);
  const double v1 = raw.state().x_dot;
  std::printf("joint force after a step: %.1f N (was 5 N); x_dot %.6e\n",
              raw.body().getJointTorque(0), v1);
  EXPECT_EQ(raw.body().getJointTorque(0), 0.0);
  // The next step without re-applying is force-free: x_dot changes only
  // through the pole's reaction (which the push set swinging).
  RawCartPole free_ref(RawOptions{.keep_damping = false, .keep_clamp = false});
  free_ref.set(raw.state());
  raw.world().stepSimulation(1e-3, 0, 1e-3);
  free_ref.world().stepSimulation(1e-3, 0, 1e-3);
  EXPECT_EQ(raw.state().x_dot, free_ref.state().x_dot);
}

// ===========================================================================
// Friction.

TEST(BulletPlant, ViscousFrictionDissipatesAndAgreesWithExactPlantToFirstOrder) {
  // BulletPlant holds -c x_dot of the step's start over the step; ExactPlant
  // evaluates friction inside every RK4 stage. The difference is a first-
  // order error: halving dt halves it.
  const Friction friction{0.5, 0.01};
  for (const CartPoleState& s : kStarts) {
    BulletPlant plant(kTruth, friction, BulletIntegrator::kRk4);
    plant.reset(s);
    double previous = plant.model().energy(s);
    double worst_rise = -std::numeric_limits<double>::infinity();
    for (int i = 0; i < 10000; ++i) {
      plant.step({}, 1e-3);
      const double e = plant.model().energy(plant.state());
      worst_rise = std::max(worst_rise, e - previous);
      previous = e;
    }
    const double coarse = bullet_vs_exact_theta(BulletIntegrator::kRk4, s, 1e-3, friction);
    const double fine = bullet_vs_exact_theta(BulletIntegrator::kRk4, s, 5e-4, friction);
    std::printf("friction start theta %+.1f: energy %.6f -> %.6f J, largest one-step rise %.2e J; "
                "max |dtheta| vs exact %.3e (dt 1e-3), %.3e (dt 5e-4), ratio %.2f\n",
                s.theta, plant.model().energy(s), previous, worst_rise, coarse, fine,
                coarse / fine);
    EXPECT_LE(worst_rise, 1e-12);
    EXPECT_LT(previous, plant.model().energy(s));
    EXPECT_LT(coarse / 1e-3, 5.0);  // error constant [rad/s]; measured up to 3.1
    EXPECT_GT(coarse / fine, 1.7);
    EXPECT_LT(coarse / fine, 2.3);
  }
}

// ===========================================================================
// Reset and per-step cost.

TEST(BulletPlant, ResetReproducesAFreshPlantBitForBit) {
  for (BulletIntegrator integrator : {BulletIntegrator::kRk4, BulletIntegrator::kEuler}) {
    BulletPlant used(kTruth, {0.2, 0.01}, integrator);
    used.reset({0.0, 0.0, -2.0, 5.0});
    for (int i = 0; i < 777; ++i) used.step({3.0, -1.0}, 1e-3);
    BulletPlant fresh(kTruth, {0.2, 0.01}, integrator);
    const CartPoleState start{0.5, 0.1, 0.3, -0.2};
    used.reset(start);
    fresh.reset(start);
    for (int i = 0; i < 2000; ++i) {
      const PlantInput in{std::sin(i * 1e-2), std::cos(i * 3e-3)};
      used.step(in, 1e-3);
      fresh.step(in, 1e-3);
    }
    EXPECT_EQ(used.state().x, fresh.state().x);
    EXPECT_EQ(used.state().x_dot, fresh.state().x_dot);
    EXPECT_EQ(used.state().theta, fresh.state().theta);
    EXPECT_EQ(used.state().theta_dot, fresh.state().theta_dot);
  }
}

TEST(BulletPlant, StepAllocatesNothingOfItsOwn) {
  // Counts operator new and Bullet's btAlignedAlloc over 1000 steps after a
  // warm-up. kEuler: none at all. kRk4: Bullet's RK4 branch
  // (btMultiBodyDynamicsWorld::solveExternalForces) allocates three local
  // scratch arrays per step itself; BulletPlant adds none.
  btAlignedAllocSetCustom(counting_bullet_alloc, counting_bullet_free);
  for (BulletIntegrator integrator : {BulletIntegrator::kEuler, BulletIntegrator::kRk4}) {
    BulletPlant plant(kTruth, {0.1, 0.01}, integrator);
    plant.reset({0.0, 0.0, 0.3, 0.0});
    for (int i = 0; i < 10; ++i) plant.step({1.0, 0.5}, 1e-3);
    const long new_before = g_new_calls.load();
    const long bullet_before = g_bullet_allocs.load();
    for (int i = 0; i < 1000; ++i) plant.step({1.0, 0.5}, 1e-3);
    const long news = g_new_calls.load() - new_before;
    const long bullet = g_bullet_allocs.load() - bullet_before;
    std::printf("%s: 1000 steps, operator new %ld, Bullet allocations %ld\n",
                integrator == BulletIntegrator::kRk4 ? "RK4" : "Euler", news, bullet);
    EXPECT_EQ(news, 0);
    EXPECT_EQ(bullet, integrator == BulletIntegrator::kRk4 ? 3000 : 0);
  }
  btAlignedAllocSetCustom(nullptr, nullptr);  // back to Bullet's default
}

}  // namespace
}  // namespace cartpole
