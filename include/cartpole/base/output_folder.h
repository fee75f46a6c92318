#pragma once
// Choosing and claiming a command's output folder.
//
// Every folder a command writes is marked with its kind in a small file
// ".cartpole-output" ("run", "sweep", "compare", "fixed-time", "render",
// "validate"). A command refuses (InputError, exit 2) an existing --out of
// another kind; `render` may also write into a "run" folder (its video and
// frames go beside the trajectory). A `run` replaces its folder as a whole
// (staged_dir.h), so it also refuses an unmarked folder that does not look
// like a run's (no trajectory.csv): nothing else is ever deleted.
//
// Without --out a command writes a new folder: the default name, or the
// first of "<name>-2", "<name>-3", ... that does not exist yet, so an
// earlier result is never overwritten.
//
// A --out that is a symbolic link to a folder stands for that folder: the
// claimed path is the link's target (resolved), which is locked, checked and
// written (a run replaces it), while the link itself is left pointing at it.
// Callers write to OutputFolder::path, never to the --out as given.
//
// Refused with the path named: a --out that is a file, a dangling symbolic
// link, under a file, or in a folder that cannot be written (read-only,
// no permission); and a folder another cartpole process holds (dir_lock.h).

#include <optional>
#include <string>

#include "cartpole/base/dir_lock.h"

namespace cartpole {

inline constexpr const char* kOutputMarker = ".cartpole-output";

struct OutputRequest {
  std::string out;           // --out as given; empty for the default
  std::string default_base;  // the default folder's name without a counter
  std::string kind;          // "run", "sweep", ...
  std::string option = "--out";
  bool latest_default = false;  // out empty: the newest existing default folder (sweep --resume)
};

struct OutputFolder {
  std::string path;
  DirLock lock;  // held until the command ends
};

// Validates, chooses and locks the folder (see above). Throws InputError.
[[nodiscard]] OutputFolder claim_output_folder(const OutputRequest& request);
// Writes `dir`/.cartpole-output. Throws like write_file_atomically.
void write_output_marker(const std::string& dir, const std::string& kind);
// The kind a folder is marked with, if any.
[[nodiscard]] std::optional<std::string> read_output_marker(const std::string& dir);
// Throws InputError unless `dir` is a usable output path for `option`:
// absent or a folder, not a dangling link, no file among its parents.
void check_output_path(const std::string& dir, const std::string& option);

}  // namespace cartpole
