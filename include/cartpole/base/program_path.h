#pragma once
// Whether a program can be started, checked before the work that needs it:
// a name is looked up on PATH as posix_spawnp looks it up, a path (one
// holding a '/') is taken as it is.

#include <optional>
#include <string>

namespace cartpole {

// The file that starting `program` executes: the path itself, or the first
// executable `<dir>/<program>` of PATH's folders (an empty one is "."); none
// when there is no such file.
[[nodiscard]] std::optional<std::string> find_program(const std::string& program);
[[nodiscard]] bool program_exists(const std::string& program);

}  // namespace cartpole
