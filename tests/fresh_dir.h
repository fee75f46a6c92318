#pragma once
// A path for one test's files under the system's temporary folder: empty
// (removed if it was there) and named after this process, so that two
// suites running at once (a release and a sanitizer build, two users) never
// write the same folder.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace cartpole::testing {

inline std::string fresh_dir(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("cartpole_test_" + std::to_string(getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  return dir.string();
}

}  // namespace cartpole::testing
