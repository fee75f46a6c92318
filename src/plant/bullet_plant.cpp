#include "cartpole/plant/bullet_plant.h"

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#ifndef BT_USE_DOUBLE_PRECISION
#error "BulletPlant needs double-precision Bullet (pkg-config module bullet-float64)"
#endif

namespace cartpole {

namespace {

constexpr int kCartLink = 0;  // prismatic, joint position x [m]
constexpr int kPoleLink = 1;  // revolute, joint position theta [rad]

// Bullet's stepSimulation treats |dt| < SIMD_EPSILON (= DBL_EPSILON in double
// precision) as zero and takes no step.
constexpr double kMinStep = DBL_EPSILON;  // [s]

// Thin uniform rod along the link's z axis: m (2l)^2 / 12 about both
// transverse axes (x and y; the joint axis is -y), 0 about its own axis.
btVector3 rod_inertia(const CartPoleParams& p) {
  const double transverse = p.pole_inertia_com();
  return {transverse, transverse, 0.0};
}

// The pole link: the rod alone, or the rod and a tip point mass m_t merged
// into one rigid body (a fixed joint folded into its parent): mass
// M = m_p + m_t, centre of mass d = (m_p l + m_t 2l) / M from the pivot,
// transverse inertia about that centre by the parallel-axis theorem,
// m_p (2l)^2/12 + m_p (d - l)^2 + m_t (2l - d)^2.
struct PoleLink {
  double mass;
  double com_distance;  // d [m]
  btVector3 inertia;    // about the centre of mass, link frame [kg m^2]
};

PoleLink pole_link(const CartPoleParams& p, double tip_mass) {
  if (tip_mass == 0.0) return {p.pole_mass, p.half_length(), rod_inertia(p)};
  const double l = p.half_length();
  const double mass = p.pole_mass + tip_mass;
  const double d = (p.pole_mass * l + tip_mass * p.pole_length) / mass;
  const double transverse =
      p.pole_inertia_com() + p.pole_mass * (d - l) * (d - l) + tip_mass * (p.pole_length - d) * (p.pole_length - d);
  return {mass, d, btVector3(transverse, transverse, 0.0)};
}

// Bullet does not complain about a non-positive mass: it zeroes the joint's
// inverse inertia and carries on with a wrong truth. Refuse it here.
const CartPoleParams& checked(const CartPoleParams& p) {
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(p.cart_mass) || !positive(p.pole_mass) || !positive(p.pole_length) ||
      !std::isfinite(p.gravity)) {
    throw std::invalid_argument(
        "BulletPlant: cart_mass = " + std::to_string(p.cart_mass) +
        " kg, pole_mass = " + std::to_string(p.pole_mass) + " kg, pole_length = " +
        std::to_string(p.pole_length) + " m, gravity = " + std::to_string(p.gravity) +
        " m/s^2; allowed: masses and length finite and > 0, gravity finite");
  }
  return p;
}

const EngineTruth& checked(const EngineTruth& e) {
  const auto ok = [](double v) { return std::isfinite(v) && v >= 0.0; };
  if (!ok(e.tip_mass)) {
    throw std::invalid_argument("BulletPlant: tip_mass = " + std::to_string(e.tip_mass) +
                                " kg; allowed: finite and >= 0");
  }
  if (!ok(e.cart_coulomb) || !ok(e.cart_static) || !ok(e.pivot_coulomb) ||
      (e.cart_static > 0.0 && e.cart_static < e.cart_coulomb)) {
    throw std::invalid_argument(
        "BulletPlant: cart_coulomb = " + std::to_string(e.cart_coulomb) + " N, cart_static = " +
        std::to_string(e.cart_static) + " N, pivot_coulomb = " + std::to_string(e.pivot_coulomb) +
        " N m; allowed: finite and >= 0, cart_static 0 or >= cart_coulomb");
  }
  return e;
}

}  // namespace

// Declaration order is construction order: the world keeps raw pointers to
// the configuration, dispatcher, broadphase and solver declared before it.
struct BulletPlant::Engine {
  Engine(const CartPoleParams& truth, BulletIntegrator integrator, const EngineTruth& dry);
  ~Engine() {
    if (cart_motor) world.removeMultiBodyConstraint(cart_motor.get());
    if (pivot_motor) world.removeMultiBodyConstraint(pivot_motor.get());
    for (auto& c : colliders) {
      if (c) world.removeCollisionObject(c.get());
    }
    world.removeMultiBody(&body);
  }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  // Two links, massless fixed base, canSleep = false.
  btMultiBody body{2, 0.0, btVector3(0, 0, 0), true, false};
  // Dry friction: velocity-0 motors with a bounded impulse; null when off.
  std::unique_ptr<btMultiBodyJointMotor> cart_motor;
  std::unique_ptr<btMultiBodyJointMotor> pivot_motor;
  btSphereShape marker_shape{0.01};
  std::unique_ptr<btMultiBodyLinkCollider> colliders[2];
};

BulletPlant::Engine::Engine(const CartPoleParams& truth, BulletIntegrator integrator,
                            const EngineTruth& dry) {
  world.setGravity(btVector3(0, 0, -truth.gravity));
  // The cart only translates (its joint's motion subspace is pure x
  // translation), so its rotational inertia never enters the dynamics: 0.
  body.setupPrismatic(kCartLink, truth.cart_mass, btVector3(0, 0, 0), -1,
                      btQuaternion::getIdentity(), btVector3(1, 0, 0), btVector3(0, 0, 0),
                      btVector3(0, 0, 0), true);
  const PoleLink pole = pole_link(truth, dry.tip_mass);
  body.setupRevolute(kPoleLink, pole.mass, pole.inertia, kCartLink,
                     btQuaternion::getIdentity(), btVector3(0, -1, 0), btVector3(0, 0, 0),
                     btVector3(0, 0, pole.com_distance), true);
  body.finalizeMultiDof();
  body.setLinearDamping(0.0);
  body.setAngularDamping(0.0);
  body.setMaxCoordinateVelocity(std::numeric_limits<double>::infinity());
  body.setCanSleep(false);
  body.useRK4Integration(integrator == BulletIntegrator::kRk4);
  world.addMultiBody(&body);
  if (!dry.has_dry_friction()) return;  // no constraint: the solver never runs
  // Bullet solves multibody constraints island by island, and islands are
  // built from collision objects: a body without colliders has its motors
  // silently skipped (tested). So each link gets a collider that collides
  // with nothing (filter group and mask 0) and never deactivates.
  for (int link : {kCartLink, kPoleLink}) {
    auto& collider = colliders[static_cast<std::size_t>(link)];
    collider = std::make_unique<btMultiBodyLinkCollider>(&body, link);
    collider->setCollisionShape(&marker_shape);
    collider->setWorldTransform(body.getLink(link).m_cachedWorldTransform);
    collider->setActivationState(DISABLE_DEACTIVATION);
    world.addCollisionObject(collider.get(), 0, 0);
    body.getLink(link).m_collider = collider.get();
  }
  // Impulse bounds are set every step (they scale with dt and, for the cart,
  // switch between stiction and sliding).
  cart_motor = std::make_unique<btMultiBodyJointMotor>(&body, kCartLink, 0, 0.0, 0.0);
  pivot_motor = std::make_unique<btMultiBodyJointMotor>(&body, kPoleLink, 0, 0.0, 0.0);
  world.addMultiBodyConstraint(cart_motor.get());
  world.addMultiBodyConstraint(pivot_motor.get());
}

BulletPlant::BulletPlant(const CartPoleParams& truth, const Friction& friction,
                         BulletIntegrator integrator, const EngineTruth& engine)
    : model_(checked(truth), friction, checked(engine).tip_mass),
      friction_(friction),
      dry_(engine),
      engine_(std::make_unique<Engine>(truth, integrator, dry_)) {
  reset(CartPoleState{});
}

BulletPlant::~BulletPlant() = default;
BulletPlant::BulletPlant(BulletPlant&&) noexcept = default;
BulletPlant& BulletPlant::operator=(BulletPlant&&) noexcept = default;

void BulletPlant::reset(const CartPoleState& initial) {
  btMultiBody& body = engine_->body;
  body.clearForcesAndTorques();
  body.clearConstraintForces();
  body.clearVelocities();  // base and joints
  body.setJointPos(kCartLink, initial.x);  // also refreshes the link's cached transform
  body.setJointPos(kPoleLink, initial.theta);
  body.setJointVel(kCartLink, initial.x_dot);
  body.setJointVel(kPoleLink, initial.theta_dot);
  body.setPosUpdated(false);
  body.wakeUp();
  engine_->world.forwardKinematics();  // world transforms of the links
}

void BulletPlant::step(const PlantInput& input, double dt) {
  if (!(std::isfinite(dt) && dt > kMinStep)) {
    char text[96];
    std::snprintf(text, sizeof text, "BulletPlant::step: dt = %g s; allowed: finite and > 2.2e-16 s", dt);
    throw std::invalid_argument(text);
  }
  const CartPoleState s = state();
  const double cart_force = input.cart_force - friction_.cart_viscous * s.x_dot;
  const double pole_torque =
      model_.pole_torque_for_theta_accel(s.theta, input.pole_disturbance) -
      friction_.pivot_viscous * s.theta_dot;
  // Bullet zeroes joint forces inside every step, so they are set anew here.
  engine_->body.addJointTorque(kCartLink, cart_force);
  engine_->body.addJointTorque(kPoleLink, pole_torque);
  if (engine_->cart_motor) {
    const double cart_limit = std::abs(s.x_dot) <= kRestSpeed ? dry_.cart_stiction() : dry_.cart_coulomb;
    engine_->cart_motor->setMaxAppliedImpulse(cart_limit * dt);
    engine_->pivot_motor->setMaxAppliedImpulse(dry_.pivot_coulomb * dt);
  }
  // maxSubSteps = 0: a single internal step of exactly dt, no interpolation.
  engine_->world.stepSimulation(dt, 0, dt);
}

CartPoleState BulletPlant::state() const {
  const btMultiBody& body = engine_->body;
  return {body.getJointPos(kCartLink), body.getJointVel(kCartLink), body.getJointPos(kPoleLink),
          body.getJointVel(kPoleLink)};
}

Eigen::Vector3d BulletPlant::pole_tip_position() const {
  // The link frame sits at the pole's centre of mass, d from the pivot; the
  // tip is 2l from the pivot.
  const double d = pole_link(model_.params(), dry_.tip_mass).com_distance;
  const btVector3 tip = engine_->body.localPosToWorld(kPoleLink, btVector3(0, 0, model_.params().pole_length - d));
  return {tip.x(), tip.y(), tip.z()};
}

void describe_params(BulletParams& p, ParamVisitor& v) {
  visit_choice(v, "integrator", p.integrator, {"rk4", "euler"});
}

PlantEntry bullet_plant_entry() {
  PlantEntry e;
  e.name = "bullet";
  e.description = "Bullet btMultiBody (prismatic cart, revolute pole), double precision: the ground truth";
  e.label = "Bullet engine";
  e.params = ParamSet(BulletParams{});
  e.ground_truth = true;
  e.make = [](const ParamSet& params, const TruthSpec& truth) -> std::unique_ptr<Plant> {
    return std::make_unique<BulletPlant>(truth.params, truth.friction,
                                         params.get<BulletParams>().integrator, truth.engine);
  };
  return e;
}

}  // namespace cartpole
