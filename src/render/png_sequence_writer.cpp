#include "cartpole/render/png_sequence_writer.h"

#include <cerrno>
#include <cstdio>
#include <utility>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/io_error.h"

namespace cartpole {

std::string frame_file_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06zu.png", index);
  return name;
}

PngSequenceWriter::PngSequenceWriter(std::string dir, int threads, std::string shown_dir)
    : dir_(std::move(dir)), shown_dir_(shown_dir.empty() ? dir_ : std::move(shown_dir)), max_queued_(2 * static_cast<std::size_t>(std::max(1, threads))) {
  for (int i = 0; i < std::max(1, threads); ++i) workers_.emplace_back([this] { work(); });
}

PngSequenceWriter::~PngSequenceWriter() { stop_workers(); }

void PngSequenceWriter::stop_workers() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) {
    if (t.joinable()) t.join();
  }
  workers_.clear();
}

void PngSequenceWriter::push(std::size_t index, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return queue_.size() < max_queued_ || error_; });
  if (error_) std::rethrow_exception(error_);
  queue_.push_back(Job{index, std::move(image)});
  lock.unlock();
  changed_.notify_all();
}

void PngSequenceWriter::finish() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return (queue_.empty() && workers_busy_ == 0) || error_; });
  }
  stop_workers();
  if (error_) std::rethrow_exception(error_);
}

void PngSequenceWriter::work() {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return !queue_.empty() || stopping_ || error_; });
      if (error_ || queue_.empty()) return;  // stopping with nothing left, or failed
      job = std::move(queue_.front());
      queue_.pop_front();
      ++workers_busy_;
    }
    changed_.notify_all();  // room in the queue

    const std::string path = dir_ + "/" + frame_file_name(job.index);
    const std::string shown = shown_dir_ + "/" + frame_file_name(job.index);
    std::string tmp;
    try {
      const std::string png = encode_png(job.image);
      job.image = Image{};
      tmp = make_unique_temp(path);
      std::FILE* file = std::fopen(tmp.c_str(), "wb");
      if (file == nullptr) throw_io_error("cannot write " + shown, errno);
      const bool written = std::fwrite(png.data(), 1, png.size(), file) == png.size();
      if (std::fclose(file) != 0 || !written) {
        const int code = errno;
        std::remove(tmp.c_str());
        throw_io_error("cannot write " + shown, code);  // a full disk is exit 2 (io_error.h)
      }
      // Rename in index order: the folder only ever holds frames 1..k.
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return next_commit_ == job.index || error_; });
      if (error_) {
        std::remove(tmp.c_str());
      } else if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int code = errno;
        std::remove(tmp.c_str());
        throw_io_error("cannot rename " + tmp + " to " + path, code);
      } else {
        ++next_commit_;
      }
      --workers_busy_;
    } catch (...) {
      std::lock_guard lock(mutex_);
      if (!error_) error_ = std::current_exception();
      --workers_busy_;
    }
    changed_.notify_all();
  }
}

}  // namespace cartpole
