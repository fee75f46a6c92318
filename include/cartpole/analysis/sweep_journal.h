#pragma once
// A sweep in progress, append-only, so that an interrupted or killed sweep
// loses nothing it finished and resumes where it stopped. Until it is
// finished a sweep into `out` works in a hidden folder beside it,
// "<parent>/.<name>.pending" (pending_sweep_folder), and `out` keeps the
// earlier sweep whole (or, for a new folder, only its marker):
//
//   sweep.pending.json  {"sweep": describe_sweep(plan), "shard": ...}: what is
//                       being run, written before the first rollout; resume
//                       refuses different arguments
//   rollouts.csv        the sweep.csv header, then one line per finished
//                       rollout in the order they finish, each appended with
//                       one write() and flushed to disk (fdatasync) at most
//                       once a second and at the end
//
// Reading it back, a last line without its newline (torn by a crash) is
// dropped; any other malformed line is an error. When every rollout is
// done, sweep.csv, sweep.json and the plots are written into the pending
// folder from the rows in index order (the same bytes as an uninterrupted
// sweep), both journal files go, and the pending folder replaces `out` as a
// whole (base/staged_dir.h swap_into_place): a kill at any moment leaves
// `out` holding the old sweep or the new one, never a mix. (Earlier builds
// journalled in `out` itself; such a folder becomes the pending folder.)

#include <chrono>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "cartpole/analysis/sweep_description.h"
#include "cartpole/analysis/sweep_row.h"
#include "cartpole/analysis/sweep_spec.h"

namespace cartpole::analysis {

inline constexpr const char* kSweepPendingFile = "sweep.pending.json";
inline constexpr const char* kSweepJournalFile = "rollouts.csv";

// "<parent>/.<name>.pending" of the sweep folder `out`.
[[nodiscard]] std::string pending_sweep_folder(const std::string& out);

class SweepJournal {
 public:
  // Opens `dir`/rollouts.csv for appending, writing the header when it is
  // new. Throws InputError naming the file when it cannot be written.
  SweepJournal(const std::string& dir, const SweepColumns& columns);
  ~SweepJournal();
  SweepJournal(const SweepJournal&) = delete;
  SweepJournal& operator=(const SweepJournal&) = delete;

  // Thread-safe. Throws InputError (e.g. the disk is full).
  void append(const SweepRow& row);
  // Flushes to disk now.
  void sync();

 private:
  void write_line(const std::string& line);
  std::string path_;
  int fd_ = -1;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_sync_;
};

struct JournalContents {
  std::vector<SweepRow> rows;  // ascending index, each index once
  bool dropped_torn_line = false;
};

// Writes `dir`/sweep.pending.json for (sweep, shard), atomically. Throws
// like write_file_atomically.
void write_sweep_pending(const std::string& dir, const SweepDescription& sweep, const std::optional<Shard>& shard);
// Empty when `dir`/sweep.pending.json describes (sweep, shard); otherwise
// what differs first, for the message: "--shard", the first key of "sweep"
// whose value differs, or "sweep". Throws InputError naming the file when it
// is not valid JSON.
[[nodiscard]] std::string pending_sweep_difference(const std::string& dir, const SweepDescription& sweep,
                                                   const std::optional<Shard>& shard);

// Reads `dir`/rollouts.csv (absent: no rows). Throws InputError naming the
// file and line when a complete line is malformed or the header differs.
[[nodiscard]] JournalContents read_sweep_journal(const std::string& dir, const SweepColumns& columns);

}  // namespace cartpole::analysis
