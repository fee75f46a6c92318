#pragma once
// TrajectoryCsvReader: a trajectory.csv read a block of rows at a time, so
// memory does not grow with the file (the reader of compare's divergence
// and figures, and of anything else that only needs a pass over the rows).
// The same rules and messages as read_trajectory_csv (trajectory.h): a
// regular file only, a header with a 't' column, every row with the
// header's cells, every cell a number or empty (NaN), a last line ended by
// its newline; each error is an InputError naming the file and line.

#include <cstddef>
#include <functional>
#include <string>

#include "cartpole/sim/trajectory.h"

namespace cartpole {

// Rows per block for a pass over a file.
inline constexpr std::size_t kCsvBlockRows = 4096;

namespace csv_detail {
// The header's columns: the signals it adds to the loop's columns, and for
// each file column its Trajectory column.
struct CsvLayout {
  std::vector<std::string> signals;
  std::vector<std::size_t> mapping;
};
// Parses a header line. Throws InputError naming `path`.
[[nodiscard]] CsvLayout parse_csv_header(std::string_view line, const std::string& path);
// Parses data line `line_number` of `path` into row `row` of `trajectory`.
void parse_csv_row(std::string_view line, const CsvLayout& layout, const std::string& path,
                   std::size_t line_number, Trajectory& trajectory, std::size_t row);
}  // namespace csv_detail

class TrajectoryCsvReader {
 public:
  // Opens `path` and reads its header. Throws InputError.
  explicit TrajectoryCsvReader(std::string path);
  ~TrajectoryCsvReader();
  TrajectoryCsvReader(const TrajectoryCsvReader&) = delete;
  TrajectoryCsvReader& operator=(const TrajectoryCsvReader&) = delete;

  // A trajectory with the file's columns and no rows: the block read() fills.
  [[nodiscard]] Trajectory make_block() const { return Trajectory(layout_.signals); }
  // Replaces `block`'s rows (block from make_block()) by the file's next
  // rows, at most `max_rows`, and returns how many: 0 at the end of the file.
  std::size_t read(Trajectory& block, std::size_t max_rows);
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  // The next line without its "\n" (and "\r"); false at the end of the file.
  bool next_line(std::string_view& line, bool& terminated);

  std::string path_;
  int fd_ = -1;
  std::string buffer_;
  std::size_t begin_ = 0;  // unread bytes are buffer_[begin_, end_)
  std::size_t end_ = 0;
  bool eof_ = false;
  std::size_t line_number_ = 0;
  csv_detail::CsvLayout layout_;
};

// Reads two trajectory.csv files in lockstep, a block at a time, over the
// rows both have: visit(a, b, n) sees rows [0, n) of each block, row k of a
// beside row k of b. Throws InputError like the reader.
void read_in_lockstep(const std::string& csv_a, const std::string& csv_b,
                      const std::function<void(const Trajectory&, const Trajectory&, std::size_t)>& visit);

}  // namespace cartpole
