#pragma once
// What a table shows in place of the metrics of a run that did not last its
// duration, so that they are never ranked against those of a completed run:
// "stopped at 0.85 s (track_limit)".

#include <cstdio>
#include <string>
#include <string_view>

namespace cartpole {

[[nodiscard]] inline std::string stopped_text(std::string_view status, double t) {
  char text[48];
  std::snprintf(text, sizeof text, "%.4g s", t);
  return "stopped at " + std::string(text) + " (" + std::string(status) + ")";
}

}  // namespace cartpole
