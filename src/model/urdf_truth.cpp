#include "cartpole/model/urdf_truth.h"

#include "cartpole/base/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "cartpole/base/errors.h"
#include "urdf_prescan.h"

namespace cartpole {

namespace {

// Largest relative disagreement between the pole's inertia about its joint
// axis and a uniform rod's m (2l)^2 / 12.
constexpr double kRodInertiaRelTolerance = 1e-9;
// Largest component of a unit axis/direction off the expected one.
constexpr double kDirectionTolerance = 1e-9;

std::string fmt(double v) {
  std::ostringstream out;
  out.precision(12);
  out << v + 0.0;  // no "-0"
  return out.str();
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw InputError(path + ": " + what);
}

// Keeps the first error urdfdom reports through console_bridge, so that it
// can go into our one-line message instead of onto stderr.
class FirstErrorCapture final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error_.empty()) {
      first_error_ = text;
    }
  }
  [[nodiscard]] const std::string& first_error() const { return first_error_; }

 private:
  std::string first_error_;
};

// Installs a capture handler for its lifetime (console_bridge keeps one
// process-wide handler; see the header's thread-safety note).
class ScopedCapture {
 public:
  explicit ScopedCapture(FirstErrorCapture& capture) { console_bridge::useOutputHandler(&capture); }
  ~ScopedCapture() { console_bridge::restorePreviousOutputHandler(); }
  ScopedCapture(const ScopedCapture&) = delete;
  ScopedCapture& operator=(const ScopedCapture&) = delete;
};

std::string read_text(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(path, "URDF file not found");
  if (!std::filesystem::is_regular_file(path, ec)) fail(path, "not a regular file");
  return read_file(path);  // regular files only, at most kMaxTextInputBytes
}

urdf::ModelInterfaceSharedPtr parse(const std::string& path, const std::string& xml) {
  FirstErrorCapture capture;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  {
    const ScopedCapture scope(capture);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = e.what();
    }
  }
  if (!model) {
    std::string reason = !exception_text.empty() ? exception_text : capture.first_error();
    if (reason.empty()) reason = "unknown urdfdom error";
    fail(path, "not a valid URDF: " + reason);
  }
  return model;
}

Eigen::Vector3d to_eigen(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

Eigen::Quaterniond to_eigen(const urdf::Rotation& r) {
  return Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized();
}

const urdf::Inertial& inertial_of(const urdf::ModelInterface& model, const std::string& link_name,
                                  const std::string& role, const std::string& path) {
  const urdf::LinkConstSharedPtr link = model.getLink(link_name);
  if (!link) fail(path, role + " link '" + link_name + "' not found");
  if (!link->inertial) fail(path, role + " link '" + link_name + "' has no <inertial>");
  return *link->inertial;
}

double checked_mass(const urdf::Inertial& inertial, const std::string& role,
                    const std::string& path) {
  const double m = inertial.mass;
  if (!std::isfinite(m) || m <= 0.0) {
    fail(path, role + " mass is " + fmt(m) + " kg; allowed: finite and > 0");
  }
  return m;
}

void check_direction(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                     const std::string& what, const std::string& path) {
  const double norm = actual.norm();
  if (!(norm > 0.0) || (actual / norm - expected).cwiseAbs().maxCoeff() > kDirectionTolerance) {
    const Eigen::Vector3d a = actual;
    fail(path, what + " is (" + fmt(a.x()) + ", " + fmt(a.y()) + ", " + fmt(a.z()) +
                   ") in the world frame; the project's convention needs it along (" +
                   fmt(expected.x()) + ", " + fmt(expected.y()) + ", " + fmt(expected.z()) + ")");
  }
}

// a^T I a for the inertia tensor about the centre of mass, I given in the
// inertial frame and `axis` a unit vector in the link frame [kg m^2].
double inertia_about(const urdf::Inertial& in, const Eigen::Vector3d& axis) {
  Eigen::Matrix3d tensor;
  tensor << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Matrix3d r = to_eigen(in.origin.rotation).toRotationMatrix();
  return axis.dot(r * tensor * r.transpose() * axis);
}

// A pole segment must be a uniform rod: inertia about the joint axis through
// its centre of mass m a^2 / 12.
void check_uniform_rod(const urdf::Inertial& rod, const Eigen::Vector3d& axis_in_link, double length,
                       const std::string& name, const std::string& path) {
  const double actual = inertia_about(rod, axis_in_link);
  const double expected = rod.mass * length * length / 12.0;
  const double rel = std::abs(actual - expected) / expected;
  if (!(rel <= kRodInertiaRelTolerance)) {
    fail(path, "pole link '" + name + "' inertia about the joint axis is " + fmt(actual) +
                   " kg m^2, a uniform rod of mass " + fmt(rod.mass) + " kg and length " + fmt(length) +
                   " m needs m L^2/12 = " + fmt(expected) + " kg m^2 (relative difference " + fmt(rel) +
                   ", allowed 1e-9)");
  }
}

// The joints hanging from `link`, split into fixed ones and the rest.
struct ChildJoints {
  std::vector<const urdf::Joint*> fixed;
  std::vector<const urdf::Joint*> moving;
};

ChildJoints child_joints(const urdf::ModelInterface& model, const std::string& link_name) {
  ChildJoints children;
  const urdf::LinkConstSharedPtr link = model.getLink(link_name);
  for (const auto& joint : link->child_joints) {
    (joint->type == urdf::Joint::FIXED ? children.fixed : children.moving).push_back(joint.get());
  }
  return children;
}

std::string expected_chain() {
  return "expected a cart-pole chain: root -prismatic-> cart -continuous or revolute-> pole segment "
         "[-revolute-> segment ...], with fixed joints only for attachments (merged into the cart, "
         "or point masses at the pole's tip)";
}

// Mass of `link_name` and everything fixed below it; the cart only
// translates, so its attachments add mass and nothing else [kg].
double fixed_subtree_mass(const urdf::ModelInterface& model, const std::string& link_name, const std::string& path) {
  const ChildJoints children = child_joints(model, link_name);
  if (!children.moving.empty()) {
    fail(path, "joint '" + children.moving.front()->name + "' moves a link fixed to the cart; " + expected_chain());
  }
  const urdf::LinkConstSharedPtr link = model.getLink(link_name);
  double mass = link->inertial ? checked_mass(*link->inertial, "cart attachment '" + link_name + "'", path) : 0.0;
  for (const urdf::Joint* j : children.fixed) mass += fixed_subtree_mass(model, j->child_link_name, path);
  return mass;
}

// A fixed attachment of the last pole segment: a point mass (no inertia of
// its own) on the pole's axis at its tip, `tip` from the segment's joint, in
// the segment's frame. Returns its mass [kg].
double tip_point_mass(const urdf::ModelInterface& model, const urdf::Joint& joint, double tip,
                      const std::string& path) {
  const std::string& name = joint.child_link_name;
  const ChildJoints children = child_joints(model, name);
  if (!children.moving.empty() || !children.fixed.empty()) {
    fail(path, "link '" + name + "' fixed to the pole has links of its own; " + expected_chain());
  }
  const urdf::Inertial& in = inertial_of(model, name, "tip", path);
  const double mass = checked_mass(in, "tip '" + name + "'", path);
  const Eigen::Vector3d at = to_eigen(joint.parent_to_joint_origin_transform.position) +
                             to_eigen(joint.parent_to_joint_origin_transform.rotation) * to_eigen(in.origin.position);
  if ((at - Eigen::Vector3d(0, 0, tip)).norm() > kDirectionTolerance * std::max(1.0, tip)) {
    fail(path, "tip '" + name + "' has its centre of mass at (" + fmt(at.x()) + ", " + fmt(at.y()) + ", " +
                   fmt(at.z()) + ") m from the last joint; the truth models a point mass at the pole's tip (0, 0, " +
                   fmt(tip) + ")");
  }
  const double own = std::max({std::abs(in.ixx), std::abs(in.iyy), std::abs(in.izz), std::abs(in.ixy),
                               std::abs(in.ixz), std::abs(in.iyz)});
  if (own > kRodInertiaRelTolerance * mass * tip * tip) {
    fail(path, "tip '" + name + "' has an inertia of its own (" + fmt(own) +
                   " kg m^2); the truth models a point mass at the pole's tip: give it zero inertia");
  }
  return mass;
}

// No <dynamics> on a bending joint: its spring-damper comes from
// truth.pole_bending_hz and truth.pole_damping_ratio.
void check_no_dynamics(const urdf::Joint& joint, const std::string& path) {
  if (joint.dynamics && (joint.dynamics->damping != 0.0 || joint.dynamics->friction != 0.0)) {
    fail(path, "joint '" + joint.name + "' between pole segments has <dynamics>; its spring-damper comes from "
                   "truth.pole_bending_hz and truth.pole_damping_ratio");
  }
}

void read_dynamics(const urdf::Joint& joint, double& viscous, double& coulomb, const std::string& path) {
  if (!joint.dynamics) return;
  viscous = joint.dynamics->damping;
  coulomb = joint.dynamics->friction;
  if (!std::isfinite(viscous) || viscous < 0.0 || !std::isfinite(coulomb) || coulomb < 0.0) {
    fail(path, "joint '" + joint.name + "' <dynamics damping=\"" + fmt(viscous) + "\" friction=\"" + fmt(coulomb) +
                   "\">; allowed: finite and >= 0");
  }
}

UrdfTruth extract(const urdf::ModelInterface& model, const std::string& path) {
  UrdfTruth truth;
  // root -prismatic-> cart
  const ChildJoints from_root = child_joints(model, model.getRoot()->name);
  if (from_root.moving.size() != 1 || !from_root.fixed.empty() ||
      from_root.moving.front()->type != urdf::Joint::PRISMATIC) {
    fail(path, "root link '" + model.getRoot()->name + "' must have exactly one joint, a prismatic one (no " +
                   (from_root.moving.empty() && from_root.fixed.empty() ? "joint" : "other joint") +
                   " allowed); " + expected_chain());
  }
  const urdf::Joint& slider = *from_root.moving.front();
  const Eigen::Quaterniond cart_rot = to_eigen(slider.parent_to_joint_origin_transform.rotation);
  check_direction(cart_rot * to_eigen(slider.axis), Eigen::Vector3d::UnitX(),
                  "prismatic axis of '" + slider.name + "'", path);
  read_dynamics(slider, truth.friction.cart_viscous, truth.cart_coulomb, path);
  truth.params.cart_mass = checked_mass(inertial_of(model, slider.child_link_name, "cart", path), "cart", path);

  // cart -continuous|revolute-> pole; fixed attachments merged into the cart.
  const ChildJoints from_cart = child_joints(model, slider.child_link_name);
  for (const urdf::Joint* j : from_cart.fixed) truth.params.cart_mass += fixed_subtree_mass(model, j->child_link_name, path);
  if (from_cart.moving.size() != 1 || (from_cart.moving.front()->type != urdf::Joint::CONTINUOUS &&
                                       from_cart.moving.front()->type != urdf::Joint::REVOLUTE)) {
    fail(path, "cart link '" + slider.child_link_name + "' must carry exactly one continuous or revolute joint (" +
                   std::to_string(from_cart.moving.size()) + " moving joints found); " + expected_chain());
  }
  const urdf::Joint& pivot = *from_cart.moving.front();
  read_dynamics(pivot, truth.friction.pivot_viscous, truth.pivot_coulomb, path);

  // The pole: uniform rods of one length and mass on revolute joints along
  // its axis, each joint at the end of the rod before.
  Eigen::Quaterniond pole_rot = cart_rot * to_eigen(pivot.parent_to_joint_origin_transform.rotation);
  const urdf::Joint* joint = &pivot;
  double segment_length = 0.0, segment_mass = 0.0;
  std::uint64_t segments = 0;
  while (true) {
    const std::string& name = joint->child_link_name;
    const Eigen::Vector3d axis = to_eigen(joint->axis).normalized();
    check_direction(pole_rot * axis, -Eigen::Vector3d::UnitY(), "axis of '" + joint->name + "'", path);
    const urdf::Inertial& rod = inertial_of(model, name, "pole", path);
    const double mass = checked_mass(rod, "pole", path);
    const Eigen::Vector3d com = to_eigen(rod.origin.position);
    check_direction(pole_rot * com, Eigen::Vector3d::UnitZ(),
                    "centre of mass of pole link '" + name + "' from its joint", path);
    const double length = 2.0 * com.norm();
    check_uniform_rod(rod, axis, length, name, path);
    if (segments > 0 && (std::abs(length - segment_length) > kDirectionTolerance * segment_length ||
                         std::abs(mass - segment_mass) > kDirectionTolerance * segment_mass)) {
      fail(path, "pole link '" + name + "' is " + fmt(length) + " m and " + fmt(mass) +
                     " kg; every pole segment must be alike (the first is " + fmt(segment_length) + " m and " +
                     fmt(segment_mass) + " kg)");
    }
    segment_length = length;
    segment_mass = mass;
    ++segments;
    const ChildJoints children = child_joints(model, name);
    if (children.moving.size() > 1) {
      fail(path, "pole link '" + name + "' carries " + std::to_string(children.moving.size()) +
                     " moving joints; " + expected_chain());
    }
    if (children.moving.empty()) {
      for (const urdf::Joint* tip : children.fixed) {
        truth.tip_mass += tip_point_mass(model, *tip, length, path);
      }
      break;
    }
    if (!children.fixed.empty()) {
      fail(path, "link '" + children.fixed.front()->child_link_name + "' is fixed to pole segment '" + name +
                     "', which is not the last; " + expected_chain());
    }
    const urdf::Joint& next = *children.moving.front();
    if (next.type != urdf::Joint::REVOLUTE && next.type != urdf::Joint::CONTINUOUS) {
      fail(path, "joint '" + next.name + "' on the pole is not revolute; " + expected_chain());
    }
    const Eigen::Vector3d at = to_eigen(next.parent_to_joint_origin_transform.position);
    if ((at - Eigen::Vector3d(0, 0, length)).norm() > kDirectionTolerance * std::max(1.0, length)) {
      fail(path, "joint '" + next.name + "' sits at (" + fmt(at.x()) + ", " + fmt(at.y()) + ", " + fmt(at.z()) +
                     ") in '" + name + "'; a pole joint must sit at the end of the segment before (0, 0, " +
                     fmt(length) + ")");
    }
    check_no_dynamics(next, path);
    pole_rot = pole_rot * to_eigen(next.parent_to_joint_origin_transform.rotation);
    joint = &next;
  }
  truth.pole_segments = segments;
  truth.params.pole_mass = segment_mass * static_cast<double>(segments);
  truth.params.pole_length = segment_length * static_cast<double>(segments);
  return truth;
}

}  // namespace

UrdfTruth load_urdf_truth(const std::string& path) { return parse_urdf_truth(read_text(path), path); }

UrdfTruth parse_urdf_truth(const std::string& xml, const std::string& origin) {
  check_urdf_text(xml, origin);
  prescan_urdf(xml, origin);
  const urdf::ModelInterfaceSharedPtr model = parse(origin, xml);
  return extract(*model, origin);
}

}  // namespace cartpole
