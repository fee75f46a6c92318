#include "cartpole/base/program_path.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string_view>

namespace cartpole {

namespace {

bool executable(const std::string& file) {
  std::error_code ec;
  return access(file.c_str(), X_OK) == 0 && !std::filesystem::is_directory(file, ec);
}

}  // namespace

bool program_exists(const std::string& program) {
  if (program.find('/') != std::string::npos) return executable(program);
  const char* path = std::getenv("PATH");
  if (path == nullptr) return false;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    if (executable((dir.empty() ? std::string(".") : dir) + "/" + program)) return true;
    if (colon == std::string_view::npos) return false;
    rest.remove_prefix(colon + 1);
  }
}

}  // namespace cartpole
