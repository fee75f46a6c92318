// The recording reader (sim/recording.h) against hand-made files: units,
// signs, wrapping, rates by differences, and every refusal with its file,
// line and column; the replay controller's zero-order hold.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "cartpole/base/errors.h"
#include "cartpole/sim/recording.h"
#include "cartpole/sim/replay_controller.h"

namespace cartpole {
namespace {

constexpr double kPi = std::numbers::pi;

// A rig that logs milliseconds, millimetres, degrees clockwise-positive with
// 180 at upright, and a command in percent of 5 N.
RecordingFormat odd_rig() {
  RecordingFormat f;
  f.time_column = "ms";
  f.x_column = "pos_mm";
  f.x_dot_column = "";
  f.theta_column = "deg";
  f.theta_dot_column = "";
  f.command_column = "pct";
  f.time_scale = 1e-3;
  f.x_scale = 1e-3;
  f.theta_scale = -kPi / 180.0;
  f.theta_zero = 180.0;
  f.command_scale = 0.05;
  f.max_gap = 0.05;
  return f;
}

std::string message_of(const std::string& text, const RecordingFormat& f) {
  try {
    (void)parse_recording(text, "rig.csv", f);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Recording, ConvertsUnitsSignsAndTheAngleZero) {
  const std::string text =
      "# a comment line, then the header\n"
      "ms, pos_mm, deg, pct\n"
      "1000, 10, 190, 50\n"
      "1020, 12, 180, -100\n"
      "1040, 16, 170, 0\n";
  const Recording r = parse_recording(text, "rig.csv", odd_rig());
  ASSERT_EQ(r.size(), 3u);
  EXPECT_DOUBLE_EQ(r.t[0], 1.0);
  EXPECT_DOUBLE_EQ(r.t[2], 1.04);
  EXPECT_DOUBLE_EQ(r.state[0].x, 0.010);
  // 190 degrees clockwise-positive from a zero at 180: 10 degrees clockwise,
  // i.e. -10 degrees in the project's counter-clockwise convention.
  EXPECT_NEAR(r.state[0].theta, -10.0 * kPi / 180.0, 1e-15);
  EXPECT_NEAR(r.state[2].theta, 10.0 * kPi / 180.0, 1e-15);
  EXPECT_DOUBLE_EQ(r.command[0], 2.5);
  EXPECT_DOUBLE_EQ(r.command[1], -5.0);
  EXPECT_EQ(r.line[0], 3u);
  // Rates by central differences: (16 - 10) mm / 40 ms in the middle, one-sided at the ends.
  EXPECT_NEAR(r.state[1].x_dot, 0.15, 1e-12);
  EXPECT_NEAR(r.state[0].x_dot, 0.10, 1e-12);
  EXPECT_NEAR(r.state[1].theta_dot, (20.0 * kPi / 180.0) / 0.04, 1e-9);
}

TEST(Recording, WrapsTheAngleAndDifferentiatesAcrossTheWrap) {
  RecordingFormat f;
  f.theta_dot_column = "";
  f.x_dot_column = "";
  // The pole hanging, turning counter-clockwise through pi: 3.1 then -3.1 (wrapped by the rig).
  const std::string text = "t,x,theta,u_command\n0,0,3.1,0\n0.01,0,-3.1,0\n0.02,0,-2.9,0\n";
  const Recording r = parse_recording(text, "wrap.csv", f);
  EXPECT_NEAR(r.state[0].theta, 3.1, 1e-15);
  EXPECT_NEAR(r.state[1].theta, -3.1, 1e-15);
  // (-3.1 + 2 pi - 3.1) / 0.01 at the first row: the short way round, not -620 rad/s.
  EXPECT_NEAR(r.state[0].theta_dot, (2.0 * kPi - 6.2) / 0.01, 1e-9);
  EXPECT_NEAR(r.state[1].theta_dot, (2.0 * kPi - 6.0) / 0.02, 1e-9);
  // An angle beyond pi in the file is wrapped into (-pi, pi].
  const Recording big = parse_recording("t,x,theta,x_dot,theta_dot,u_command\n0,0,7,0,0,0\n1,0,-3.5,0,0,0\n",
                                        "big.csv", RecordingFormat{});
  EXPECT_NEAR(big.state[0].theta, 7.0 - 2.0 * kPi, 1e-15);
  EXPECT_NEAR(big.state[1].theta, -3.5 + 2.0 * kPi, 1e-15);
  EXPECT_DOUBLE_EQ(wrap_angle(-kPi), kPi);
}

TEST(Recording, RefusesAMissingColumnNamingItsKeyAndTheHeader) {
  const std::string m = message_of("# c\nms,pos_mm,deg\n0,0,180\n", odd_rig());
  EXPECT_EQ(m, "rig.csv:2: no column 'pct' (command_column); the header has: ms, pos_mm, deg");
}

TEST(Recording, RefusesANonNumberNamingFileLineAndColumn) {
  const std::string m = message_of("ms,pos_mm,deg,pct\n0,1,180,0\n20,abc,180,0\n", odd_rig());
  EXPECT_EQ(m, "rig.csv:3: column 2 'pos_mm' is not a finite number: 'abc'");
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,1,180,\n", odd_rig()),
            "rig.csv:2: column 4 'pct' is not a finite number: ''");
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,1,nan,0\n", odd_rig()),
            "rig.csv:2: column 3 'deg' is not a finite number: 'nan'");
}

TEST(Recording, RefusesTimeThatDoesNotIncrease) {
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,0,180,0\n20,0,180,0\n20,0,180,0\n", odd_rig()),
            "rig.csv:4: column 1 'ms': time 0.02 s does not increase (previous row: 0.02 s)");
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n40,0,180,0\n20,0,180,0\n", odd_rig()),
            "rig.csv:3: column 1 'ms': time 0.02 s does not increase (previous row: 0.04 s)");
}

TEST(Recording, RefusesAGapLongerThanTheBound) {
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,0,180,0\n20,0,180,0\n90,0,180,0\n", odd_rig()),
            "rig.csv:4: column 1 'ms': a gap of 0.07 s after the previous row is longer than max_gap = 0.05 s");
}

TEST(Recording, RefusesRowsOfTheWrongWidthAndFilesWithoutRows) {
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,0,180\n", odd_rig()), "rig.csv:2: 3 cells, the header has 4");
  EXPECT_EQ(message_of("ms,pos_mm,deg,pct\n0,0,180,0\n", odd_rig()),
            "rig.csv: 1 data rows; a recording needs at least 2");
  EXPECT_EQ(message_of("# only a comment\n", odd_rig()), "rig.csv: no header line (only comments or nothing)");
}

TEST(Replay, HoldsEachCommandFromItsRowToTheNextAndIsZeroAfterTheEnd) {
  const std::vector<double> t{10.0, 10.02, 10.05};
  const std::vector<double> u{1.0, -2.0, 3.0};
  std::size_t cursor = 0;
  EXPECT_EQ(held_command(t, u, 0.0, cursor), 1.0);
  EXPECT_EQ(held_command(t, u, 0.019, cursor), 1.0);
  EXPECT_EQ(held_command(t, u, 0.02, cursor), -2.0);  // a row's time reached in floating point
  EXPECT_EQ(held_command(t, u, 0.049, cursor), -2.0);
  EXPECT_EQ(held_command(t, u, 0.05, cursor), 3.0);
  EXPECT_EQ(held_command(t, u, 0.06, cursor), 0.0);
  EXPECT_EQ(held_command(t, u, 0.01, cursor), 1.0);  // going back in time
  EXPECT_EQ(held_command(t, u, -0.01, cursor), 0.0);
}

}  // namespace
}  // namespace cartpole
