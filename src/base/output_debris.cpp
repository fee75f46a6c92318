#include "cartpole/base/output_debris.h"

#include <signal.h>

#include <array>
#include <cerrno>
#include <charconv>
#include <filesystem>
#include <vector>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/staged_dir.h"

namespace cartpole {

namespace {

namespace fs = std::filesystem;

// The digits right after `marker` in `name`, up to the next '.'.
std::optional<pid_t> pid_after(std::string_view name, std::string_view marker) {
  const std::size_t at = name.rfind(marker);
  if (at == std::string_view::npos) return std::nullopt;
  const std::string_view rest = name.substr(at + marker.size());
  pid_t pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  if (ec != std::errc() || end == rest.data() || end == rest.data() + rest.size() || *end != '.' || pid <= 0) {
    return std::nullopt;
  }
  return pid;
}

bool gone(pid_t pid) { return ::kill(pid, 0) != 0 && errno == ESRCH; }

bool ends_with(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

// gnuplot's "<figure>.<format>.tmp" (plot.cpp).
bool is_picture_temp(std::string_view name) {
  constexpr std::array<std::string_view, 3> kTails = {".png.tmp", ".svg.tmp", ".pdf.tmp"};
  for (std::string_view tail : kTails) {
    if (ends_with(name, tail) && name.size() > tail.size()) return true;
  }
  return false;
}

}  // namespace

std::optional<pid_t> debris_pid(std::string_view name) {
  if (is_staging_name(std::string(name))) return pid_after(name, ".staging.");
  if (ends_with(name, ".log")) name.remove_suffix(4);
  if (is_temp_name(name)) return pid_after(name, ".tmp.");
  return std::nullopt;
}

void remove_stale_debris(const std::string& dir) {
  std::error_code ec;
  const fs::path target(dir);
  const fs::path parent = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = "." + target.filename().string() + ".staging.";
  std::vector<fs::path> stale;
  for (const auto& e : fs::directory_iterator(parent, ec)) {
    const std::string name = e.path().filename().string();
    const std::optional<pid_t> pid = debris_pid(name);
    if (name.rfind(prefix, 0) == 0 && pid && gone(*pid)) stale.push_back(e.path());
  }
  if (fs::is_directory(fs::symlink_status(target, ec))) {
    for (auto it = fs::recursive_directory_iterator(target, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      if (it->is_symlink(ec)) continue;
      const std::string name = it->path().filename().string();
      const std::optional<pid_t> pid = debris_pid(name);
      if (it->is_directory(ec)) {
        // A run's staging folder inside a compare or sweep folder.
        if (is_staging_name(name) && pid && gone(*pid)) {
          stale.push_back(it->path());
          it.disable_recursion_pending();
        }
        continue;
      }
      if ((pid && gone(*pid)) || is_picture_temp(name)) stale.push_back(it->path());
    }
  }
  for (const fs::path& p : stale) fs::remove_all(p, ec);
}

}  // namespace cartpole
