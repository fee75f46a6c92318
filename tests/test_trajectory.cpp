// Trajectory storage: one block, column c at c * capacity. Growing past the
// reserved rows, copying, truncating and copying rows keep every value of
// every column; and a rollout-sized trajectory made after another reuses
// the memory the first gave back instead of faulting in fresh pages.
#include <array>
#include <charconv>
#include <cmath>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <gtest/gtest.h>

#include "cartpole/sim/trajectory.h"

namespace cartpole {
namespace {

// A value unique to (row, column): the checks see any column or row mix-up.
double value_at(std::size_t row, std::size_t column) {
  return static_cast<double>(row) * 100.0 + static_cast<double>(column);
}

Trajectory filled(std::size_t rows, std::size_t reserved) {
  Trajectory tr({"sigma", "rho_hat"});
  tr.reserve(reserved);
  for (std::size_t r = 0; r < rows; ++r) {
    EXPECT_EQ(tr.add_row(), r);
    for (std::size_t c = 0; c < tr.column_count(); ++c) tr.set(r, c, value_at(r, c));
  }
  return tr;
}

void expect_values(const Trajectory& tr, std::size_t rows) {
  ASSERT_EQ(tr.rows(), rows);
  for (std::size_t c = 0; c < tr.column_count(); ++c) {
    const std::span<const double> column = tr.column(c);
    ASSERT_EQ(column.size(), rows);
    for (std::size_t r = 0; r < rows; ++r) ASSERT_EQ(column[r], value_at(r, c)) << "row " << r << " column " << c;
  }
}

TEST(Trajectory, GrowingPastTheReservedRowsKeepsEveryValue) {
  const Trajectory tr = filled(1000, 3);  // regrows 64, 128, ... 1024
  EXPECT_EQ(tr.column_count(), kBaseColumnCount + 2);
  expect_values(tr, 1000);
}

TEST(Trajectory, ANewRowIsNaNInEveryColumn) {
  Trajectory tr = filled(5, 5);
  const std::size_t r = tr.add_row();  // past the reserved rows
  for (std::size_t c = 0; c < tr.column_count(); ++c) EXPECT_TRUE(std::isnan(tr.column(c)[r])) << c;
}

TEST(Trajectory, AWholeRowLandsInColumnOrderAndTheSignalCountIsChecked) {
  Trajectory tr({"sigma", "rho_hat"});
  std::array<double, kBaseColumnCount> loop{};
  for (std::size_t c = 0; c < kBaseColumnCount; ++c) loop[c] = value_at(0, c);
  const std::array<double, 2> signals{value_at(0, kBaseColumnCount), value_at(0, kBaseColumnCount + 1)};
  EXPECT_EQ(tr.add_row(loop, signals), 0u);
  expect_values(tr, 1);
  EXPECT_EQ(tr.get(0, Column::kBRegularized), value_at(0, static_cast<std::size_t>(Column::kBRegularized)));
  try {
    tr.add_row(loop, std::span<const double>(signals).first(1));
    FAIL() << "one signal value for two signal columns was accepted";
  } catch (const std::logic_error& e) {
    EXPECT_STREQ(e.what(), "Trajectory::add_row: 1 signal values for 2 signal columns");
  }
  EXPECT_EQ(tr.rows(), 1u);
}

TEST(Trajectory, ACopyIsItsOwnAndEqual) {
  Trajectory original = filled(70, 200);
  const Trajectory copy = original;
  original.set(3, Column::kTheta, -1.0);
  expect_values(copy, 70);
  Trajectory assigned({"other"});
  assigned = copy;
  EXPECT_EQ(assigned.column_name(kBaseColumnCount), "sigma");
  expect_values(assigned, 70);
}

TEST(Trajectory, TruncateAndCopyRowMoveWholeRows) {
  Trajectory tr = filled(10, 10);
  tr.copy_row(7, 0);
  tr.truncate(1);
  ASSERT_EQ(tr.rows(), 1u);
  for (std::size_t c = 0; c < tr.column_count(); ++c) EXPECT_EQ(tr.column(c)[0], value_at(7, c));
  const std::size_t r = tr.add_row();  // the room is kept: a new row after the cut is NaN
  EXPECT_EQ(r, 1u);
  EXPECT_TRUE(std::isnan(tr.get(r, Column::kT)));
}

TEST(Trajectory, ColumnNamedFindsLoopColumnsAndSignalsOnly) {
  const Trajectory tr = filled(4, 4);
  const std::optional<std::span<const double>> rho = tr.column_named("rho_hat");
  ASSERT_TRUE(rho.has_value());
  EXPECT_EQ((*rho)[2], value_at(2, kBaseColumnCount + 1));
  ASSERT_TRUE(tr.column_named("theta").has_value());
  EXPECT_EQ((*tr.column_named("theta"))[3], value_at(3, static_cast<std::size_t>(Column::kTheta)));
  EXPECT_FALSE(tr.column_named("no_such_column").has_value());
}

// Each field, formatted on its own as the CSV promises: shortest round
// trip, empty for NaN.
std::string field(double v) {
  if (std::isnan(v)) return "";
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, v).ptr);
}

TEST(TrajectoryCsv, FieldsThatRepeatTheirTwinAreTheSameTextAsFormattedAlone) {
  // Rows where the measurements and the command repeat the truth and the
  // force (their text is copied), where they differ, where they differ only
  // in the sign of zero, and where the twin is NaN.
  Trajectory tr({"sigma"});
  const std::array<std::array<double, 4>, 4> rows{{{0.1, -2.5e-300, 1.0 / 3.0, 47.4},
                                                   {0.0, 1e21, -0.0, 3.0},
                                                   {NAN, 5.0, 0.25, NAN},
                                                   {-1.5, 2.0, 7e-5, 1e-7}}};
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const auto [x, theta, theta_dot, u] = rows[k];
    const bool same = k != 1 && k != 3;
    const double tiny = k == 3 ? 1e-12 : 0.0;
    const std::size_t r = tr.add_row();
    tr.set(r, Column::kX, x);
    tr.set(r, Column::kTheta, theta);
    tr.set(r, Column::kThetaDot, theta_dot);
    tr.set(r, Column::kU, u);
    tr.set(r, Column::kXMeas, same ? x : x + tiny);
    tr.set(r, Column::kThetaMeas, k == 1 ? -theta : theta + tiny);
    tr.set(r, Column::kThetaDotMeas, k == 1 ? 0.0 : theta_dot + tiny);  // row 1: 0 against -0
    tr.set(r, Column::kUCommand, same ? u : u + 1.0);
    tr.set(r, kBaseColumnCount, theta);  // a signal equal to theta is formatted, not copied
  }
  std::string expected;
  append_csv_header(tr, expected);
  for (std::size_t r = 0; r < tr.rows(); ++r) {
    for (std::size_t c = 0; c < tr.column_count(); ++c) {
      if (c > 0) expected += ',';
      expected += field(tr.column(c)[r]);
    }
    expected += '\n';
  }
  std::string csv;
  write_trajectory_csv(tr, csv);
  EXPECT_EQ(csv, expected);  // row 1: theta_dot is -0, its measurement 0
}

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// The experiment behind the one-block layout: a 2 s paper rollout's
// trajectory (2002 rows of 24 columns, 384 KB) made, filled and dropped
// again and again. As one block, glibc's allocator keeps it after the first
// rounds, so a later round touches no new page. As 24 vectors of 16 KB (the
// layout before), the same rounds faulted 61 pages each (610 in ten,
// measured with this count): glibc trimmed the top of its heap back to the
// kernel at every free, and the faults were ~20% of the bench's rollout.
// Sanitizer allocators quarantine freed memory, so the count means nothing
// there.
TEST(Trajectory, ARolloutSizedTrajectoryAfterAnotherFaultsInNoFreshPages) {
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
  GTEST_SKIP() << "sanitizer allocators do not reuse freed memory";
#else
  const std::vector<std::string> signals(8, "s");
  constexpr std::size_t kRows = 2002;
  auto round = [&] {
    Trajectory tr(signals);
    tr.reserve(kRows);
    for (std::size_t r = 0; r < kRows; ++r) tr.set(tr.add_row(), Column::kT, static_cast<double>(r));
    return tr.get(kRows - 1, Column::kT);
  };
  for (int warm = 0; warm < 3; ++warm) round();
  const long before = minor_faults();
  double last = 0.0;
  for (int i = 0; i < 10; ++i) last += round();
  const long faults = minor_faults() - before;
  EXPECT_EQ(last, 10.0 * (kRows - 1));
  EXPECT_LT(faults, 10) << "10 rounds of " << kRows * 24 * 8 / 4096 << " pages each";
#endif
}

}  // namespace
}  // namespace cartpole
