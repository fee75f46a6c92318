#include "cartpole/analysis/progress.h"

#include <unistd.h>

#include <cstdio>

namespace cartpole::analysis {

ProgressLine::ProgressLine(std::string label, std::size_t total)
    : ProgressLine(std::move(label), total, isatty(STDERR_FILENO) == 1) {}

ProgressLine::ProgressLine(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)),
      total_(total),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void ProgressLine::update(std::size_t done) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_draw_ < std::chrono::milliseconds(200)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressLine::finish(std::size_t done) {
  if (!enabled_) return;
  draw(done);
  std::fputc('\n', stderr);
}

void ProgressLine::draw(std::size_t done) {
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done) / elapsed : 0.0;
  char left[32] = "-";
  if (rate > 0.0) std::snprintf(left, sizeof left, "%.0f s", static_cast<double>(total_ - done) / rate);
  std::fprintf(stderr, "\r%s: %zu/%zu rollouts  %.1f rollouts/s  %s left   ", label_.c_str(), done, total_, rate,
               left);
  std::fflush(stderr);
}

}  // namespace cartpole::analysis
