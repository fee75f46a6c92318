// The next command on a folder removes what killed writers left in it and
// beside it (base/output_debris.h), and nothing of a live process.
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/output_debris.h"
#include "cartpole/base/output_folder.h"
#include "dead_pid.h"
#include "fresh_dir.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

using testing::dead_pid;

TEST(OutputDebris, NamesGiveThePidOfTheirWriter) {
  EXPECT_EQ(debris_pid(".run.staging.123.0"), 123);
  EXPECT_EQ(debris_pid("trajectory.csv.tmp.45.2"), 45);
  EXPECT_EQ(debris_pid("video.mp4.tmp.67.0.log"), 67);
  EXPECT_FALSE(debris_pid("trajectory.csv"));
  EXPECT_FALSE(debris_pid("fig1.png.tmp"));
  EXPECT_FALSE(debris_pid("notes.tmp.x.0"));
  EXPECT_FALSE(debris_pid("run.log"));
}

TEST(OutputDebris, TheNextClaimRemovesWhatDeadWritersLeftAndKeepsTheRest) {
  const std::string root = testing::fresh_dir("output_debris");
  const std::string out = root + "/out";
  const std::string dead = std::to_string(dead_pid());
  const std::string alive = std::to_string(getpid());
  fs::create_directories(out + "/figures");
  fs::create_directories(out + "/.aftsmc-do-paper.staging." + dead + ".0");
  fs::create_directories(root + "/.out.staging." + dead + ".0");
  fs::create_directories(root + "/.out.staging." + alive + ".1");
  fs::create_directories(root + "/.other.staging." + dead + ".0");  // another folder's: not this claim's
  write_output_marker(out, "run");
  for (const std::string& f : std::vector<std::string>{"trajectory.csv", "trajectory.csv.tmp." + dead + ".0", "video.mp4.tmp." + dead + ".0",
                               "video.mp4.tmp." + dead + ".0.log", "video.mp4.tmp." + alive + ".0",
                               "figures/fig1.png.tmp", "figures/fig1.png", "notes.tmp"}) {
    write_file_atomically(out + "/" + f, "x");
  }
  const OutputFolder claimed = claim_output_folder({out, "", "run"});
  for (const std::string& f : std::vector<std::string>{"/.out.staging." + dead + ".0", "/out/trajectory.csv.tmp." + dead + ".0",
                               "/out/video.mp4.tmp." + dead + ".0", "/out/video.mp4.tmp." + dead + ".0.log",
                               "/out/figures/fig1.png.tmp", "/out/.aftsmc-do-paper.staging." + dead + ".0"}) {
    EXPECT_FALSE(fs::exists(root + f)) << f;
  }
  for (const std::string& f : std::vector<std::string>{"/.out.staging." + alive + ".1", "/.other.staging." + dead + ".0",
                               "/out/trajectory.csv", "/out/video.mp4.tmp." + alive + ".0", "/out/figures/fig1.png",
                               "/out/notes.tmp"}) {
    EXPECT_TRUE(fs::exists(root + f)) << f;
  }
}

}  // namespace
}  // namespace cartpole
