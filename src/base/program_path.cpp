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

std::optional<std::string> find_program(const std::string& program) {
  if (program.find('/') != std::string::npos) {
    return executable(program) ? std::optional<std::string>(program) : std::nullopt;
  }
  const char* path = std::getenv("PATH");
  if (path == nullptr) return std::nullopt;
  std::string_view rest(path);
  while (true) {
    const std::size_t colon = rest.find(':');
    const std::string dir(rest.substr(0, colon));
    std::string file = (dir.empty() ? std::string(".") : dir) + "/" + program;
    if (executable(file)) return file;
    if (colon == std::string_view::npos) return std::nullopt;
    rest.remove_prefix(colon + 1);
  }
}

bool program_exists(const std::string& program) { return find_program(program).has_value(); }

}  // namespace cartpole
