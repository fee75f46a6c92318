#include "cartpole/plant/bullet_plant.h"

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btDefaultCollisionConfiguration.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCapsuleShape.h>
#include <BulletCollision/CollisionShapes/btCompoundShape.h>
#include <BulletCollision/CollisionShapes/btSphereShape.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>

#include "cartpole/plant/truth_rules.h"
#include "end_stop_constraint.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "BulletPlant needs double-precision Bullet (pkg-config module bullet-float64)"
#endif

namespace cartpole {

namespace {

constexpr int kCartLink = 0;   // prismatic, joint position x [m]
constexpr int kPivotLink = 1;  // revolute, joint position theta [rad]: the encoder

// Bullet's stepSimulation treats |dt| < SIMD_EPSILON (= DBL_EPSILON in double
// precision) as zero and takes no step.
constexpr double kMinStep = DBL_EPSILON;  // [s]

// Collision groups (bit masks): the pole's segments and the rail touch each
// other and nothing else; markers (colliders that only put a link into a
// simulation island) touch nothing.
constexpr int kPoleGroup = 2;
constexpr int kRailGroup = 4;
// Contact of the pole with the rail: a capsule of BulletPlant::kPoleRadius
// per segment (the shipped URDF draws the pole with it); no bounce.
constexpr double kRailFriction = 0.3;

// One pole segment (model/pole_body.h): a thin uniform rod along the link's
// z axis and, on the last segment, the tip's point mass at its far end,
// merged into one rigid body as a fixed joint folded into its parent. Its
// link frame sits at the centre of mass, d from the segment's joint, with
// the transverse inertia about it; 0 about its own axis.
btVector3 link_inertia(const PoleBody& segment) {
  const double transverse = segment.com_inertia();
  return {transverse, transverse, 0.0};
}

// Bullet does not complain about a non-positive mass: it zeroes the joint's
// inverse inertia and carries on with a wrong truth. Refuse a truth that
// breaks a rule (plant/truth_rules.h), with the rule's message.
const EngineTruth& checked(const CartPoleParams& p, const EngineTruth& e) {
  if (std::string broken = broken_truth_rule(p, e); !broken.empty()) throw std::invalid_argument(broken);
  return e;
}

FlexiblePole make_pole(const CartPoleParams& p, const EngineTruth& e) {
  return make_flexible_pole({p.pole_mass, p.pole_length, e.tip_mass},
                            {static_cast<int>(std::min<std::uint64_t>(e.pole_segments, 1u << 16)),
                             e.pole_bending_hz, e.pole_damping_ratio});
}

}  // namespace

// Declaration order is construction order: the world keeps raw pointers to
// the configuration, dispatcher, broadphase and solver declared before it.
struct BulletPlant::Engine {
  Engine(const CartPoleParams& truth, BulletIntegrator integrator, const EngineTruth& engine,
         const FlexiblePole& pole);
  ~Engine() {
    for (auto* c : constraints) world.removeMultiBodyConstraint(c);
    if (rail) world.removeCollisionObject(rail.get());
    for (auto& c : colliders) {
      if (c) world.removeCollisionObject(c.get());
    }
    world.removeMultiBody(&body);
  }
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  void add_link_colliders(const EngineTruth& engine, const FlexiblePole& pole);
  void add_rail(const EngineTruth& engine);

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &collision_config};
  // Cart and pole segments, massless fixed base, canSleep = false.
  btMultiBody body;
  // Dry friction: velocity-0 motors with a bounded impulse; null when off.
  std::unique_ptr<btMultiBodyJointMotor> cart_motor;
  std::unique_ptr<btMultiBodyJointMotor> pivot_motor;
  std::unique_ptr<EndStopConstraint> end_stops;
  std::vector<btMultiBodyConstraint*> constraints;  // those above that exist
  // Colliders, one per link when any constraint or contact exists.
  btSphereShape marker_shape{0.01};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::unique_ptr<btBoxShape> rail_shape;
  std::unique_ptr<btCollisionObject> rail;
};

BulletPlant::Engine::Engine(const CartPoleParams& truth, BulletIntegrator integrator, const EngineTruth& engine,
                            const FlexiblePole& pole)
    : body(1 + pole.segments, 0.0, btVector3(0, 0, 0), true, false) {
  world.setGravity(btVector3(0, 0, -truth.gravity));
  // The cart only translates (its joint's motion subspace is pure x
  // translation), so its rotational inertia never enters the dynamics: 0.
  body.setupPrismatic(kCartLink, truth.cart_mass, btVector3(0, 0, 0), -1, btQuaternion::getIdentity(),
                      btVector3(1, 0, 0), btVector3(0, 0, 0), btVector3(0, 0, 0), true);
  // Segment 0 on the pivot; segment i on a joint at the far end of i - 1.
  double parent_com_to_end = 0.0;
  for (int i = 0; i < pole.segments; ++i) {
    const PoleBody link = pole.segment(i);
    body.setupRevolute(kPivotLink + i, link.mass(), link_inertia(link), kCartLink + i, btQuaternion::getIdentity(),
                       btVector3(0, -1, 0), btVector3(0, 0, parent_com_to_end), btVector3(0, 0, link.com_distance()),
                       true);
    parent_com_to_end = link.length - link.com_distance();
  }
  body.finalizeMultiDof();
  body.setLinearDamping(0.0);
  body.setAngularDamping(0.0);
  body.setMaxCoordinateVelocity(std::numeric_limits<double>::infinity());
  body.setCanSleep(false);
  body.useRK4Integration(integrator == BulletIntegrator::kRk4);
  world.addMultiBody(&body);
  if (engine.has_dry_friction()) {
    // Impulse bounds are set every step (they scale with dt and, for the
    // cart, switch between stiction and sliding).
    cart_motor = std::make_unique<btMultiBodyJointMotor>(&body, kCartLink, 0, 0.0, 0.0);
    pivot_motor = std::make_unique<btMultiBodyJointMotor>(&body, kPivotLink, 0, 0.0, 0.0);
    constraints.push_back(cart_motor.get());
    constraints.push_back(pivot_motor.get());
  }
  if (engine.has_end_stops()) {
    end_stops = std::make_unique<EndStopConstraint>(&body, kCartLink, engine.end_stop_half_length,
                                                    engine.restitution);
    constraints.push_back(end_stops.get());
  }
  if (constraints.empty() && !engine.pole_contact) return;  // the solver never runs
  add_link_colliders(engine, pole);
  if (engine.pole_contact) add_rail(engine);
  for (auto* c : constraints) world.addMultiBodyConstraint(c);
}

// Bullet solves multibody constraints island by island, and islands are
// built from collision objects: a body without colliders has its motors
// silently skipped (tested). So every link gets a collider that never
// deactivates: the pole's segments a capsule that touches the rail when
// pole_contact is on, every other one a marker that touches nothing.
void BulletPlant::Engine::add_link_colliders(const EngineTruth& engine, const FlexiblePole& pole) {
  for (int link = 0; link < body.getNumLinks(); ++link) {
    auto collider = std::make_unique<btMultiBodyLinkCollider>(&body, link);
    int group = 0;
    int mask = 0;
    if (link >= kPivotLink && engine.pole_contact) {
      const PoleBody segment = pole.segment(link - kPivotLink);
      // A capsule over the segment's length, its centre a/2 from the joint,
      // in the link frame (the centre of mass, d from the joint).
      auto capsule = std::make_unique<btCapsuleShapeZ>(kPoleRadius, segment.length);
      auto compound = std::make_unique<btCompoundShape>();
      compound->addChildShape(btTransform(btQuaternion::getIdentity(),
                                          btVector3(0, 0, 0.5 * segment.length - segment.com_distance())),
                              capsule.get());
      collider->setCollisionShape(compound.get());
      collider->setFriction(kRailFriction);
      collider->setRestitution(0.0);
      shapes.push_back(std::move(capsule));
      shapes.push_back(std::move(compound));
      group = kPoleGroup;
      mask = kRailGroup;
    } else {
      collider->setCollisionShape(&marker_shape);
    }
    collider->setWorldTransform(body.getLink(link).m_cachedWorldTransform);
    collider->setActivationState(DISABLE_DEACTIVATION);
    world.addCollisionObject(collider.get(), group, mask);
    body.getLink(link).m_collider = collider.get();
    colliders.push_back(std::move(collider));
  }
}

// The rail's top face, pivot_height below the pivot: a long static box.
void BulletPlant::Engine::add_rail(const EngineTruth& engine) {
  constexpr double kHalfX = 1e3;     // [m], longer than any track
  constexpr double kHalfY = 0.05;    // [m]
  constexpr double kHalfZ = 0.05;    // [m]
  rail_shape = std::make_unique<btBoxShape>(btVector3(kHalfX, kHalfY, kHalfZ));
  rail = std::make_unique<btCollisionObject>();
  rail->setCollisionShape(rail_shape.get());
  rail->setWorldTransform(btTransform(btQuaternion::getIdentity(), btVector3(0, 0, -engine.pivot_height - kHalfZ)));
  rail->setFriction(kRailFriction);
  rail->setRestitution(0.0);
  world.addCollisionObject(rail.get(), kRailGroup, kPoleGroup);
}

BulletPlant::BulletPlant(const CartPoleParams& truth, const Friction& friction, BulletIntegrator integrator,
                         const EngineTruth& engine)
    : model_(truth, friction, checked(truth, engine).tip_mass),
      friction_(friction),
      dry_(engine),
      pole_(make_pole(truth, engine)),
      spring_lead_(integrator == BulletIntegrator::kRk4 ? 0.5 : 0.0),
      engine_(std::make_unique<Engine>(truth, integrator, dry_, pole_)) {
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
  body.setJointPos(kPivotLink, initial.theta);
  for (int link = kPivotLink + 1; link < body.getNumLinks(); ++link) body.setJointPos(link, 0.0);  // straight
  body.setJointVel(kCartLink, initial.x_dot);
  body.setJointVel(kPivotLink, initial.theta_dot);
  body.setPosUpdated(false);
  body.wakeUp();
  if (engine_->end_stops) engine_->end_stops->reset();
  engine_->world.forwardKinematics();  // world transforms of the links
  for (auto& c : engine_->colliders) c->setWorldTransform(body.getLink(c->m_link).m_cachedWorldTransform);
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
  btMultiBody& body = engine_->body;
  // Bullet zeroes joint forces inside every step, so they are set anew here.
  body.addJointTorque(kCartLink, cart_force);
  body.addJointTorque(kPivotLink, pole_torque);
  // The bending springs, evaluated at the middle of the step
  // (model/flexible_pole.h, "Time step").
  for (int link = kPivotLink + 1; link < body.getNumLinks(); ++link) {
    const double q = body.getJointPos(link);
    const double q_dot = body.getJointVel(link);
    body.addJointTorque(link, -pole_.stiffness * (q + spring_lead_ * dt * q_dot) - pole_.damping * q_dot);
  }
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
  return {body.getJointPos(kCartLink), body.getJointVel(kCartLink), body.getJointPos(kPivotLink),
          body.getJointVel(kPivotLink)};
}

ImpactLog BulletPlant::impacts() const {
  if (!engine_->end_stops) return {};
  return {engine_->end_stops->impacts(), engine_->end_stops->max_impact_speed()};
}

double BulletPlant::bending_angle(int joint) const {
  if (joint < 0 || joint + 1 >= pole_.segments) {
    throw std::invalid_argument("BulletPlant::bending_angle: joint " + std::to_string(joint) + " of a pole with " +
                                std::to_string(pole_.segments - 1) + " bending joints");
  }
  return engine_->body.getJointPos(kPivotLink + 1 + joint);
}

std::size_t BulletPlant::bending_joints() const { return static_cast<std::size_t>(pole_.segments - 1); }

void BulletPlant::bending(std::span<double> angles) const {
  for (std::size_t joint = 0; joint < angles.size(); ++joint) {
    angles[joint] = engine_->body.getJointPos(kPivotLink + 1 + static_cast<int>(joint));
  }
}

double BulletPlant::kinetic_energy() const {
  const btMultiBody& body = engine_->body;
  const auto n = static_cast<std::size_t>(body.getNumLinks()) + 1;  // [0] = the base
  std::vector<btVector3> omega(n), velocity(n);
  body.compTreeLinkVelocities(omega.data(), velocity.data());
  double energy = 0.0;
  for (int link = 0; link < body.getNumLinks(); ++link) {
    const auto i = static_cast<std::size_t>(link) + 1;
    const btVector3& inertia = body.getLinkInertia(link);
    energy += 0.5 * body.getLinkMass(link) * velocity[i].length2() +
              0.5 * (inertia * omega[i] * omega[i]).dot(btVector3(1, 1, 1));
  }
  return energy;
}

double BulletPlant::spring_energy() const {
  double energy = 0.0;
  for (int joint = 0; joint + 1 < pole_.segments; ++joint) {
    const double q = bending_angle(joint);
    energy += 0.5 * pole_.stiffness * q * q;
  }
  return energy;
}

void BulletPlant::set_bending_angle(int joint, double angle) {
  if (joint < 0 || joint + 1 >= pole_.segments) {
    throw std::invalid_argument("BulletPlant::set_bending_angle: joint " + std::to_string(joint) + " of a pole with " +
                                std::to_string(pole_.segments - 1) + " bending joints");
  }
  btMultiBody& body = engine_->body;
  body.setJointPos(kPivotLink + 1 + joint, angle);
  body.setJointVel(kPivotLink + 1 + joint, 0.0);
  engine_->world.forwardKinematics();
  for (auto& c : engine_->colliders) c->setWorldTransform(body.getLink(c->m_link).m_cachedWorldTransform);
}

Eigen::Vector3d BulletPlant::pole_tip_position() const {
  // The last segment's link frame sits at its centre of mass, d from its
  // joint; the tip is a from the joint.
  const int last = pole_.segments - 1;
  const PoleBody segment = pole_.segment(last);
  const btVector3 tip =
      engine_->body.localPosToWorld(kPivotLink + last, btVector3(0, 0, segment.length - segment.com_distance()));
  return {tip.x(), tip.y(), tip.z()};
}

}  // namespace cartpole
