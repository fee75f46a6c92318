#include "cartpole/render/video_writer.h"

#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "async_stdin_writer.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/io_error.h"
#include "cartpole/base/number_format.h"
#include "cartpole/base/program_path.h"
#include "cartpole/render/subprocess.h"
#include "yuv420.h"

namespace cartpole {

namespace {

// Frames handed to the sender thread and not yet written (one being
// written, one waiting): how far rendering may run ahead of ffmpeg.
constexpr std::size_t kFramesInFlight = 2;

// Everything ffmpeg wrote to its log so far.
std::string log_text(int fd) {
  std::string text;
  char buffer[4096];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    at += n;
  }
  return text;
}

// The last few lines of ffmpeg's log, for an error message.
std::string log_tail(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  std::string out;
  const std::size_t first = lines.size() > 4 ? lines.size() - 4 : 0;
  for (std::size_t i = first; i < lines.size(); ++i) out += (out.empty() ? "" : " | ") + lines[i];
  return out.empty() ? "no output" : out;
}

std::vector<std::string> ffmpeg_arguments(const VideoSettings& s, const std::string& output) {
  std::vector<std::string> argv = {s.ffmpeg_program,
                                   "-hide_banner",
                                   "-nostats",
                                   "-loglevel",
                                   "error",
                                   "-y",
                                   "-f",
                                   "rawvideo",
                                   "-pixel_format",
                                   "yuv420p",
                                   "-video_size",
                                   std::to_string(s.width) + "x" + std::to_string(s.height),
                                   "-framerate",
                                   format_number(s.fps),
                                   "-i",
                                   "pipe:0"};
  const std::vector<std::string> encoder = mp4_encoder_arguments(s, output);
  argv.insert(argv.end(), encoder.begin(), encoder.end());
  return argv;
}

// The error ffmpeg's log names that the user can fix (the disk full, a
// quota, a read-only file system, no permission), as an errno value; 0 if none.
int fixable_write_error(const std::string& log) {
  for (const int err : {ENOSPC, EDQUOT, EFBIG, EROFS, EACCES, EPERM}) {
    if (log.find(std::strerror(err)) != std::string::npos) return err;
  }
  return 0;
}

// Whether ffmpeg says it could not write the file's end. ffmpeg 5.1 exits 0
// then (a full disk: "Error writing trailer of ...: No space left on
// device"), leaving a truncated video.
bool end_not_written(const std::string& log) {
  return log.find("Error writing trailer") != std::string::npos || log.find("Error closing file") != std::string::npos;
}

// The message for an encoder that cannot be started because it is missing.
std::string missing_encoder(const std::string& program) {
  if (program.find('/') != std::string::npos) {
    return "--video needs the program '" + program +
           "', which does not exist: give an ffmpeg's path, or render PNG frames only with --frames";
  }
  return "--video needs the program '" + program +
         "', which is not on PATH: install it (Debian/Ubuntu: apt-get install ffmpeg), or render PNG frames only "
         "with --frames";
}

}  // namespace

std::vector<std::string> mp4_encoder_arguments(const VideoSettings& s, const std::string& output) {
  return {"-an",     "-c:v",    "libx264", "-preset",    "veryfast",   "-crf", std::to_string(s.crf),
          "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4",  output};
}

void require_video_encoder(const std::string& program) {
  if (!program_exists(program)) throw InputError(missing_encoder(program));
  // A program that is there but is no working ffmpeg (--ffmpeg /bin/false)
  // is refused now too, not after the first frame.
  CaptureResult version;
  try {
    version = run_and_capture({program, "-version"});
  } catch (const SpawnError& e) {
    throw InputError("--ffmpeg " + program + ": cannot start it (" + e.what() + ")");
  }
  if (version.exit_code != 0 || version.out.rfind("ffmpeg version", 0) != 0) {
    throw InputError("--ffmpeg " + program + ": `" + program + " -version` " +
                     (version.exit_code != 0 ? "exited " + std::to_string(version.exit_code)
                                             : std::string("does not say \"ffmpeg version\"")) +
                     ": not a working ffmpeg");
  }
}

VideoWriter::VideoWriter(const VideoSettings& settings, std::string path)
    : settings_(settings),
      path_(std::move(path)),
      tmp_path_(make_unique_temp(path_)) {
  if (settings_.width % 2 != 0 || settings_.height % 2 != 0) {
    std::remove(tmp_path_.c_str());
    throw InputError("--video needs an even --width and --height (H.264 yuv420p), got " +
                     std::to_string(settings_.width) + "x" + std::to_string(settings_.height));
  }
  log_fd_ = ::memfd_create("ffmpeg-log", MFD_CLOEXEC);
  if (log_fd_ < 0) {
    const int err = errno;
    std::remove(tmp_path_.c_str());
    throw_io_error("--video: cannot make a log for ffmpeg", err);
  }
  SpawnOptions options;
  options.pipe_stdin = true;
  options.stderr_fd = log_fd_;
  try {
    ffmpeg_ = std::make_unique<Subprocess>(ffmpeg_arguments(settings_, tmp_path_), options);
    sender_ = std::make_unique<AsyncStdinWriter>(*ffmpeg_, kFramesInFlight, settings_.stop);
  } catch (const SpawnError& e) {
    ::close(log_fd_);
    std::remove(tmp_path_.c_str());
    if (e.code() == ENOENT) throw InputError(missing_encoder(settings_.ffmpeg_program));
    throw InputError("--video: " + std::string(e.what()));
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) discard();
  ::close(log_fd_);
}

void VideoWriter::discard() {
  // The video is thrown away: ffmpeg need not encode the frames it holds
  // (its lookahead, ~0.5-1.5 s of CPU at 720p), and a frame still being
  // sent fails at once instead of waiting for ffmpeg to read it.
  if (ffmpeg_) ffmpeg_->kill();
  sender_.reset();
  if (ffmpeg_) {
    ffmpeg_->wait();
    ffmpeg_.reset();
  }
  std::remove(tmp_path_.c_str());
  finished_ = true;
}

void VideoWriter::fail(const std::string& what) {
  const std::string log = log_text(log_fd_);
  discard();
  if (const int err = fixable_write_error(log); err != 0) throw_io_error("cannot write " + path_, err);
  throw std::runtime_error(what + " (" + settings_.ffmpeg_program + ": " + log_tail(log) + ")");
}

void VideoWriter::write(const Image& frame) {
  if (finished_ || !ffmpeg_) throw std::logic_error("VideoWriter::write after finish");
  if (frame.width != settings_.width || frame.height != settings_.height) {
    throw std::logic_error("VideoWriter: frame size changed");
  }
  const bool queued = sender_->push(yuv420_size(frame.width, frame.height),
                                    [&](std::uint8_t* out) { rgb_to_yuv420(frame, out); });
  if (!queued && settings_.stop != nullptr && settings_.stop->load()) return;  // interrupted: not a failure
  if (!queued) {
    sender_.reset();
    const int code = ffmpeg_->wait();
    fail("ffmpeg stopped reading frames after " + std::to_string(frames_) + " (exit code " +
         std::to_string(code) + ")");
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (finished_) return;
  const bool sent = sender_->drain();
  sender_.reset();
  const int code = ffmpeg_->wait();
  if (!sent) fail("ffmpeg stopped reading frames (exit code " + std::to_string(code) + ")");
  if (code != 0) fail("ffmpeg failed with exit code " + std::to_string(code));
  if (end_not_written(log_text(log_fd_))) fail("ffmpeg could not finish the video");
  ffmpeg_.reset();
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    fail("cannot rename " + tmp_path_ + " to " + path_);
  }
  finished_ = true;
}

}  // namespace cartpole
