#pragma once
// A folder written as a whole: files go into a hidden staging folder
// "<parent>/.<name>.staging.<pid>.<n>" beside the target, and publish()
// swaps it into place (renameat2 RENAME_EXCHANGE, or two renames where the
// file system lacks it) and deletes the old folder. The target therefore
// holds either the old run or the new one, never a mix, and files the new
// run does not produce (an old video.mp4, old frames) are gone. Destroyed
// unpublished (an error, an interruption), the staging folder is removed.

#include <string>

namespace cartpole {

class StagedDir {
 public:
  // Creates the staging folder (and the target's parent). Throws InputError
  // naming `target` when that is not possible (read-only, a file in the way).
  StagedDir(std::string target, const std::string& option);
  ~StagedDir();
  StagedDir(const StagedDir&) = delete;
  StagedDir& operator=(const StagedDir&) = delete;

  // Where to write the files.
  [[nodiscard]] const std::string& path() const { return staging_; }
  [[nodiscard]] const std::string& target() const { return target_; }
  // Moves the staging folder to the target. Throws like the constructor.
  void publish();

 private:
  std::string target_;
  std::string option_;
  std::string staging_;
  bool published_ = false;
};

// True for a staging folder's name (".<name>.staging.<pid>.<n>").
[[nodiscard]] bool is_staging_name(const std::string& name);

// "<parent>/.<name><tail>" of `dir` ("a/b/" is "a/b"): a hidden file or
// folder beside it (its lock, its staging folders, a sweep in progress).
[[nodiscard]] std::string hidden_sibling(const std::string& dir, const std::string& tail);

// Moves the finished folder `staging` to `target` as a whole, as publish()
// does, and deletes what `target` held. Throws InputError naming `option`
// and `target`.
void swap_into_place(const std::string& staging, const std::string& target, const std::string& option);

}  // namespace cartpole
