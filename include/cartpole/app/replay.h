#pragma once
// Replay: re-run a saved run from its scenario.toml and compare, byte for
// byte, what `run` would write with the files in the folder: every file
// base/run_folder.h lists, in its order.

#include <cstddef>
#include <string>
#include <vector>

namespace cartpole {

struct FileDifference {
  std::string file;        // the differing file's name (base/run_folder.h)
  std::size_t line = 0;    // 1-based
  std::size_t column = 0;  // 1-based byte column
  std::string saved;       // the saved line (empty past the end)
  std::string replayed;    // the replayed line
};

struct ReplayResult {
  std::vector<std::string> compared;  // the files compared, in order
  bool identical = true;
  FileDifference first;  // set when !identical
};

// The first byte where `a` and `b` differ, as line and column; false when equal.
[[nodiscard]] bool first_difference(const std::string& a, const std::string& b, FileDifference& at);
// Throws InputError when `run_dir` is not a run folder or its scenario is invalid.
[[nodiscard]] ReplayResult replay_run(const std::string& run_dir);

}  // namespace cartpole
