#include "cartpole/sim/trajectory_csv_reader.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"

namespace cartpole {

namespace {

constexpr std::size_t kChunkBytes = std::size_t{1} << 20;    // one read()
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;  // a row longer than this is no trajectory.csv

}  // namespace

TrajectoryCsvReader::TrajectoryCsvReader(std::string path) : path_(std::move(path)) {
  std::size_t size = 0;
  fd_ = open_regular_file(path_, size);
  buffer_.resize(kChunkBytes);
  try {
    std::string_view header;
    bool terminated = true;
    if (!next_line(header, terminated)) header = {};
    layout_ = csv_detail::parse_csv_header(header, path_);
  } catch (...) {
    ::close(fd_);
    throw;
  }
}

TrajectoryCsvReader::~TrajectoryCsvReader() { ::close(fd_); }

bool TrajectoryCsvReader::next_line(std::string_view& line, bool& terminated) {
  for (;;) {
    const char* first = buffer_.data() + begin_;
    const void* nl = std::memchr(first, '\n', end_ - begin_);
    if (nl != nullptr || (eof_ && begin_ < end_)) {
      const char* last = nl != nullptr ? static_cast<const char*>(nl) : buffer_.data() + end_;
      terminated = nl != nullptr;
      line = std::string_view(first, static_cast<std::size_t>(last - first));
      begin_ += line.size() + (terminated ? 1 : 0);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      ++line_number_;
      return true;
    }
    if (eof_) return false;
    // Keep the unfinished line at the front and fill the rest.
    if (begin_ > 0) {
      std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
      end_ -= begin_;
      begin_ = 0;
    }
    if (end_ == buffer_.size()) {
      if (buffer_.size() >= kMaxLineBytes + 1) {
        throw InputError(path_ + ":" + std::to_string(line_number_ + 1) + ": a line longer than " +
                         std::to_string(kMaxLineBytes >> 20) + " MiB; not a trajectory.csv");
      }
      buffer_.resize(buffer_.size() + kChunkBytes);
    }
    const ssize_t n = ::read(fd_, buffer_.data() + end_, buffer_.size() - end_);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw InputError(path_ + ": cannot read file (" + std::string(std::strerror(errno)) + ")");
    if (n == 0) eof_ = true;
    end_ += static_cast<std::size_t>(n);
  }
}

std::size_t TrajectoryCsvReader::read(Trajectory& block, std::size_t max_rows) {
  block.truncate(0);
  std::string_view line;
  bool terminated = true;
  while (block.rows() < max_rows && next_line(line, terminated)) {
    if (!terminated) {
      throw InputError(path_ + ":" + std::to_string(line_number_) + ": truncated last line (no newline at its end)");
    }
    csv_detail::parse_csv_row(line, layout_, path_, line_number_, block, block.add_row());
  }
  return block.rows();
}

void read_in_lockstep(const std::string& csv_a, const std::string& csv_b,
                      const std::function<void(const Trajectory&, const Trajectory&, std::size_t)>& visit) {
  TrajectoryCsvReader reader_a(csv_a);
  TrajectoryCsvReader reader_b(csv_b);
  Trajectory a = reader_a.make_block();
  Trajectory b = reader_b.make_block();
  for (;;) {
    const std::size_t na = reader_a.read(a, kCsvBlockRows);
    const std::size_t nb = reader_b.read(b, kCsvBlockRows);
    const std::size_t n = std::min(na, nb);
    if (n > 0) visit(a, b, n);
    if (n < kCsvBlockRows) return;
  }
}

}  // namespace cartpole
