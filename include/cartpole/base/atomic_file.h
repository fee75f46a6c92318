#pragma once
// Atomic file output: content is written to a temporary name unique to the
// process and the call ("<path>.tmp.<pid>.<n>", created with O_EXCL, so two
// threads or processes never share one), flushed to disk (fsync) and renamed
// over <path>. A reader never sees a half-written file; a crash leaves at
// most a stray temporary beside it.
//
// Input files: only regular files are read (a FIFO, a device or a folder is
// refused without blocking), and at most `max_bytes` of them.

#include <cstddef>
#include <string>
#include <string_view>

namespace cartpole {

// Caps of read_file: configuration-like inputs (scenario TOML, summary.json,
// sweep.json, URDF) and data files (trajectory.csv, sweep.csv, results).
inline constexpr std::size_t kMaxTextInputBytes = std::size_t{16} << 20;   // 16 MiB
inline constexpr std::size_t kMaxDataInputBytes = std::size_t{1} << 30;    // 1 GiB

// Creates an empty file "<path>.tmp.<pid>.<n>" with the first n that is
// free and returns its name. Throws like write_file_atomically.
[[nodiscard]] std::string make_unique_temp(const std::string& path);
// True when `name` (a file name, no folder) is one make_unique_temp gives.
[[nodiscard]] bool is_temp_name(std::string_view name);

// A file written piece by piece and published as a whole: the pieces go to
// "<path>.tmp.<pid>.<n>"; commit() fsyncs and renames it over <path>. A
// writer destroyed without commit() removes its temporary, so a failed or
// interrupted run leaves no partial <path>. Errors throw as
// write_file_atomically does.
class AtomicFileWriter {
 public:
  explicit AtomicFileWriter(std::string path);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  void append(std::string_view content);
  void commit();
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_;
  int fd_ = -1;
};

// Throws InputError naming the path for what the user can fix (no space, no
// permission, read-only, a file in the way; base/io_error.h), else
// std::runtime_error.
void write_file_atomically(const std::string& path, std::string_view content);
// Opens a regular file for reading (O_CLOEXEC; a FIFO or device is refused
// without blocking) and sets `size` to its length; the caller closes the
// descriptor. Throws InputError naming the path.
[[nodiscard]] int open_regular_file(const std::string& path, std::size_t& size);
// Reads a whole regular file of at most `max_bytes`; throws InputError
// naming the path if it is not one or cannot be read.
[[nodiscard]] std::string read_file(const std::string& path,
                                    std::size_t max_bytes = kMaxTextInputBytes);

}  // namespace cartpole
