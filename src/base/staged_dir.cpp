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
  const std::string stem = hidden_sibling(target_, ".staging." + std::to_string(::getpid()) + ".");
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
  swap_into_place(staging_, target_, option_);
  published_ = true;
}

std::string hidden_sibling(const std::string& dir, const std::string& tail) {
  const fs::path t(normal_target(dir));
  const fs::path parent = t.has_parent_path() ? t.parent_path() : fs::path(".");
  std::string hidden = ".";  // appended, not "." + name: GCC 12 warns falsely (-Wrestrict) on that form
  hidden += t.filename().string();
  hidden += tail;
  return (parent / hidden).string();
}

void swap_into_place(const std::string& staging, const std::string& target, const std::string& option) {
  std::error_code ec;
  const bool exists = fs::is_directory(fs::symlink_status(target, ec));
  if (!exists) {
    if (std::rename(staging.c_str(), target.c_str()) != 0) {
      throw_io_error(option + " " + target + ": cannot move the finished folder into place", errno);
    }
    return;
  }
  if (exchange(staging, target) == 0) {
    fs::remove_all(staging, ec);  // staging now holds the old folder
    return;
  }
  // No RENAME_EXCHANGE (EINVAL on some file systems): old aside, new in.
  const std::string old = staging + ".old";
  if (std::rename(target.c_str(), old.c_str()) != 0 || std::rename(staging.c_str(), target.c_str()) != 0) {
    throw_io_error(option + " " + target + ": cannot replace the folder", errno);
  }
  fs::remove_all(old, ec);
}

}  // namespace cartpole
