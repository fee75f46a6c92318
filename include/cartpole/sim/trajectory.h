#pragma once
// Trajectory: one row per control period, columns as in trajectory.csv.
// Stored column-wise and preallocated by the rollout, so logging a sample is
// a store into reserved memory: no allocation and no formatting in the loop.
// A value a plant or controller does not have is NaN in memory and an empty
// field in the CSV.

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace cartpole {

enum class Column : std::size_t {
  kT,              // time [s]
  kX,              // cart position [m]
  kXDot,           // cart velocity [m/s]
  kTheta,          // pole angle from upright [rad]
  kThetaDot,       // pole angular velocity [rad/s]
  kThetaRef,       // reference x_d [rad]
  kThetaRefDot,    // reference rate [rad/s]
  kU,              // applied cart force [N]
  kDelta,          // true disturbance Delta at the sample [rad/s^2]
  kDeltaHat,       // controller's disturbance estimate [rad/s^2]
  kS,              // sliding surface s
  kSigma,          // sliding manifold sigma
  kRhoHat,         // adaptive bound estimate
  kUCommand,       // controller output before the actuator [N]
  kBRegularized,   // 1 when the nominal b(x) was regularised near |theta| = pi/2
  kDeltaLumped,    // what the nominal model misses over the period:
                   // (theta_dot_k+1 - theta_dot_k)/T - f(x_k) - b(x_k) u_k [rad/s^2]
  kCount
};

inline constexpr std::size_t kColumnCount = static_cast<std::size_t>(Column::kCount);

// CSV header names, in Column order.
inline constexpr std::array<std::string_view, kColumnCount> kColumnNames = {
    "t",     "x",     "x_dot", "theta",   "theta_dot", "theta_ref",  "theta_ref_dot",
    "u",     "delta", "delta_hat", "s",   "sigma",     "rho_hat",    "u_command",
    "b_regularized", "delta_lumped"};

class Trajectory {
 public:
  // Reserves room for `rows` samples.
  void reserve(std::size_t rows);
  // Appends a row of NaN values and returns its index.
  std::size_t add_row();
  void set(std::size_t row, Column c, double value) { column(c)[row] = value; }
  [[nodiscard]] double get(std::size_t row, Column c) const { return column(c)[row]; }
  [[nodiscard]] std::size_t rows() const { return columns_[0].size(); }
  [[nodiscard]] const std::vector<double>& column(Column c) const {
    return columns_[static_cast<std::size_t>(c)];
  }
  [[nodiscard]] std::vector<double>& column(Column c) {
    return columns_[static_cast<std::size_t>(c)];
  }

 private:
  std::array<std::vector<double>, kColumnCount> columns_;
};

// Writes the trajectory as CSV (header, then one line per row; shortest
// round-trip decimal for each value, empty for NaN).
void write_trajectory_csv(const Trajectory& trajectory, std::string& out);
// Parses a trajectory.csv. Columns are matched by header name; columns this
// build does not know are ignored, missing ones stay NaN.
// Throws InputError naming the file and line on malformed input.
[[nodiscard]] Trajectory read_trajectory_csv(const std::string& path);

}  // namespace cartpole
