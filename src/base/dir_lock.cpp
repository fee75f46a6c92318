#include "cartpole/base/dir_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>
#include <utility>

#include "cartpole/base/errors.h"
#include "cartpole/base/io_error.h"
#include "cartpole/base/staged_dir.h"

namespace cartpole {

namespace fs = std::filesystem;

std::string lock_file_of(const std::string& dir) { return hidden_sibling(dir, ".lock"); }

namespace {

// Opens (creating) the lock file; -1 with `holder` set when another process has it.
int acquire(const std::string& dir, const std::string& option, std::string& holder) {
  const std::string file = lock_file_of(dir);
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  if (ec) throw_io_error(option + " " + dir + ": cannot create the parent folder " +
                             fs::path(file).parent_path().string(), ec.value());
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw_io_error(option + " " + dir + ": cannot create the lock file " + file, errno);
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int err = errno;
    if (err != EWOULDBLOCK) {
      ::close(fd);
      throw_io_error(option + " " + dir + ": cannot lock " + file, err);
    }
    // The holder writes its pid just after it locks: give it up to 0.2 s.
    char text[32] = {};
    ssize_t n = 0;
    for (int attempt = 0; attempt < 100 && (n = ::pread(fd, text, sizeof text - 1, 0)) <= 0; ++attempt) ::usleep(2000);
    ::close(fd);
    holder = n > 0 ? std::string(text, static_cast<std::size_t>(n)) : std::string();
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    return -1;
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const int err = errno;
    ::close(fd);
    throw_io_error(option + " " + dir + ": cannot write the lock file " + file, err);
  }
  return fd;
}

}  // namespace

DirLock::DirLock(const std::string& dir, const std::string& option) {
  std::string holder;
  fd_ = acquire(dir, option, holder);
  if (fd_ < 0) {
    throw InputError(option + " " + dir + ": another cartpole process (" +
                     (holder.empty() ? std::string("which has not written its pid yet") : "pid " + holder) +
                     ") is writing it; wait for it or choose another folder");
  }
}

bool DirLock::try_lock(const std::string& dir, const std::string& option, DirLock& out) {
  std::string holder;
  const int fd = acquire(dir, option, holder);
  if (fd < 0) return false;
  out = DirLock();
  out.fd_ = fd;
  return true;
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

DirLock::DirLock(DirLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

DirLock& DirLock::operator=(DirLock&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}

}  // namespace cartpole
