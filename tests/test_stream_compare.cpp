// StreamCompare: a file compared with text fed in pieces, the first
// difference as line, column and both lines (base/stream_compare.h).
#include <fcntl.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/stream_compare.h"
#include "fresh_dir.h"

namespace cartpole {
namespace {

// The result of comparing a file holding `saved` with `pieces`.
struct Outcome {
  bool same = false;
  TextDifference difference;
};

Outcome compare(const std::string& saved, const std::vector<std::string>& pieces) {
  const std::string dir = testing::fresh_dir("stream_compare");
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/file";
  write_file_atomically(path, saved);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  StreamCompare c(fd, path);
  bool fed = true;
  for (const std::string& piece : pieces) fed = c.feed(piece) && fed;
  Outcome o;
  o.same = c.finish() && fed;
  o.difference = c.difference();
  ::close(fd);
  return o;
}

TEST(StreamCompare, EqualTextInAnyPiecesIsEqual) {
  EXPECT_TRUE(compare("a,b\n1,2\n3,4\n", {"a,", "b\n1", ",2\n3,4\n"}).same);
  EXPECT_TRUE(compare("", {}).same);
  EXPECT_TRUE(compare("x\n", {"", "x\n", ""}).same);
}

TEST(StreamCompare, TheFirstDifferenceIsGivenAsLineColumnAndBothLines) {
  // Line 3, column 3: the difference falls in the second piece, its line began in the first.
  const Outcome o = compare("a,b\n1,2\n3,4,5\n6\n", {"a,b\n1,2\n3", ",5,5\n6\n"});
  EXPECT_FALSE(o.same);
  EXPECT_EQ(o.difference.line, 3u);
  EXPECT_EQ(o.difference.column, 3u);
  EXPECT_EQ(o.difference.saved, "3,4,5");
  EXPECT_EQ(o.difference.replayed, "3,5,5");
}

TEST(StreamCompare, AShorterOrLongerFileDiffersWhereItEnds) {
  const Outcome shorter = compare("h\n1\n", {"h\n1\n2\n"});
  EXPECT_FALSE(shorter.same);
  EXPECT_EQ(shorter.difference.line, 3u);
  EXPECT_EQ(shorter.difference.column, 1u);
  EXPECT_EQ(shorter.difference.saved, "");
  EXPECT_EQ(shorter.difference.replayed, "2");
  const Outcome longer = compare("h\n1\n2\n", {"h\n", "1\n"});
  EXPECT_FALSE(longer.same);
  EXPECT_EQ(longer.difference.line, 3u);
  EXPECT_EQ(longer.difference.saved, "2");
  EXPECT_EQ(longer.difference.replayed, "");
}

// A saved line without end (a corrupt file) is shown cut, not read whole.
TEST(StreamCompare, ALongSavedLineIsShownCut) {
  const Outcome o = compare("h\n" + std::string(1 << 20, 'x'), {"h\n", "y\n"});
  EXPECT_FALSE(o.same);
  EXPECT_EQ(o.difference.line, 2u);
  EXPECT_EQ(o.difference.saved.size(), StreamCompare::kMaxShownLine);
  EXPECT_EQ(o.difference.replayed, "y");
}

}  // namespace
}  // namespace cartpole
