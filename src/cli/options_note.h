#pragma once
// The corner line of a rendered video: the run's non-default truth,
// actuator, sensor and track options, read from its scenario.toml, e.g.
// "truth.cart_coulomb = 1.0 N, actuator.u_max = 20.0 N". Empty when there are
// none or the folder has no readable scenario.toml (the video then has no line).

#include <string>

namespace cartpole::cli {

[[nodiscard]] std::string options_note(const std::string& run_dir);

}  // namespace cartpole::cli
