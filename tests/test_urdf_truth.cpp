// load_urdf_truth: the shipped files, and every kind of bad file giving one
// InputError line that names the file and what is wrong.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/model/urdf_truth.h"
#include "cartpole/plant/analytic_plants.h"
#include "cartpole/plant/bullet_plant.h"
#include "cartpole/base/errors.h"

namespace cartpole {
namespace {

const std::string kShipped = std::string(CARTPOLE_ASSET_DIR) + "/cartpole.urdf";

std::string shipped_text() {
  std::ifstream in(kShipped);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The shipped file with `from` replaced by `to`, written to a temporary file.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = shipped_text();
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test bug: '" << from << "' not in the shipped URDF";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::filesystem::path path =
      std::filesystem::path(::testing::TempDir()) / ("cartpole_urdf_" + name + ".urdf");
  std::ofstream(path) << text;
  return path.string();
}

// The InputError message load_urdf_truth(path) throws ("" if none).
std::string error_of(const std::string& path) {
  try {
    (void)load_urdf_truth(path);
  } catch (const InputError& e) {
    std::printf("%s\n", e.what());
    return e.what();
  }
  return "";
}

void expect_error(const std::string& path, const std::string& says) {
  const std::string message = error_of(path);
  EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << message;  // starts with the file
  EXPECT_NE(message.find(says), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;  // one line
}

TEST(UrdfTruth, ShippedFileGivesThePapersCartPole) {
  const CartPoleParams p = load_urdf_truth(kShipped).params;
  std::printf("%s: m_c %.17g kg, m_p %.17g kg, 2l %.17g m, g %.17g m/s^2\n", kShipped.c_str(),
              p.cart_mass, p.pole_mass, p.pole_length, p.gravity);
  EXPECT_EQ(p.cart_mass, 1.0);
  EXPECT_EQ(p.pole_mass, 0.1);
  EXPECT_EQ(p.pole_length, 0.5);
  EXPECT_EQ(p.gravity, 9.81);
}

TEST(UrdfTruth, BulletPlantBuiltFromTheFileMatchesTheExactEquations) {
  const CartPoleParams p = load_urdf_truth(kShipped).params;
  BulletPlant bullet(p, {}, BulletIntegrator::kRk4);
  ExactPlant exact(CartPoleParams{}, {});
  bullet.reset({0.0, 0.0, 0.3, 0.0});
  exact.reset({0.0, 0.0, 0.3, 0.0});
  for (int i = 0; i < 2000; ++i) {
    bullet.step({}, 1e-3);
    exact.step({}, 1e-3);
  }
  std::printf("2 s swing: theta %.15f (Bullet from URDF) vs %.15f (exact)\n", bullet.state().theta,
              exact.state().theta);
  EXPECT_NEAR(bullet.state().theta, exact.state().theta, 1e-12);
}

TEST(UrdfTruth, EquivalentRotatedFramesAreAccepted) {
  // The pole joint frame turned half a turn about z, with its axis flipped to
  // +y: in the world the axis is still -y and the centre of mass still above.
  std::string path = variant("rotated", "<axis xyz=\"0 -1 0\"/>",
                             "<axis xyz=\"0 1 0\"/>");
  std::string text;
  {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    text = s.str();
  }
  const std::string hinge_origin = "<child link=\"pole\"/>\n    <origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>";
  const std::size_t at = text.find(hinge_origin);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, hinge_origin.size(),
               "<child link=\"pole\"/>\n    <origin xyz=\"0 0 0\" rpy=\"0 0 3.14159265358979323846\"/>");
  std::ofstream(path) << text;
  const CartPoleParams p = load_urdf_truth(path).params;
  EXPECT_NEAR(p.pole_length, 0.5, 1e-15);
}

TEST(UrdfTruth, MissingFileIsNamed) {
  const std::string path = "/nonexistent/dir/cartpole.urdf";
  expect_error(path, "not found");
}

TEST(UrdfTruth, DirectoryIsNotAFile) { expect_error(::testing::TempDir(), "not a regular file"); }

TEST(UrdfTruth, MalformedXmlIsReported) {
  expect_error(variant("malformed", "</robot>", "</robt>"), "not a valid URDF");
}

// Found by fuzz_urdf: TinyXML stepped past the end of the text over a cut
// UTF-8 sequence, and urdfdom used a material name as a printf format.
TEST(UrdfTruth, TextThatIsNotUtf8IsRejected) {
  expect_error(variant("not_utf8", "</robot>", "<!-- \xC3 --></robot>"), "not UTF-8 text");
  expect_error(variant("nul", "</robot>", std::string("\0</robot>", 9)), "a NUL byte");
}

TEST(UrdfTruth, Utf8TextIsAccepted) {
  const CartPoleParams p =
      load_urdf_truth(variant("utf8", "</robot>", "<!-- \u00c4 \u20ac \U0001d703 --></robot>")).params;
  EXPECT_NEAR(p.pole_length, 0.5, 1e-15);
}

TEST(UrdfTruth, PercentInAnAttributeIsRejected) {
  expect_error(variant("percent", "</robot>", "<material name=\"%s%n\"/></robot>"),
               "attribute 'name' of <material> holds a '%'");
  expect_error(variant("percent_entity", "</robot>", "<material name=\"&#37;n\"/></robot>"), "holds a '%'");
}

// TinyXML recurses once per nesting level; 40000 levels overflowed its stack.
TEST(UrdfTruth, DeepNestingIsRejected) {
  std::string deep;
  for (int i = 0; i < 40000; ++i) deep += "<a>";
  expect_error(variant("deep", "</robot>", deep + "</robot>"), "more than 10000 elements");
}

TEST(UrdfTruth, JointWithoutParentIsReported) {
  expect_error(variant("dangling", "<parent link=\"cart\"/>", "<parent link=\"wagon\"/>"),
               "not a valid URDF");
}

TEST(UrdfTruth, MissingPrismaticJoint) {
  expect_error(variant("no_prismatic", "type=\"prismatic\"", "type=\"fixed\""),
               "root link 'rail' must have exactly one joint, a prismatic one");
}

TEST(UrdfTruth, MissingContinuousJoint) {
  expect_error(variant("no_continuous", "type=\"continuous\"", "type=\"fixed\""),
               "cart link 'cart' must carry exactly one continuous or revolute joint (0 moving joints found)");
}

TEST(UrdfTruth, ATipLinkWithoutMassIsRejected) {
  expect_error(variant("extra", "</robot>",
                       "<link name=\"tip\"/><joint name=\"tip_fix\" type=\"fixed\"><parent "
                       "link=\"pole\"/><child link=\"tip\"/></joint></robot>"),
               "tip link 'tip' has no <inertial>");
}

TEST(UrdfTruth, NegativeMassIsRejected) {
  expect_error(variant("negative_mass", "<mass value=\"0.1\"/>", "<mass value=\"-0.1\"/>"),
               "pole mass is -0.1 kg");
}

TEST(UrdfTruth, ZeroCartMassIsRejected) {
  expect_error(variant("zero_mass", "<mass value=\"1.0\"/>", "<mass value=\"0\"/>"),
               "cart mass is 0 kg");
}

// urdfdom reads these as 0: the message says what the file says.
TEST(UrdfTruth, ANonFiniteMassOrInertiaIsReportedAsWritten) {
  for (const char* mass : {"nan", "inf", "-inf", "1e999", "abc"}) {
    expect_error(variant("bad_mass", "<mass value=\"1.0\"/>", "<mass value=\"" + std::string(mass) + "\"/>"),
                 "link 'cart' mass is \"" + std::string(mass) + "\" kg; allowed: finite and > 0");
  }
  expect_error(variant("bad_inertia", "ixx=\"0.00208333333333333\"", "ixx=\"nan\""),
               "link 'pole' inertia ixx is \"nan\" kg m^2; allowed: finite");
  expect_error(variant("bad_cart_inertia", "izz=\"0.0108333333333333\"", "izz=\"inf\""),
               "link 'cart' inertia izz is \"inf\" kg m^2; allowed: finite");
}

TEST(UrdfTruth, MissingInertialIsRejected) {
  const std::string text = shipped_text();
  const std::size_t pole = text.find("<link name=\"pole\">");
  const std::size_t begin = text.find("<inertial>", pole);
  const std::size_t end = text.find("</inertial>", begin) + std::string("</inertial>").size();
  ASSERT_NE(pole, std::string::npos);
  expect_error(variant("no_inertial", text.substr(begin, end - begin), ""),
               "pole link 'pole' has no <inertial>");
}

TEST(UrdfTruth, NonUniformRodInertiaIsRejected) {
  // 1e-6 relative off a uniform rod: beyond the 1e-9 tolerance.
  expect_error(variant("inertia", "iyy=\"0.00208333333333333\"", "iyy=\"0.00208333541666667\""),
               "pole link 'pole' inertia about the joint axis");
}

TEST(UrdfTruth, WrongPoleAxisBreaksTheSignConvention) {
  expect_error(variant("axis", "<axis xyz=\"0 -1 0\"/>", "<axis xyz=\"0 1 0\"/>"),
               "axis of 'pole_hinge' is (0, 1, 0) in the world frame; the project's convention needs it along (0, -1, 0)");
}

TEST(UrdfTruth, WrongSliderAxis) {
  expect_error(variant("slider_axis", "<axis xyz=\"1 0 0\"/>", "<axis xyz=\"0 1 0\"/>"),
               "prismatic axis of 'cart_slider'");
}

TEST(UrdfTruth, PoleHangingDownIsRejected) {
  expect_error(variant("hanging", "<origin xyz=\"0 0 0.25\" rpy=\"0 0 0\"/>\n      <mass value=\"0.1\"/>",
                       "<origin xyz=\"0 0 -0.25\" rpy=\"0 0 0\"/>\n      <mass value=\"0.1\"/>"),
               "centre of mass of pole link 'pole' from its joint");
}


const std::string kTipMass = std::string(CARTPOLE_ASSET_DIR) + "/cartpole-tipmass.urdf";

TEST(UrdfTruth, TheTipMassFileGivesItsTipAndItsJointFriction) {
  const UrdfTruth t = load_urdf_truth(kTipMass);
  EXPECT_EQ(t.params.cart_mass, 1.0);
  EXPECT_EQ(t.params.pole_mass, 0.1);
  EXPECT_EQ(t.params.pole_length, 0.5);
  EXPECT_EQ(t.tip_mass, 0.02);
  EXPECT_EQ(t.friction.cart_viscous, 0.5);
  EXPECT_EQ(t.cart_coulomb, 1.0);
  EXPECT_EQ(t.friction.pivot_viscous, 0.0005);
  EXPECT_EQ(t.pivot_coulomb, 0.002);
  EXPECT_EQ(t.pole_segments, 1u);
}

TEST(UrdfTruth, TheShippedFileHasNoFrictionTipOrSegments) {
  const UrdfTruth t = load_urdf_truth(kShipped);
  EXPECT_EQ(t.tip_mass, 0.0);
  EXPECT_EQ(t.friction.cart_viscous, 0.0);
  EXPECT_EQ(t.cart_coulomb, 0.0);
  EXPECT_EQ(t.pole_segments, 1u);
}

TEST(UrdfTruth, AttachmentsFixedToTheCartAddTheirMass) {
  const UrdfTruth t = load_urdf_truth(variant(
      "cart_attachment", "</robot>",
      "<link name=\"motor\"><inertial><origin xyz=\"0.1 0 -0.02\"/><mass value=\"0.3\"/><inertia ixx=\"1e-4\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"1e-4\" iyz=\"0\" izz=\"1e-4\"/></inertial></link><joint name=\"motor_mount\" "
      "type=\"fixed\"><parent link=\"cart\"/><child link=\"motor\"/><origin xyz=\"0.1 0 0\"/></joint></robot>"));
  EXPECT_DOUBLE_EQ(t.params.cart_mass, 1.3);
}

// The shipped pole split into two rods of 0.05 kg and 0.25 m on a second
// revolute joint at the first's end.
std::string two_segment_urdf(const std::string& name, const std::string& second_origin) {
  std::string text = shipped_text();
  const auto replace = [&text](const std::string& from, const std::string& to) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  };
  replace("<origin xyz=\"0 0 0.25\" rpy=\"0 0 0\"/>\n      <mass value=\"0.1\"/>",
          "<origin xyz=\"0 0 0.125\" rpy=\"0 0 0\"/>\n      <mass value=\"0.05\"/>");
  replace("<inertia ixx=\"0.00208333333333333\" ixy=\"0\" ixz=\"0\"\n               iyy=\"0.00208333333333333\"",
          "<inertia ixx=\"0.000260416666666667\" ixy=\"0\" ixz=\"0\"\n               iyy=\"0.000260416666666667\"");
  replace("</robot>",
          "<link name=\"pole2\"><inertial><origin xyz=\"0 0 0.125\"/><mass value=\"0.05\"/><inertia "
          "ixx=\"0.000260416666666667\" ixy=\"0\" ixz=\"0\" iyy=\"0.000260416666666667\" iyz=\"0\" izz=\"0\"/>"
          "</inertial></link><joint name=\"bend\" type=\"revolute\"><parent link=\"pole\"/><child "
          "link=\"pole2\"/><origin xyz=\"" + second_origin + "\"/><axis xyz=\"0 -1 0\"/><limit lower=\"-1\" "
          "upper=\"1\" effort=\"0\" velocity=\"0\"/></joint></robot>");
  const std::filesystem::path path = std::filesystem::path(::testing::TempDir()) / ("cartpole_urdf_" + name + ".urdf");
  std::ofstream(path) << text;
  return path.string();
}

TEST(UrdfTruth, RevoluteJointsAlongThePoleMakeItsSegments) {
  const UrdfTruth t = load_urdf_truth(two_segment_urdf("two_segments", "0 0 0.25"));
  EXPECT_EQ(t.pole_segments, 2u);
  EXPECT_DOUBLE_EQ(t.params.pole_mass, 0.1);
  EXPECT_DOUBLE_EQ(t.params.pole_length, 0.5);
}

TEST(UrdfTruth, ASegmentJointOffTheEndOfTheRodBeforeIsRejected) {
  expect_error(two_segment_urdf("two_segments_gap", "0 0 0.3"),
               "joint 'bend' sits at (0, 0, 0.3) in 'pole'; a pole joint must sit at the end of the segment before");
}

TEST(UrdfTruth, APrismaticJointOnThePoleIsNotACartPole) {
  expect_error(variant("prismatic_on_pole", "</robot>",
                       "<link name=\"slide\"><inertial><mass value=\"0.01\"/><inertia ixx=\"0\" ixy=\"0\" "
                       "ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"/></inertial></link><joint name=\"slider2\" "
                       "type=\"prismatic\"><parent link=\"pole\"/><child link=\"slide\"/><axis xyz=\"0 0 1\"/>"
                       "<limit lower=\"0\" upper=\"1\" effort=\"0\" velocity=\"0\"/></joint></robot>"),
               "joint 'slider2' on the pole is not revolute; expected a cart-pole chain");
}

TEST(UrdfTruth, ATipOffThePoleTipOrWithInertiaIsRejected) {
  const std::string tip = "<link name=\"tip\"><inertial><mass value=\"0.02\"/><inertia ixx=\"INERTIA\" ixy=\"0\" "
                          "ixz=\"0\" iyy=\"INERTIA\" iyz=\"0\" izz=\"0\"/></inertial></link><joint name=\"tip_fix\" "
                          "type=\"fixed\"><parent link=\"pole\"/><child link=\"tip\"/><origin xyz=\"0 0 AT\"/>"
                          "</joint></robot>";
  const auto with = [&tip](const std::string& inertia, const std::string& at) {
    std::string t = tip;
    for (std::size_t p; (p = t.find("INERTIA")) != std::string::npos;) t.replace(p, 7, inertia);
    t.replace(t.find("AT"), 2, at);
    return t;
  };
  expect_error(variant("tip_midway", "</robot>", with("0", "0.3")),
               "tip 'tip' has its centre of mass at (0, 0, 0.3) m from the last joint; the truth models a point mass "
               "at the pole's tip (0, 0, 0.5)");
  expect_error(variant("tip_inertia", "</robot>", with("1e-5", "0.5")), "tip 'tip' has an inertia of its own");
}

TEST(UrdfTruth, NegativeJointFrictionIsRejected) {
  expect_error(variant("negative_damping", "<axis xyz=\"0 -1 0\"/>",
                       "<axis xyz=\"0 -1 0\"/><dynamics damping=\"-0.1\" friction=\"0\"/>"),
               "joint 'pole_hinge' <dynamics damping=\"-0.1\" friction=\"0\">; allowed: finite and >= 0");
}

}  // namespace
}  // namespace cartpole
