#include "cartpole/base/output_folder.h"

#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include "cartpole/base/run_folder.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/io_error.h"
#include "cartpole/base/output_debris.h"

namespace cartpole {

namespace fs = std::filesystem;

namespace {

bool compatible(const std::string& marked, const std::string& kind) {
  return marked == kind || (kind == "render" && marked == "run");
}

bool is_empty_dir(const std::string& dir) {
  std::error_code ec;
  return fs::is_empty(dir, ec) && !ec;
}

void check_kind(const std::string& dir, const OutputRequest& r) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec) || is_empty_dir(dir)) return;
  const std::optional<std::string> marked = read_output_marker(dir);
  if (marked && !compatible(*marked, r.kind)) {
    throw InputError(r.option + " " + dir + ": is the output of `" + *marked + "`, not of `" + r.kind +
                     "`: choose another folder");
  }
  if (!marked && r.kind == "run" && !fs::exists(run_file_path(dir, RunFile::kTrajectory), ec)) {
    throw InputError(r.option + " " + dir +
                     ": exists and is not a run folder (a run replaces its folder as a whole): choose another folder");
  }
}

// A real write: creating and removing a file, which also works as root.
void check_writable(const std::string& dir, const std::string& option) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  const std::string probe = make_unique_temp((fs::path(dir) / ".write-probe").string());
  ::unlink(probe.c_str());
  (void)option;
}

std::string numbered(const std::string& base, unsigned n) {
  return n == 1 ? base : base + "-" + std::to_string(n);
}

// A --out that is a symbolic link names the folder it points to: that
// folder is locked, checked and replaced, and the link is left as it is.
std::string through_link(const std::string& out) {
  std::error_code ec;
  if (!fs::is_symlink(fs::symlink_status(out, ec))) return out;
  const fs::path target = fs::canonical(out, ec);
  return ec ? out : target.string();
}

bool path_taken(const std::string& p) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(p, ec));
}

}  // namespace

void check_output_path(const std::string& dir, const std::string& option) {
  if (dir.empty()) throw InputError(option + ": the folder name is empty");
  std::error_code ec;
  const fs::file_status link = fs::symlink_status(dir, ec);
  if (fs::is_symlink(link) && !fs::exists(fs::status(dir, ec))) {
    throw InputError(option + " " + dir + ": is a dangling symbolic link (its target does not exist)");
  }
  if (fs::exists(link) && !fs::is_directory(fs::status(dir, ec))) {
    throw InputError(option + " " + dir + ": exists and is not a directory");
  }
  // The nearest existing ancestor must be a folder.
  fs::path p = fs::absolute(fs::path(dir), ec).lexically_normal();
  for (p = p.parent_path(); !p.empty(); p = p.parent_path()) {
    const fs::file_status s = fs::status(p, ec);
    if (fs::exists(s)) {
      if (!fs::is_directory(s)) {
        throw InputError(option + " " + dir + ": " + p.string() + " is a file, not a folder");
      }
      break;
    }
    if (p == p.root_path()) break;
  }
}

OutputFolder claim_output_folder(const OutputRequest& r) {
  OutputFolder folder;
  if (!r.out.empty()) {
    check_output_path(r.out, r.option);
    folder.path = through_link(r.out);
    folder.lock = DirLock(folder.path, r.option);
  } else if (r.latest_default) {
    unsigned last = 0;
    for (unsigned n = 1; path_taken(numbered(r.default_base, n)); ++n) last = n;
    if (last == 0) throw InputError(r.option + ": no folder " + r.default_base + " to resume; give --out");
    folder.path = numbered(r.default_base, last);
    check_output_path(folder.path, r.option);
    folder.lock = DirLock(folder.path, r.option);
  } else {
    for (unsigned n = 1;; ++n) {
      const std::string candidate = numbered(r.default_base, n);
      if (path_taken(candidate)) continue;
      check_output_path(candidate, r.option);
      DirLock lock;
      if (!DirLock::try_lock(candidate, r.option, lock)) continue;
      if (path_taken(candidate)) continue;  // taken while we locked
      folder.path = candidate;
      folder.lock = std::move(lock);
      break;
    }
  }
  check_kind(folder.path, r);
  check_writable(folder.path, r.option);
  remove_stale_debris(folder.path);  // held now: what killed writers left is nobody's
  return folder;
}

void write_output_marker(const std::string& dir, const std::string& kind) {
  write_file_atomically((fs::path(dir) / kOutputMarker).string(), kind + "\n");
}

std::optional<std::string> read_output_marker(const std::string& dir) {
  const fs::path file = fs::path(dir) / kOutputMarker;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) return std::nullopt;
  std::string text = read_file(file.string(), 4096);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  return text;
}

}  // namespace cartpole
