#include "cartpole/model/urdf_truth.h"

#include "cartpole/base/atomic_file.h"

#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
  out << v;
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

// The one joint of `type`; fails when there is none or more than one.
const urdf::Joint& single_joint(const urdf::ModelInterface& model, int type,
                                const std::string& type_name, const std::string& path) {
  const urdf::Joint* found = nullptr;
  for (const auto& [name, joint] : model.joints_) {
    if (joint->type != type) continue;
    if (found != nullptr) {
      fail(path, "more than one " + type_name + " joint ('" + found->name + "', '" + name +
                     "'); expected exactly one");
    }
    found = joint.get();
  }
  if (found == nullptr) fail(path, "no " + type_name + " joint");
  return *found;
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

// The pole must be a uniform rod: inertia about the joint axis through the
// centre of mass m (2l)^2 / 12.
void check_uniform_rod(const urdf::Inertial& pole, const Eigen::Vector3d& axis_in_link,
                       double pole_length, const std::string& path) {
  const double actual = inertia_about(pole, axis_in_link);
  const double rod = pole.mass * pole_length * pole_length / 12.0;
  const double rel = std::abs(actual - rod) / rod;
  if (!(rel <= kRodInertiaRelTolerance)) {
    fail(path, "pole inertia about the joint axis is " + fmt(actual) +
                   " kg m^2, a uniform rod of mass " + fmt(pole.mass) + " kg and length " +
                   fmt(pole_length) + " m needs m (2l)^2/12 = " + fmt(rod) +
                   " kg m^2 (relative difference " + fmt(rel) + ", allowed 1e-9)");
  }
}

CartPoleParams extract(const urdf::ModelInterface& model, const std::string& path) {
  if (model.joints_.size() != 2) {
    fail(path, "has " + std::to_string(model.joints_.size()) +
                   " joints; expected exactly two (prismatic cart, continuous pole)");
  }
  const urdf::Joint& slider = single_joint(model, urdf::Joint::PRISMATIC, "prismatic", path);
  const urdf::Joint& hinge = single_joint(model, urdf::Joint::CONTINUOUS, "continuous", path);
  if (slider.parent_link_name != model.getRoot()->name) {
    fail(path, "prismatic joint '" + slider.name + "' must hang from the root link '" +
                   model.getRoot()->name + "', not '" + slider.parent_link_name + "'");
  }
  if (hinge.parent_link_name != slider.child_link_name) {
    fail(path, "continuous joint '" + hinge.name + "' must hang from the cart link '" +
                   slider.child_link_name + "', not '" + hinge.parent_link_name + "'");
  }

  // Orientations at q = 0 with the root frame as the world frame.
  const Eigen::Quaterniond cart_rot = to_eigen(slider.parent_to_joint_origin_transform.rotation);
  const Eigen::Quaterniond pole_rot =
      cart_rot * to_eigen(hinge.parent_to_joint_origin_transform.rotation);
  check_direction(cart_rot * to_eigen(slider.axis), Eigen::Vector3d::UnitX(),
                  "prismatic axis of '" + slider.name + "'", path);
  const Eigen::Vector3d hinge_axis = to_eigen(hinge.axis).normalized();
  check_direction(pole_rot * hinge_axis, -Eigen::Vector3d::UnitY(),
                  "continuous axis of '" + hinge.name + "'", path);

  const urdf::Inertial& cart = inertial_of(model, slider.child_link_name, "cart", path);
  const urdf::Inertial& pole = inertial_of(model, hinge.child_link_name, "pole", path);
  CartPoleParams params;
  params.cart_mass = checked_mass(cart, "cart", path);
  params.pole_mass = checked_mass(pole, "pole", path);

  // The pole link frame is the pivot; its centre of mass must sit above it.
  const Eigen::Vector3d com = to_eigen(pole.origin.position);
  check_direction(pole_rot * com, Eigen::Vector3d::UnitZ(),
                  "pole centre of mass offset from the pivot", path);
  params.pole_length = 2.0 * com.norm();
  check_uniform_rod(pole, hinge_axis, params.pole_length, path);
  return params;
}

}  // namespace

CartPoleParams load_cartpole_urdf(const std::string& path) { return parse_cartpole_urdf(read_text(path), path); }

CartPoleParams parse_cartpole_urdf(const std::string& xml, const std::string& origin) {
  check_urdf_text(xml, origin);
  prescan_urdf(xml, origin);
  const urdf::ModelInterfaceSharedPtr model = parse(origin, xml);
  return extract(*model, origin);
}

}  // namespace cartpole
