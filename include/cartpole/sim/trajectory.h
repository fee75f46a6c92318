#pragma once
// Trajectory: one row per control period, columns as in trajectory.csv: the
// loop's own columns (Column), then the controller's telemetry signals,
// named as the controller declares them. Stored column-wise in one block
// (column c at c * capacity) that the rollout reserves up front, so logging
// a sample is a store into reserved memory: no allocation and no formatting
// in the loop. One block, because glibc keeps it in its heap from one
// rollout to the next; a small block per column it trims back to the
// kernel at every free and faults in again (tests/test_trajectory.cpp).
// A value a plant or controller does not have is NaN in memory and an
// empty field in the CSV.

#include <array>
#include <cstddef>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace cartpole {

// The loop's columns, first in every trajectory.
enum class Column : std::size_t {
  kT,              // time [s]
  kX,              // cart position [m]
  kXDot,           // cart velocity [m/s]
  kTheta,          // pole angle from upright [rad]
  kThetaDot,       // pole angular velocity [rad/s]
  kXMeas,          // cart position the controller saw [m]
  kXDotMeas,       // cart velocity the controller saw [m/s]
  kThetaMeas,      // pole angle the controller saw [rad]
  kThetaDotMeas,   // pole rate the controller saw [rad/s]
  kThetaRef,       // reference x_d [rad]
  kThetaRefDot,    // reference rate [rad/s]
  kU,              // applied cart force [N]
  kUCommand,       // controller output before the actuator [N]
  kDelta,          // true disturbance Delta at the sample [rad/s^2]
  kDeltaLumped,    // what the controller's nominal model misses over the period:
                   // (theta_dot_k+1 - theta_dot_k)/T - f(x_k) - b(x_k) u_k [rad/s^2]
  kBRegularized,   // 1 when the nominal b(x) was regularised near |theta| = pi/2
  kCount
};

inline constexpr std::size_t kBaseColumnCount = static_cast<std::size_t>(Column::kCount);

// CSV header names of the loop's columns, in Column order.
inline constexpr std::array<std::string_view, kBaseColumnCount> kBaseColumnNames = {
    "t",          "x",          "x_dot",      "theta",     "theta_dot", "x_meas",
    "x_dot_meas", "theta_meas", "theta_dot_meas", "theta_ref", "theta_ref_dot", "u",
    "u_command",  "delta",      "delta_lumped",   "b_regularized"};

// The CSV name of a loop column.
[[nodiscard]] constexpr std::string_view column_name(Column c) {
  return kBaseColumnNames[static_cast<std::size_t>(c)];
}

// The column of a flexible pole's bending joint `joint` (0 = the one
// nearest the pivot): "bend_1", "bend_2", ... (Plant::bending) [rad].
[[nodiscard]] std::string bending_column_name(std::size_t joint);

class Trajectory {
 public:
  // The loop's columns only. Not explicit: aggregates holding a Trajectory
  // (RolloutResult, RunOutcome) copy-list-initialise it from {} (clang
  // rejects that with an explicit default constructor).
  Trajectory() : Trajectory(std::vector<std::string>{}) {}
  // The loop's columns followed by one column per signal name.
  explicit Trajectory(const std::vector<std::string>& signal_names);

  Trajectory(const Trajectory& other);
  Trajectory& operator=(const Trajectory& other);
  Trajectory(Trajectory&&) noexcept = default;
  Trajectory& operator=(Trajectory&&) noexcept = default;
  ~Trajectory() = default;

  // Reserves room for `rows` samples.
  void reserve(std::size_t rows);
  // Appends a row of NaN values and returns its index.
  std::size_t add_row();
  // Appends a row: the loop's columns in Column order, then one value per
  // signal (signals.size() == column_count() - kBaseColumnCount); returns
  // its index. The rollout's way: one pass down the row, no NaN fill first.
  std::size_t add_row(const std::array<double, kBaseColumnCount>& loop, std::span<const double> signals);
  // Copies row `from` over row `to` (every column).
  void copy_row(std::size_t from, std::size_t to);
  // Keeps the first `rows` rows (rows <= this->rows()); capacity is kept.
  void truncate(std::size_t rows);
  void set(std::size_t row, Column c, double value) { set(row, static_cast<std::size_t>(c), value); }
  void set(std::size_t row, std::size_t column_index, double value) {
    values_[column_index * capacity_ + row] = value;
  }
  [[nodiscard]] double get(std::size_t row, Column c) const {
    return values_[static_cast<std::size_t>(c) * capacity_ + row];
  }
  [[nodiscard]] std::size_t rows() const { return rows_; }
  [[nodiscard]] std::size_t column_count() const { return names_.size(); }
  [[nodiscard]] const std::string& column_name(std::size_t index) const { return names_[index]; }
  [[nodiscard]] std::span<const double> column(Column c) const { return column(static_cast<std::size_t>(c)); }
  [[nodiscard]] std::span<const double> column(std::size_t index) const {
    return {values_.get() + index * capacity_, rows_};
  }
  // The index of the column named `name`, if there is one.
  [[nodiscard]] std::optional<std::size_t> find(std::string_view name) const;
  // The column named `name` (a loop column or a signal), if there is one.
  [[nodiscard]] std::optional<std::span<const double>> column_named(std::string_view name) const;

 private:
  // Moves the rows into a block of `capacity` rows a column.
  void regrow(std::size_t capacity);
  // Copies rows_ rows of every column from a block of `from_capacity` rows
  // a column into values_.
  void copy_rows(const double* from, std::size_t from_capacity);
  // Room for one more row; its first value (column 0).
  double* next_row();

  std::vector<std::string> names_;
  std::unique_ptr<double[]> values_;  // column c: values_[c * capacity_ + row], rows_ of them
  std::size_t capacity_ = 0;
  std::size_t rows_ = 0;
};

// Where a streaming rollout hands its finished rows (run_rollout with
// RolloutOptions::sink): rows [0, count) of `block`, in order, each call
// after the previous one's rows. A run's rows arrive in blocks, so memory
// does not grow with its duration.
class TrajectorySink {
 public:
  virtual ~TrajectorySink() = default;
  virtual void write(const Trajectory& block, std::size_t count) = 0;
};

// A sink that drops the rows: a rollout whose metrics are all that is kept.
class DiscardRows final : public TrajectorySink {
 public:
  void write(const Trajectory&, std::size_t) override {}
};

// Writes the trajectory as CSV (header, then one line per row; shortest
// round-trip decimal for each value, empty for NaN).
void write_trajectory_csv(const Trajectory& trajectory, std::string& out);
// The CSV header line of `trajectory`'s columns, appended to `out`.
void append_csv_header(const Trajectory& trajectory, std::string& out);
// Rows [first, first + count) as CSV lines, appended to `out`.
void append_csv_rows(const Trajectory& trajectory, std::size_t first, std::size_t count, std::string& out);
// Parses a trajectory.csv. The loop's columns are matched by header name
// (missing ones stay NaN); every other column is kept as a signal.
// Throws InputError naming the file and line on malformed input: a row with
// more or fewer cells than the header, a last line without its newline (a
// truncated file), a cell that is not a number. At most 1 GiB is read.
[[nodiscard]] Trajectory read_trajectory_csv(const std::string& path);
// The same, from text; `path` names it in messages.
[[nodiscard]] Trajectory parse_trajectory_csv(std::string_view text, const std::string& path);

}  // namespace cartpole
