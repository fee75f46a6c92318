#pragma once
// PNG frame sequences (the frames' bytes come from encode_png, png_encode.h).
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
#include "cartpole/render/png_encode.h"

namespace cartpole {

// "frame_000042.png" for index 42 (1-based, as ffmpeg's image2 muxer expects).
[[nodiscard]] std::string frame_file_name(std::size_t index);

class PngSequenceWriter {
 public:
  // threads >= 1 workers; at most 2 * threads frames wait in the queue.
  // Errors name the frames as in `shown_dir` (default `dir`): the folder a
  // staging folder `dir` is published as.
  PngSequenceWriter(std::string dir, int threads, std::string shown_dir = "");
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
  std::string shown_dir_;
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
