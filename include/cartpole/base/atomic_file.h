#pragma once
// Atomic file output: content is written to "<path>.tmp" and renamed over
// <path>, so a reader never sees a half-written file and a crash leaves at
// most a stray .tmp beside it.

#include <string>
#include <string_view>

namespace cartpole {

// Throws std::runtime_error naming the path when writing or renaming fails.
void write_file_atomically(const std::string& path, std::string_view content);
// Reads a whole file; throws InputError naming the path if it cannot be read.
[[nodiscard]] std::string read_file(const std::string& path);

}  // namespace cartpole
