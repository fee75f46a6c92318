#include "cartpole/analysis/progress.h"

#include <unistd.h>

namespace cartpole::analysis {

namespace {

ProgressMode stderr_mode() { return isatty(STDERR_FILENO) == 1 ? ProgressMode::kTerminal : ProgressMode::kLog; }

}  // namespace

ProgressLine::ProgressLine(std::string label, std::size_t total)
    : ProgressLine(std::move(label), total, stderr_mode(), stderr) {}

ProgressLine::ProgressLine(std::string label, std::size_t total, bool enabled)
    : ProgressLine(std::move(label), total, enabled ? ProgressMode::kTerminal : ProgressMode::kOff, stderr) {}

ProgressLine::ProgressLine(std::string label, std::size_t total, ProgressMode mode, std::FILE* out,
                           std::chrono::milliseconds log_interval)
    : label_(std::move(label)),
      total_(total),
      mode_(mode),
      out_(out),
      interval_(mode == ProgressMode::kTerminal ? std::chrono::milliseconds(200) : log_interval),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(std::size_t done) {
  if (mode_ == ProgressMode::kOff) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < interval_) return;
  last_draw_ = now;
  draw(done);
}

void ProgressLine::finish(std::size_t done) {
  if (mode_ == ProgressMode::kTerminal) {
    draw(done);
    std::fputc('\n', out_);
  } else if (mode_ == ProgressMode::kLog && lines_ > 0) {
    draw(done);
  }
}

void ProgressLine::draw(std::size_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  char left[32] = "-";
  if (rate > 0.0) std::snprintf(left, sizeof left, "%.0f s", static_cast<double>(total_ - done) / rate);
  if (mode_ == ProgressMode::kTerminal) {
    std::fprintf(out_, "\r%s: %zu/%zu %s  %.1f %s/s  %s left   ", label_.c_str(), done, total_, unit_.c_str(), rate,
                 unit_.c_str(), left);
  } else {
    std::fprintf(out_, "%s: %zu/%zu %s  %.1f %s/s  %s left\n", label_.c_str(), done, total_, unit_.c_str(), rate,
                 unit_.c_str(), left);
    ++lines_;
  }
  std::fflush(out_);
}

}  // namespace cartpole::analysis
