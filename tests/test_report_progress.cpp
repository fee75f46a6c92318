// Progress on a non-terminal stream: whole lines, at most one per interval,
// nothing at all for a short command.
#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cartpole/analysis/progress.h"

namespace cartpole::analysis {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) out.append(buffer, n);
  return out;
}

TEST(ReportProgress, LogModeWritesALineAtMostEveryInterval) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  // A loaded machine may run the loop late or slowly: the bounds below hold
  // for any schedule, since they count the intervals that actually elapsed.
  std::size_t intervals = 0;
  {
    const auto start = std::chrono::steady_clock::now();
    ProgressLine p("sweep", 1000, ProgressMode::kLog, f, std::chrono::milliseconds(100));
    std::size_t done = 0;
    while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(450)) {
      p.update(++done % 1000);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    p.update(++done % 1000);  // 450 ms or more after the start: a line is due if none was written
    p.finish(1000);
    intervals = static_cast<std::size_t>((std::chrono::steady_clock::now() - start) / std::chrono::milliseconds(100));
  }
  const std::string text = contents(f);
  std::fclose(f);
  EXPECT_EQ(text.find('\r'), std::string::npos) << text;
  std::size_t lines = 0;
  for (char c : text) lines += c == '\n';
  EXPECT_GE(lines, 2u) << text;  // at least one interval's line, then the final line
  EXPECT_LE(lines, intervals + 1) << text;  // at most one a full interval
  EXPECT_NE(text.find("sweep: 1000/1000 rollouts"), std::string::npos) << text;
  EXPECT_NE(text.find("rollouts/s"), std::string::npos) << text;
  EXPECT_NE(text.find("left\n"), std::string::npos) << text;
}

// render counts frames: its line said "rollouts" for them.
TEST(ReportProgress, ItemsAreCountedByTheirName) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine p("render", 10, ProgressMode::kLog, f, std::chrono::milliseconds(0));
    p.count_as("frames");
    p.update(3);
  }
  const std::string text = contents(f);
  std::fclose(f);
  EXPECT_EQ(text.rfind("render: 3/10 frames  ", 0), 0u) << text;
  EXPECT_NE(text.find(" frames/s  "), std::string::npos) << text;
  EXPECT_EQ(text.find("rollouts"), std::string::npos) << text;
}

TEST(ReportProgress, AShortCommandPrintsNothingInLogMode) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressLine p("fixed-time", 10, ProgressMode::kLog, f);  // the 10 s default
    for (std::size_t i = 0; i < 10; ++i) p.update(i);
    p.finish(10);
  }
  EXPECT_EQ(contents(f), "");
  std::fclose(f);
}

}  // namespace
}  // namespace cartpole::analysis
