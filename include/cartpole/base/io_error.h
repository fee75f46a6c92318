#pragma once
// A failed file-system call, classified: what the user can fix (no space,
// no permission, read-only file system, a file where a folder should be, a
// dangling link, a missing folder) is an InputError (exit 2); anything else
// is a std::runtime_error (exit 1, an internal error).

#include <string>

namespace cartpole {

// True when errno value `err` names a problem of the environment the user can fix.
[[nodiscard]] bool is_user_fixable_errno(int err);
// Throws InputError or std::runtime_error "<what>: <strerror(err)>".
[[noreturn]] void throw_io_error(const std::string& what, int err);

}  // namespace cartpole
