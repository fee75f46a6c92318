#pragma once
// PNG output. encode_png() is a pure function of the image (stb_image_write),
// so the bytes of a frame never depend on threads or timing.
//
// PngSequenceWriter: In: frames pushed in increasing index order from one
// thread. Out: <dir>/frame_000001.png ... encoded on worker threads; each
// file is written under "<name>.tmp" and renamed into place in index order,
// so the folder always holds a gap-free prefix of complete frames.

#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/render/image.h"

namespace cartpole {

// How encode_png compresses, for a like-for-like comparison (the
// benchmark's ffmpeg floor): the zlib level, and the PNG row filter (0 none,
// 1 sub, 2 up, 3 average, 4 Paeth; -1 chosen per row, ffmpeg's "mixed").
inline constexpr int kPngZlibLevel = 8;  // stb_image_write's default
inline constexpr int kPngFilter = -1;    // stb_image_write's default

// PNG file bytes of an RGB image.
[[nodiscard]] std::string encode_png(const Image& image);
// "frame_000042.png" for index 42 (1-based, as ffmpeg's image2 muxer expects).
[[nodiscard]] std::string frame_file_name(std::size_t index);

class PngSequenceWriter {
 public:
  // threads >= 1 workers; at most 2 * threads frames wait in the queue.
  PngSequenceWriter(std::string dir, int threads);
  // Waits for the workers; a pending error is dropped (call finish() to see it).
  ~PngSequenceWriter();
  PngSequenceWriter(const PngSequenceWriter&) = delete;
  PngSequenceWriter& operator=(const PngSequenceWriter&) = delete;

  // Queues frame `index` (1-based, one more than the previous push). Blocks
  // while the queue is full. Rethrows a worker's error.
  void push(std::size_t index, Image image);
  // Waits until every queued frame is on disk; rethrows the first error.
  void finish();

 private:
  struct Job {
    std::size_t index = 0;
    Image image;
  };
  void work();
  void stop_workers();

  std::string dir_;
  std::size_t max_queued_ = 2;
  std::mutex mutex_;
  std::condition_variable changed_;  // queue, commit turn, error or stop changed
  std::deque<Job> queue_;
  std::size_t next_commit_ = 1;  // index whose rename is due next
  int workers_busy_ = 0;         // jobs taken from the queue and not yet done
  std::exception_ptr error_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;
};

}  // namespace cartpole
