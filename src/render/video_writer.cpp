#include "cartpole/render/video_writer.h"

#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"

namespace cartpole {

namespace {

// The last few lines of ffmpeg's log, for an error message.
std::string log_tail(const std::string& path) {
  std::ifstream in(path);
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
  return {s.ffmpeg_program,
          "-hide_banner",
          "-nostats",
          "-loglevel",
          "error",
          "-y",
          "-f",
          "rawvideo",
          "-pixel_format",
          "rgb24",
          "-video_size",
          std::to_string(s.width) + "x" + std::to_string(s.height),
          "-framerate",
          format_number(s.fps),
          "-i",
          "pipe:0",
          "-an",
          "-c:v",
          "libx264",
          "-preset",
          "veryfast",
          "-crf",
          std::to_string(s.crf),
          "-pix_fmt",
          "yuv420p",
          "-movflags",
          "+faststart",
          "-f",
          "mp4",
          output};
}

}  // namespace

VideoWriter::VideoWriter(const VideoSettings& settings, std::string path)
    : settings_(settings),
      path_(std::move(path)),
      tmp_path_(make_unique_temp(path_)),
      log_path_(tmp_path_ + ".log") {
  if (settings_.width % 2 != 0 || settings_.height % 2 != 0) {
    std::remove(tmp_path_.c_str());
    throw InputError("--video needs an even --width and --height (H.264 yuv420p), got " +
                     std::to_string(settings_.width) + "x" + std::to_string(settings_.height));
  }
  SpawnOptions options;
  options.pipe_stdin = true;
  options.stderr_path = log_path_;
  try {
    ffmpeg_ = std::make_unique<Subprocess>(ffmpeg_arguments(settings_, tmp_path_), options);
  } catch (const SpawnError& e) {
    std::remove(log_path_.c_str());
    std::remove(tmp_path_.c_str());
    if (e.code() == ENOENT) {
      throw InputError("--video needs the program '" + settings_.ffmpeg_program +
                       "', which is not on PATH: install it (Debian/Ubuntu: apt-get install "
                       "ffmpeg), or render PNG frames only with --frames");
    }
    throw InputError("--video: " + std::string(e.what()));
  }
}

VideoWriter::~VideoWriter() {
  if (!finished_) discard();
}

void VideoWriter::discard() {
  if (ffmpeg_) {
    ffmpeg_->close_stdin();
    ffmpeg_->wait();
    ffmpeg_.reset();
  }
  std::remove(tmp_path_.c_str());
  std::remove(log_path_.c_str());
  finished_ = true;
}

void VideoWriter::fail(const std::string& what) {
  const std::string log = log_tail(log_path_);
  discard();
  throw std::runtime_error(what + " (" + settings_.ffmpeg_program + ": " + log + ")");
}

void VideoWriter::write(const Image& frame) {
  if (finished_ || !ffmpeg_) throw std::logic_error("VideoWriter::write after finish");
  if (frame.width != settings_.width || frame.height != settings_.height) {
    throw std::logic_error("VideoWriter: frame size changed");
  }
  if (!ffmpeg_->write_stdin(frame.rgb.data(), frame.rgb.size())) {
    const int code = ffmpeg_->wait();
    fail("ffmpeg stopped reading frames after " + std::to_string(frames_) + " (exit code " +
         std::to_string(code) + ")");
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (finished_) return;
  const int code = ffmpeg_->wait();
  if (code != 0) fail("ffmpeg failed with exit code " + std::to_string(code));
  ffmpeg_.reset();
  if (std::rename(tmp_path_.c_str(), path_.c_str()) != 0) {
    fail("cannot rename " + tmp_path_ + " to " + path_);
  }
  std::remove(log_path_.c_str());
  finished_ = true;
}

}  // namespace cartpole
