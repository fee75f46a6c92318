#include "cartpole/base/staged_dir.h"

#include <fcntl.h>
#include <linux/fs.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "cartpole/base/io_error.h"

namespace cartpole {

namespace fs = std::filesystem;

namespace {

std::string normal_target(const std::string& target) {
  fs::path p = fs::path(target).lexically_normal();
  if (!p.has_filename()) p = p.parent_path();
  return p.string();
}

int exchange(const std::string& a, const std::string& b) {
  return static_cast<int>(::syscall(SYS_renameat2, AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE));
}

}  // namespace

bool is_staging_name(const std::string& name) {
  return !name.empty() && name[0] == '.' && name.find(".staging.") != std::string::npos;
}

StagedDir::StagedDir(std::string target, const std::string& option)
    : target_(normal_target(target)), option_(option) {
  const fs::path t(target_);
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw_io_error(option_ + " " + target_ + ": cannot create " + parent.string(), ec.value());
  std::string hidden = ".";  // appended, not "." + name: GCC 12 warns falsely (-Wrestrict) on that form
  hidden += t.filename().string();
  hidden += ".staging." + std::to_string(::getpid()) + ".";
  const std::string stem = (parent / hidden).string();
  for (unsigned n = 0;; ++n) {
    const std::string candidate = stem + std::to_string(n);
    if (::mkdir(candidate.c_str(), 0755) == 0) {
      staging_ = candidate;
      return;
    }
    if (errno != EEXIST || n > 100000) {
      throw_io_error(option_ + " " + target_ + ": cannot create a folder in " + parent.string(), errno);
    }
  }
}

StagedDir::~StagedDir() {
  if (published_ || staging_.empty()) return;
  std::error_code ec;
  fs::remove_all(staging_, ec);
}

void StagedDir::publish() {
  std::error_code ec;
  const bool exists = fs::is_directory(fs::symlink_status(target_, ec));
  if (!exists) {
    if (std::rename(staging_.c_str(), target_.c_str()) != 0) {
      throw_io_error(option_ + " " + target_ + ": cannot move the finished folder into place", errno);
    }
    published_ = true;
    return;
  }
  if (exchange(staging_, target_) == 0) {
    // staging_ now holds the old folder.
    published_ = true;
    fs::remove_all(staging_, ec);
    return;
  }
  // No RENAME_EXCHANGE (EINVAL on some file systems): old aside, new in.
  const std::string old = staging_ + ".old";
  if (std::rename(target_.c_str(), old.c_str()) != 0 || std::rename(staging_.c_str(), target_.c_str()) != 0) {
    throw_io_error(option_ + " " + target_ + ": cannot replace the folder", errno);
  }
  published_ = true;
  fs::remove_all(old, ec);
}

}  // namespace cartpole
