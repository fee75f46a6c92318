#include "cartpole/base/stream_compare.h"

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "cartpole/base/errors.h"

namespace cartpole {

namespace {

constexpr std::size_t kReadPiece = 64 * 1024;

std::string cut(std::string_view text) {
  return std::string(text.substr(0, StreamCompare::kMaxShownLine));
}

}  // namespace

std::size_t StreamCompare::fill(std::size_t n) {
  while (buffer_.size() < n) {
    const std::size_t old = buffer_.size();
    const std::size_t want = std::max(kReadPiece, n - old);
    buffer_.resize(old + want);
    const ssize_t got = ::read(fd_, buffer_.data() + old, want);
    if (got < 0 && errno == EINTR) {
      buffer_.resize(old);
      continue;
    }
    if (got < 0) {
      const int err = errno;
      buffer_.resize(old);
      throw InputError(path_ + ": cannot read file (" + std::string(std::strerror(err)) + ")");
    }
    buffer_.resize(old + static_cast<std::size_t>(got));
    if (got == 0) break;
  }
  return std::min(n, buffer_.size());
}

std::string StreamCompare::rest_of_saved_line() {
  std::size_t scanned = 0;
  for (;;) {
    const std::size_t newline = buffer_.find('\n', scanned);
    if (newline != std::string::npos) return buffer_.substr(0, newline);
    if (buffer_.size() >= kMaxShownLine) return buffer_.substr(0, kMaxShownLine);
    scanned = buffer_.size();
    if (fill(buffer_.size() + 1) == scanned) return buffer_;  // the file ends in this line
  }
}

void StreamCompare::found(std::size_t at, std::string_view text) {
  differs_ = true;
  buffer_.erase(0, at);
  const std::size_t text_end = text.find('\n', at);
  difference_.line = line_;
  difference_.column = column_ + 1;
  difference_.saved = cut(line_prefix_ + rest_of_saved_line());
  difference_.replayed =
      cut(line_prefix_ + std::string(text.substr(at, text_end == std::string_view::npos ? text_end : text_end - at)));
}

bool StreamCompare::feed(std::string_view text) {
  if (differs_) return false;
  const std::size_t have = fill(text.size());
  const std::size_t same = static_cast<std::size_t>(
      std::mismatch(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(have), text.begin(), text.end())
          .second -
      text.begin());
  // Line and column of the first unequal byte, from the equal bytes before it.
  const std::string_view equal = text.substr(0, same);
  const std::size_t last_newline = equal.rfind('\n');
  if (last_newline == std::string_view::npos) {
    column_ += equal.size();
    line_prefix_.append(equal.substr(0, kMaxShownLine - std::min(kMaxShownLine, line_prefix_.size())));
  } else {
    line_ += static_cast<std::size_t>(std::count(equal.begin(), equal.end(), '\n'));
    column_ = equal.size() - last_newline - 1;
    line_prefix_.assign(equal.substr(last_newline + 1, kMaxShownLine));
  }
  if (same < text.size()) {
    found(same, text);
    return false;
  }
  buffer_.erase(0, same);
  return true;
}

bool StreamCompare::finish() {
  if (differs_) return false;
  if (fill(1) == 0) return true;
  found(0, {});
  return false;
}

}  // namespace cartpole
