#pragma once
// A recording of a physical cart-pole: a CSV file of sampled states and the
// command the rig applied (docs/recordings.md). RecordingFormat is the
// column map: which column is t, x, x_dot, theta, theta_dot and the command,
// and how each converts to the project's units and signs
// (cartpole_params.h: x to the right, theta from upright, counter-clockwise
// positive, wrapped to (-pi, pi]; the command in N):
//   t         = time_scale * T
//   x         = x_scale * X,          x_dot     = x_scale * XD
//   theta     = wrap(theta_scale * (A - theta_zero)),
//   theta_dot = theta_scale * AD
//   command   = command_scale * U,    held from its row until the next
// An empty rate column (x_dot_column, theta_dot_column) is estimated by
// central differences of the (unwrapped) positions.
//
// Lines starting with '#' and blank lines are comments; the first other line
// is the header. A bad file throws InputError naming the file, the line and
// the column: a missing column, a row with too few or too many cells, a cell
// that is not a number, time that does not increase, a gap between rows
// longer than max_gap.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/base/params.h"
#include "cartpole/model/exact_model.h"

namespace cartpole {

struct RecordingFormat {
  // The defaults read the project's own trajectory.csv (t, x, ..., u_command in N).
  std::string time_column = "t";
  std::string x_column = "x";
  std::string x_dot_column = "x_dot";  // empty: central differences of x
  std::string theta_column = "theta";
  std::string theta_dot_column = "theta_dot";  // empty: central differences of theta
  std::string command_column = "u_command";  // the command before the actuator
  double time_scale = 1.0;     // s per unit of the time column
  double x_scale = 1.0;        // m per unit; negative when the file's x points left
  double theta_scale = 1.0;    // rad per unit (pi/180 for degrees); negative when clockwise is positive
  double theta_zero = 0.0;     // the angle column's value when the pole is upright (its units)
  double command_scale = 1.0;  // N per unit of the command column
  double max_gap = 1.0;        // longest allowed interval between rows [s]
};

// Describes every key (relative: the replay controller puts them in its table).
void describe_params(RecordingFormat& format, ParamVisitor& v);

struct Recording {
  std::string path;
  std::vector<double> t;                // [s], as recorded (not shifted to 0)
  std::vector<CartPoleState> state;     // project units and signs
  std::vector<double> command;          // [N], held over [t_k, t_{k+1})
  std::vector<std::size_t> line;        // the file line of each row
  [[nodiscard]] std::size_t size() const { return t.size(); }
};

// Reads a recording file (at most kMaxDataInputBytes). Throws InputError.
[[nodiscard]] Recording read_recording(const std::string& path, const RecordingFormat& format);
// Parses recording text; `origin` names it in messages.
[[nodiscard]] Recording parse_recording(std::string_view text, const std::string& origin,
                                        const RecordingFormat& format);

// theta wrapped to (-pi, pi].
[[nodiscard]] double wrap_angle(double theta);

}  // namespace cartpole
