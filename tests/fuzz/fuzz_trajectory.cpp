#include <string>

#include "cartpole/base/errors.h"
#include "cartpole/sim/trajectory.h"
#include "fuzz_targets.h"

namespace cartpole::fuzz {

int trajectory(const std::uint8_t* data, std::size_t size) {
  try {
    const Trajectory t = parse_trajectory_csv(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    std::string csv;
    write_trajectory_csv(t, csv);
    (void)parse_trajectory_csv(csv, "fuzz-rewritten.csv");  // what we write we read
  } catch (const InputError&) {
  }
  return 0;
}

}  // namespace cartpole::fuzz
