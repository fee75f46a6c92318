#include "cartpole/base/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

#include "cartpole/base/errors.h"
#include "cartpole/base/io_error.h"

namespace cartpole {

namespace {

// Opens a fresh "<path>.tmp.<pid>.<n>" for writing; O_EXCL makes the name
// this call's own.
int open_unique_temp(const std::string& path, std::string& name) {
  const std::string stem = path + ".tmp." + std::to_string(::getpid()) + ".";
  for (unsigned n = 0;; ++n) {
    name = stem + std::to_string(n);
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) return fd;
    if (errno != EEXIST || n > 100000) throw_io_error("cannot write " + path, errno);
  }
}

bool write_all(int fd, std::string_view content) {
  while (!content.empty()) {
    const ssize_t n = ::write(fd, content.data(), content.size());
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    content.remove_prefix(static_cast<std::size_t>(n));
  }
  return true;
}

}  // namespace

std::string make_unique_temp(const std::string& path) {
  std::string name;
  ::close(open_unique_temp(path, name));
  return name;
}

bool is_temp_name(std::string_view name) {
  const std::size_t at = name.rfind(".tmp.");
  if (at == std::string_view::npos) return false;
  std::string_view rest = name.substr(at + 5);
  const std::size_t dot = rest.find('.');
  if (dot == std::string_view::npos || dot == 0 || dot + 1 == rest.size()) return false;
  for (std::size_t i = 0; i < rest.size(); ++i) {
    if (i != dot && (rest[i] < '0' || rest[i] > '9')) return false;
  }
  return true;
}

AtomicFileWriter::AtomicFileWriter(std::string path) : path_(std::move(path)) {
  fd_ = open_unique_temp(path_, temp_);
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;
  ::close(fd_);
  ::unlink(temp_.c_str());
}

void AtomicFileWriter::append(std::string_view content) {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::append after commit: " + path_);
  if (!write_all(fd_, content)) throw_io_error("cannot write " + path_, errno);
}

void AtomicFileWriter::commit() {
  if (fd_ < 0) throw std::logic_error("AtomicFileWriter::commit twice: " + path_);
  const bool synced = ::fsync(fd_) == 0;
  const int sync_errno = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) {
    const int err = !synced ? sync_errno : errno;
    ::unlink(temp_.c_str());
    throw_io_error("cannot write " + path_, err);
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    ::unlink(temp_.c_str());
    throw_io_error("cannot rename " + temp_ + " to " + path_, err);
  }
}

void write_file_atomically(const std::string& path, std::string_view content) {
  AtomicFileWriter file(path);
  file.append(content);
  file.commit();
}

int open_regular_file(const std::string& path, std::size_t& size) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; fstat then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) throw InputError(path + ": cannot open file (no such file)");
    throw InputError(path + ": cannot open file (" + std::string(std::strerror(errno)) + ")");
  }
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    const bool dir = S_ISDIR(st.st_mode);
    ::close(fd);
    throw InputError(path + (dir ? ": is a directory, expected a file" : ": not a regular file (a FIFO, device or socket)"));
  }
  size = static_cast<std::size_t>(st.st_size);
  return fd;
}

std::string read_file(const std::string& path, std::size_t max_bytes) {
  std::size_t size = 0;
  const int fd = open_regular_file(path, size);
  if (size > max_bytes) {
    ::close(fd);
    throw InputError(path + ": " + std::to_string(size) + " bytes, more than the " +
                     std::to_string(max_bytes >> 20) + " MiB allowed for this input");
  }
  std::string text(size, '\0');
  std::size_t got = 0;
  for (;;) {
    if (got == text.size()) {
      if (text.size() >= max_bytes) break;   // grew while read: stop at the cap
      text.resize(std::min(max_bytes, text.size() + 65536));
    }
    const ssize_t n = ::read(fd, text.data() + got, text.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      throw InputError(path + ": cannot read file (" + std::string(std::strerror(err)) + ")");
    }
    if (n == 0) break;
    got += static_cast<std::size_t>(n);
  }
  ::close(fd);
  text.resize(got);
  return text;
}

}  // namespace cartpole
