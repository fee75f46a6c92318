#pragma once
// Bad user input (scenario files, --set values, command options) is reported
// by throwing InputError with one complete line: what, where, allowed range.
// The CLI prints it as "error: <message>" and exits with code 2.

#include <stdexcept>
#include <string>

namespace cartpole {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace cartpole
