// A full disk: a small tmpfs mounted for the test (root only; skipped
// otherwise). render and compare say the disk is full (exit 2, one line,
// not ffmpeg's fault) and leave no folder of their own behind.
#include <sys/mount.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::line_count;
using testing::run_cli;

// A 64 KiB tmpfs at `dir`, unmounted when the test ends.
class SmallDisk {
 public:
  explicit SmallDisk(std::string dir) : dir_(std::move(dir)) {
    fs::create_directories(dir_);
    mounted_ = geteuid() == 0 && ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, "size=64k") == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;
  [[nodiscard]] bool mounted() const { return mounted_; }

 private:
  std::string dir_;
  bool mounted_ = false;
};

// Only the lock files: no folder, staging folder or temporary.
void expect_nothing_but_locks(const std::string& dir) {
  for (const auto& e : fs::directory_iterator(dir)) {
    EXPECT_EQ(e.path().extension(), ".lock") << e.path();
  }
}

// stderr without the progress lines ("render: 77/121 frames ..."), which a
// slow machine or build prints every 10 s (analysis/progress.h).
std::string without_progress(const std::string& err) {
  const std::regex progress(R"(^[a-z-]+: \d+/\d+ .*\n)", std::regex::multiline);
  return std::regex_replace(err, progress, "");
}

void expect_disk_full_error(const testing::CliResult& r) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(line_count(without_progress(r.err)), 1) << r.err;
  EXPECT_NE(r.err.find("No space left on device"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("ffmpeg"), std::string::npos) << r.err;
}

TEST(FullDisk, RenderAndCompareSayTheDiskIsFullAndLeaveNothing) {
  const std::string root = fresh_dir("full_disk");
  const std::string run = root + "/run";
  ASSERT_EQ(run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set", "sim.duration=2", "--out", run})
                .exit_code, 0);
  const std::string disk = root + "/disk";
  const SmallDisk small(disk);
  if (!small.mounted()) GTEST_SKIP() << "mounting a tmpfs needs root";
  if (std::system("ffmpeg -version > /dev/null 2>&1") == 0) {
    SCOPED_TRACE("render --video");
    const auto r = run_cli({"render", run, "--video", "--out", disk + "/video"});
    expect_disk_full_error(r);
    EXPECT_NE(r.err.find("cannot write " + disk + "/video/video.mp4"), std::string::npos) << r.err;
  }
  {
    SCOPED_TRACE("render --frames");
    const auto r = run_cli({"render", run, "--frames", "--out", disk + "/frames"});
    expect_disk_full_error(r);
    EXPECT_NE(r.err.find("cannot write " + disk + "/frames/frames/frame_0000"), std::string::npos) << r.err;
  }
  {
    SCOPED_TRACE("compare");
    expect_disk_full_error(run_cli({"compare", testing::kPaperScenario, "--plants", "paper,exact", "--set",
                                    "sim.duration=3", "--out", disk + "/compare"}));
  }
  expect_nothing_but_locks(disk);
}

}  // namespace
}  // namespace cartpole
