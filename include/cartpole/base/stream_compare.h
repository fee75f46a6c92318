#pragma once
// StreamCompare: an open file compared, byte for byte, with text handed to
// it piece by piece (a replay's rows as they are formatted), reading the
// file in bounded pieces as it goes: memory does not grow with the file.
// The first difference is kept as line, column and the two lines (each cut
// at kMaxShownLine bytes); after it, feed() compares nothing more.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

namespace cartpole {

struct TextDifference {
  std::size_t line = 0;    // 1-based
  std::size_t column = 0;  // 1-based byte column
  std::string saved;       // the file's line (empty past its end)
  std::string replayed;    // the text's line (empty past its end)
};

class StreamCompare {
 public:
  static constexpr std::size_t kMaxShownLine = 4096;
  // `fd` is read from its current offset, and not closed; `path` names it in errors.
  StreamCompare(int fd, std::string path) : fd_(fd), path_(std::move(path)) {}

  // Compares the next text.size() bytes of the file with `text`; false once
  // a difference has been found (this piece's or an earlier one's).
  bool feed(std::string_view text);
  // After the last piece: false when the file has more bytes than were fed.
  bool finish();
  [[nodiscard]] bool differs() const { return differs_; }
  [[nodiscard]] const TextDifference& difference() const { return difference_; }

 private:
  // Up to `n` more bytes of the file into buffer_ (fewer at its end).
  std::size_t fill(std::size_t n);
  // The rest of the file's current line, up to kMaxShownLine bytes.
  std::string rest_of_saved_line();
  void found(std::size_t at, std::string_view text);

  int fd_;
  std::string path_;
  std::string buffer_;          // bytes read from the file, not yet compared
  std::size_t line_ = 1;        // line of the next byte
  std::size_t column_ = 0;      // bytes of the current line before the next byte
  std::string line_prefix_;     // those bytes (equal on both sides), up to kMaxShownLine
  bool differs_ = false;
  TextDifference difference_;
};

}  // namespace cartpole
