#pragma once
// A controller's name as legends, tables and verdicts print it.

#include <string>

namespace cartpole {

// "AFTSMC-DO", "AFOTVSMC", "LQR", ...: the registered name in capitals.
[[nodiscard]] std::string controller_label(const std::string& controller);

}  // namespace cartpole
