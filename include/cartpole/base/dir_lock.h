#pragma once
// One writer per output folder: an advisory lock (flock) held for the
// lifetime of the object on "<parent>/.<name>.lock", a file beside the
// folder (so that the lock survives the folder being replaced by a staged
// copy, staged_dir.h). The file holds the holder's pid. A second writer
// fails at once: InputError "<option> <dir>: another cartpole process (pid N)
// is writing it".

#include <string>

namespace cartpole {

class DirLock {
 public:
  DirLock() = default;
  // Creates the parent folder if needed. Throws InputError when the folder
  // is held or the lock file cannot be created.
  DirLock(const std::string& dir, const std::string& option);
  ~DirLock();
  DirLock(DirLock&& other) noexcept;
  DirLock& operator=(DirLock&& other) noexcept;
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

  // Like the constructor, but returns false instead of throwing when another
  // process holds the folder.
  [[nodiscard]] static bool try_lock(const std::string& dir, const std::string& option, DirLock& out);
  [[nodiscard]] bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// "<parent>/.<name>.lock" of `dir`.
[[nodiscard]] std::string lock_file_of(const std::string& dir);

}  // namespace cartpole
