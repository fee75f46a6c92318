#pragma once
// TrajectoryCsvFile: a streaming rollout's rows written to trajectory.csv as
// they are finished: each block is formatted and written kRowsPerWrite rows
// at a time (one write() per piece, not per row), and the file is published
// whole by commit() (base/atomic_file.h). The bytes equal
// write_trajectory_csv of the whole trajectory.

#include <string>

#include "cartpole/base/atomic_file.h"
#include "cartpole/sim/trajectory.h"

namespace cartpole {

class TrajectoryCsvFile final : public TrajectorySink {
 public:
  explicit TrajectoryCsvFile(const std::string& path) : file_(path) {}
  // The first call also writes the header (the rollout always makes one,
  // at its end if not before, so even a run without rows has its header).
  void write(const Trajectory& block, std::size_t count) override;
  // fsync and rename into place; without it the file is never published.
  void commit() { file_.commit(); }

 private:
  // ~360 bytes a row (24 columns): ~180 kB per write() call.
  static constexpr std::size_t kRowsPerWrite = 512;
  AtomicFileWriter file_;
  std::string text_;  // the CSV of up to kRowsPerWrite rows, reused
  bool header_written_ = false;
};

}  // namespace cartpole
