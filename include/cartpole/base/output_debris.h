#pragma once
// What killed writers leave behind, removed by the next command on the same
// folder (claim_output_folder, output_folder.h, calls it once it holds the
// folder's lock):
//   beside it   ".<name>.staging.<pid>.<n>"     a staging folder (staged_dir.h)
//   in it       ".<run>.staging.<pid>.<n>"      a run's, in a compare or sweep folder
//               ".frames.staging.<pid>.<n>"     a render's frames (render_runs.h)
//               "<file>.tmp.<pid>.<n>"          a temporary (atomic_file.h)
//               "<file>.tmp.<pid>.<n>.log"      ffmpeg's log beside a video's, as
//                                               versions that kept it on disk left it
//               "<figure>.<png|svg|pdf>.tmp"    a picture gnuplot was drawing
// All but the last only when no process <pid> is running any more; the last
// always, since the lock says nobody is drawing in the folder.

#include <optional>
#include <string>
#include <string_view>
#include <sys/types.h>

namespace cartpole {

// The pid a staging folder's or a temporary's name holds, if it is one.
[[nodiscard]] std::optional<pid_t> debris_pid(std::string_view name);
// Removes the debris of `dir` listed above; errors are ignored (a file that
// cannot be removed stays, and the command goes on).
void remove_stale_debris(const std::string& dir);

}  // namespace cartpole
