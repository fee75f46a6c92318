#include "cartpole/base/io_error.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "cartpole/base/errors.h"

namespace cartpole {

bool is_user_fixable_errno(int err) {
  switch (err) {
    case ENOSPC: case EDQUOT: case EFBIG:             // the disk (or quota) is full
    case EACCES: case EPERM: case EROFS:             // permissions, read-only mounts
    case ENOTDIR: case EISDIR: case ELOOP:           // a file where a folder should be, link loops
    case ENOENT: case ENAMETOOLONG: case EEXIST:     // missing folders, bad names
    case ENOTEMPTY: case EXDEV: case EBUSY:          // folders in the way, other file systems
    case EMFILE: case ENFILE:                         // too many open files (ulimit)
      return true;
    default:
      return false;
  }
}

void throw_io_error(const std::string& what, int err) {
  const std::string message = what + ": " + std::strerror(err);
  if (is_user_fixable_errno(err)) throw InputError(message);
  throw std::runtime_error(message);
}

}  // namespace cartpole
