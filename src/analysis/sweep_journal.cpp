#include "cartpole/analysis/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "cartpole/app/json_text.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/io_error.h"
#include "cartpole/base/staged_dir.h"

namespace cartpole::analysis {

namespace fs = std::filesystem;

namespace {

// What a pending sweep must match on --resume: everything that decides the
// rows (not --jobs, --metric or --no-plots).
nlohmann::ordered_json pending_identity(const SweepDescription& sweep, const std::optional<Shard>& shard) {
  const std::string slice = shard ? std::to_string(shard->k) + "/" + std::to_string(shard->n) : std::string("none");
  return {{"sweep", to_json(sweep)}, {"shard", slice}};
}

// The first top-level key of "sweep" whose value differs, for the message.
std::string first_difference(const nlohmann::ordered_json& saved, const nlohmann::ordered_json& now) {
  if (saved.value("shard", "") != now.value("shard", "")) return "--shard";
  if (!saved.contains("sweep") || !saved["sweep"].is_object()) return "sweep";
  for (const auto& [key, value] : now["sweep"].items()) {
    if (!saved["sweep"].contains(key) || saved["sweep"][key] != value) return key;
  }
  return "sweep";
}

}  // namespace

std::string pending_sweep_folder(const std::string& out) { return hidden_sibling(out, ".pending"); }

void write_sweep_pending(const std::string& dir, const SweepDescription& sweep, const std::optional<Shard>& shard) {
  write_file_atomically((fs::path(dir) / kSweepPendingFile).string(), pending_identity(sweep, shard).dump(2) + "\n");
}

std::string pending_sweep_difference(const std::string& dir, const SweepDescription& sweep,
                                     const std::optional<Shard>& shard) {
  const std::string pending = (fs::path(dir) / kSweepPendingFile).string();
  nlohmann::ordered_json saved;
  try {
    saved = parse_ordered_json(read_file(pending));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(pending + ": not valid JSON (" + e.what() + ")");
  }
  const nlohmann::ordered_json now = pending_identity(sweep, shard);
  return saved == now ? std::string() : first_difference(saved, now);
}

SweepJournal::SweepJournal(const std::string& dir, const SweepColumns& columns)
    : path_((fs::path(dir) / kSweepJournalFile).string()), last_sync_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  if (fs::exists(path_, ec)) {
    // Drop a torn last line, so that the next line does not extend it.
    const std::string text = read_file(path_, kMaxDataInputBytes);
    const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (keep < text.size()) fs::resize_file(path_, keep, ec);
    if (ec) throw_io_error("cannot repair " + path_, ec.value());
  }
  const bool fresh = !fs::exists(path_, ec) || fs::file_size(path_, ec) == 0;
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw_io_error("cannot write " + path_, errno);
  if (fresh) {
    write_line(sweep_csv_header(columns) + "\n");
    sync();
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) {
    ::fdatasync(fd_);
    ::close(fd_);
  }
}

void SweepJournal::write_line(const std::string& line) {
  // O_APPEND and one write(): a line lands whole or (on a crash) torn at the end.
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw_io_error("cannot append to " + path_, n < 0 ? errno : ENOSPC);
    done += static_cast<std::size_t>(n);
  }
}

void SweepJournal::append(const SweepRow& row) {
  const std::string line = sweep_csv_line(row) + "\n";
  const std::lock_guard<std::mutex> lock(mutex_);
  write_line(line);
  const auto now = std::chrono::steady_clock::now();
  if (now - last_sync_ >= std::chrono::seconds(1)) {
    if (::fdatasync(fd_) != 0) throw_io_error("cannot flush " + path_, errno);
    last_sync_ = now;
  }
}

void SweepJournal::sync() {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (::fdatasync(fd_) != 0) throw_io_error("cannot flush " + path_, errno);
  last_sync_ = std::chrono::steady_clock::now();
}

JournalContents read_sweep_journal(const std::string& dir, const SweepColumns& columns) {
  JournalContents contents;
  const std::string path = (fs::path(dir) / kSweepJournalFile).string();
  std::error_code ec;
  if (!fs::exists(path, ec)) return contents;
  const std::string text = read_file(path, kMaxDataInputBytes);
  std::size_t start = 0;
  std::size_t line_no = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::string where = path + ":" + std::to_string(++line_no);
    if (nl == std::string::npos) {  // torn by a crash mid-append
      contents.dropped_torn_line = true;
      break;
    }
    const std::string_view line(text.data() + start, nl - start);
    start = nl + 1;
    if (line_no == 1) {
      const SweepColumns found = parse_sweep_csv_header(line, where);
      if (found.keys != columns.keys || found.metrics != columns.metrics) {
        throw InputError(where + ": the columns differ from this sweep's");
      }
      continue;
    }
    contents.rows.push_back(parse_sweep_csv_line(line, columns, where));
  }
  std::stable_sort(contents.rows.begin(), contents.rows.end(),
                   [](const SweepRow& a, const SweepRow& b) { return a.index < b.index; });
  contents.rows.erase(std::unique(contents.rows.begin(), contents.rows.end(),
                                  [](const SweepRow& a, const SweepRow& b) { return a.index == b.index; }),
                      contents.rows.end());
  return contents;
}

}  // namespace cartpole::analysis
