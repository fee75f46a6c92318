#pragma once
// VideoWriter: H.264 MP4 through the ffmpeg program. In: RGB frames of the
// size given at construction (both sides even, as yuv420p needs). Out: the
// MP4 at `path`, encoded into "<path>.tmp" and renamed by finish(); on any
// failure the .tmp is removed and nothing appears at `path`.
//
// ffmpeg is started with an argument vector (base/child_process.h, no shell) as
//   ffmpeg -f rawvideo -pixel_format yuv420p -video_size WxH -framerate F -i pipe:0
//          -c:v libx264 -preset veryfast -crf C -pix_fmt yuv420p -f mp4 <path>.tmp
// and its stderr goes to an in-memory file (memfd: not the disk it may have
// filled), quoted in the error if it fails. A failure to write the video
// that ffmpeg reports as a full disk, a quota, a read-only file system or a
// missing permission is an InputError naming the video (io_error.h, exit 2).

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "cartpole/render/image.h"
#include "cartpole/render/subprocess.h"

namespace cartpole {

class AsyncStdinWriter;

struct VideoSettings {
  int width = 0;      // [px], even
  int height = 0;     // [px], even
  double fps = 60.0;  // [1/s]
  int crf = 18;       // x264 quality, 0..51 (lower is better)
  std::string ffmpeg_program = "ffmpeg";
  // Set: write() stops waiting for ffmpeg and drops the frame; the caller
  // then stops too and the video is discarded (may be null).
  const std::atomic<bool>* stop = nullptr;
};

// ffmpeg's output arguments for `settings`, from "-an" to `output`: the
// encoder part of the command above, also used by the benchmark's floor.
[[nodiscard]] std::vector<std::string> mp4_encoder_arguments(const VideoSettings& settings,
                                                             const std::string& output);

// Throws VideoWriter's InputError for a missing `program` (not on PATH, or
// a path that does not exist), and InputError for one whose `-version`
// fails or does not say "ffmpeg version", so a command fails before its work.
void require_video_encoder(const std::string& program);

class VideoWriter {
 public:
  // Starts ffmpeg. Throws InputError saying how to install ffmpeg when the
  // program is not found.
  VideoWriter(const VideoSettings& settings, std::string path);
  // Without finish(): stops ffmpeg and removes the partial file.
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Converts one frame to yuv420p (BT.601, limited range, as ffmpeg would)
  // and queues it for a thread that writes it to ffmpeg, so the caller can
  // render the next one meanwhile. Throws
  // std::runtime_error (with ffmpeg's log) if ffmpeg has stopped reading.
  void write(const Image& frame);
  // Ends the stream, waits for ffmpeg and renames the file into place.
  // Throws std::runtime_error with ffmpeg's log if it failed.
  void finish();
  [[nodiscard]] std::size_t frames_written() const { return frames_; }

 private:
  [[noreturn]] void fail(const std::string& what);
  void discard();

  VideoSettings settings_;
  std::string path_;
  std::string tmp_path_;
  int log_fd_ = -1;  // ffmpeg's stderr (memfd)
  std::unique_ptr<Subprocess> ffmpeg_;
  std::unique_ptr<AsyncStdinWriter> sender_;  // feeds ffmpeg_ from its own thread
  std::size_t frames_ = 0;
  bool finished_ = false;
};

}  // namespace cartpole
