#include "cartpole/sim/trajectory_csv_file.h"

namespace cartpole {

void TrajectoryCsvFile::write(const Trajectory& block, std::size_t count) {
  text_.clear();
  if (!header_written_) append_csv_header(block, text_);
  header_written_ = true;
  append_csv_rows(block, 0, count, text_);
  file_.append(text_);
}

}  // namespace cartpole
