#pragma once
// Whether a program can be started, checked before the work that needs it:
// a name is looked up on PATH as posix_spawnp looks it up, a path (one
// holding a '/') is taken as it is.

#include <string>

namespace cartpole {

[[nodiscard]] bool program_exists(const std::string& program);

}  // namespace cartpole
