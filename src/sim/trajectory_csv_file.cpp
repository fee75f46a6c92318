#include "cartpole/sim/trajectory_csv_file.h"

#include <algorithm>

namespace cartpole {

void TrajectoryCsvFile::write(const Trajectory& block, std::size_t count) {
  if (!header_written_) append_csv_header(block, text_);
  header_written_ = true;
  // Formatted and written kRowsPerWrite rows at a time: the text buffer
  // stays the same few hundred kB from the first block to the last, so
  // its pages are touched once, and it stays in cache. A block of no rows
  // still writes the header, if that is still to come.
  std::size_t first = 0;
  do {
    append_csv_rows(block, first, std::min(kRowsPerWrite, count - first), text_);
    file_.append(text_);
    text_.clear();
    first += kRowsPerWrite;
  } while (first < count);
}

}  // namespace cartpole
