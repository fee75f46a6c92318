// base/: unique temporaries, a full disk as an input error, regular files
// only, the TOML nesting pre-scan, staged folders and folder locks.
#include <fcntl.h>
#include <sys/file.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/dir_lock.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/base/toml_nesting.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("cartpole_base_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

TEST(AtomicFile, TemporariesAreUniquePerProcessAndCall) {
  const std::string dir = scratch("temps");
  const std::string a = make_unique_temp(dir + "/f");
  const std::string b = make_unique_temp(dir + "/f");
  EXPECT_NE(a, b);
  EXPECT_EQ(a, dir + "/f.tmp." + std::to_string(getpid()) + ".0");
  EXPECT_TRUE(is_temp_name(fs::path(b).filename().string()));
  EXPECT_FALSE(is_temp_name("f.tmp"));
  write_file_atomically(dir + "/f", "x");
  EXPECT_EQ(read_file(dir + "/f"), "x");
}

// In a child: 2 when writing past the file size limit is an InputError naming the file.
void write_past_the_size_limit(const std::string& dir) {
  std::signal(SIGXFSZ, SIG_IGN);
  rlimit limit{};
  limit.rlim_cur = limit.rlim_max = 4096;
  setrlimit(RLIMIT_FSIZE, &limit);
  try {
    write_file_atomically(dir + "/big", std::string(100000, 'x'));
  } catch (const InputError& e) {
    const bool named = std::string(e.what()).find(dir + "/big") != std::string::npos;
    std::_Exit(named && !fs::exists(dir + "/big") ? 2 : 3);
  }
  std::_Exit(1);
}

// A full disk (here: the file size limit, EFBIG) is the user's to fix: exit 2.
TEST(AtomicFile, AFullDiskIsAnInputError) {
  const std::string dir = scratch("full");
  EXPECT_EXIT(write_past_the_size_limit(dir), ::testing::ExitedWithCode(2), "");
}

TEST(AtomicFile, OnlyRegularFilesAreRead) {
  EXPECT_THROW((void)read_file("/dev/null"), InputError);
  EXPECT_THROW((void)read_file(fs::temp_directory_path().string()), InputError);
  const std::string dir = scratch("cap");
  std::ofstream(dir + "/f") << std::string(100, 'x');
  EXPECT_THROW((void)read_file(dir + "/f", 99), InputError);
  EXPECT_EQ(read_file(dir + "/f", 100).size(), 100u);
}

TEST(TomlNesting, CountsBracketsOutsideStringsAndComments) {
  EXPECT_NO_THROW(check_toml_nesting("a = [[1], {b = [2]}]\n[t]\n[[u]]\n", "x"));
  EXPECT_NO_THROW(check_toml_nesting("s = \"" + std::string(1000, '[') + "\"\n# " + std::string(1000, '{'), "x"));
  EXPECT_NO_THROW(check_toml_nesting("s = '''\n" + std::string(1000, '[') + "'''\n", "x"));
  EXPECT_THROW(check_toml_nesting("\na = " + std::string(33, '['), "x"), InputError);
  try {
    check_toml_nesting("\n\na = " + std::string(40, '{'), "f.toml");
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.toml:3:", 0), 0u) << e.what();
  }
}

// toml++ recurses once per part of a dotted key or header: 35,000 parts exhaust
// the stack (SIGSEGV) as surely as 35,000 brackets, so every form counts.
std::string dotted(std::size_t parts) {
  std::string key = "a";
  for (std::size_t i = 1; i < parts; ++i) key += ".a";
  return key;
}

TEST(TomlNesting, EveryPartOfADottedKeyOrHeaderCountsALevel) {
  for (const std::string& deep : {dotted(35000) + " = 1\n", "[" + dotted(35000) + "]\n", "[[" + dotted(35000) + "]]\n",
                                  "x = {" + dotted(35000) + " = 1}\n", "x = [{y = 1}, {" + dotted(35000) + " = 2}]\n",
                                  "[" + dotted(20) + "]\n" + dotted(20) + " = 1\n",  // header and key together
                                  "[" + dotted(10) + "]\nk = {" + dotted(10) + " = [[{" + dotted(10) + " = 1}]]}\n"}) {
    SCOPED_TRACE(deep.substr(0, 60));
    EXPECT_THROW(check_toml_nesting(deep, "x"), InputError);
  }
  // 32 levels in all are allowed, 33 are not, however they are split.
  EXPECT_NO_THROW(check_toml_nesting(dotted(32) + " = 1\n", "x"));
  EXPECT_THROW(check_toml_nesting(dotted(33) + " = 1\n", "x"), InputError);
  EXPECT_NO_THROW(check_toml_nesting("[" + dotted(16) + "]\n" + dotted(15) + " = [1]\n", "x"));
  EXPECT_THROW(check_toml_nesting("[" + dotted(16) + "]\n" + dotted(15) + " = [[1]]\n", "x"), InputError);
  // A later header starts again from the root; the line of the refusal is named.
  EXPECT_NO_THROW(check_toml_nesting("[" + dotted(30) + "]\nk = 1\n[b]\n" + dotted(30) + " = 1\n", "x"));
  try {
    check_toml_nesting("[t]\n\n" + dotted(40) + " = 1\n", "f.toml");
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("f.toml:3: arrays and tables nested deeper than 32", 0), 0u) << e.what();
  }
}

TEST(TomlNesting, DotsInValuesStringsAndQuotedKeysAreNotLevels) {
  std::string floats = "x = [";
  for (int i = 0; i < 1000; ++i) floats += "1.5, ";
  EXPECT_NO_THROW(check_toml_nesting(floats + "2.5]\nt = 1979-05-27T07:32:00.999\n", "x"));
  EXPECT_NO_THROW(check_toml_nesting("\"" + dotted(1000) + "\" = 1\n'" + dotted(1000) + "' = 2\n", "x"));
  EXPECT_NO_THROW(check_toml_nesting("[\"" + dotted(1000) + "\".b]\ns = \"\"\"\n" + dotted(1000) + " = 1\n\"\"\"\n", "x"));
  EXPECT_NO_THROW(check_toml_nesting("x = [\n  1.0,  # " + dotted(1000) + "\n  2.0,\n]\n" + dotted(30) + " = 1\n", "x"));
}

TEST(StagedDir, PublishReplacesTheWholeFolderAndAnAbandonedOneLeavesNothing) {
  const std::string root = scratch("staged");
  fs::create_directories(root + "/out");
  std::ofstream(root + "/out/old.txt") << "old";
  {
    StagedDir staged(root + "/out", "--out");
    std::ofstream(staged.path() + "/new.txt") << "new";
    EXPECT_TRUE(fs::exists(root + "/out/old.txt"));  // untouched until published
    staged.publish();
  }
  EXPECT_FALSE(fs::exists(root + "/out/old.txt"));
  EXPECT_TRUE(fs::exists(root + "/out/new.txt"));
  { StagedDir abandoned(root + "/out", "--out"); }
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(root)) entries += e.path().filename() != "out";
  EXPECT_EQ(entries, 0u);
}

// In a child: 2 when the parent's lock refuses it, naming the parent's pid.
void lock_again(const std::string& dir) {
  try {
    const DirLock second(dir, "--out");
  } catch (const InputError& e) {
    std::_Exit(std::string(e.what()).find("pid " + std::to_string(getppid())) != std::string::npos ? 2 : 3);
  }
  std::_Exit(1);
}

TEST(DirLock, ASecondHolderInAnotherProcessIsRefusedWithThePid) {
  const std::string root = scratch("lock");
  const DirLock held(root + "/out", "--out");
  EXPECT_EXIT(lock_again(root + "/out"), ::testing::ExitedWithCode(2), "");
}

// A holder caught between its flock and writing its pid: the message said
// "pid ?". (flock conflicts between two opens even in one process.)
TEST(DirLock, AHolderThatHasNotWrittenItsPidIsNamedSo) {
  const std::string root = scratch("lock_early");
  const std::string file = lock_file_of(root + "/out");
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  try {
    const DirLock second(root + "/out", "--out");
    ADD_FAILURE() << "not refused";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--out " + root + "/out: another cartpole process (which has not written its "
                                     "pid yet) is writing it; wait for it or choose another folder");
  }
  ::close(fd);
}

}  // namespace
}  // namespace cartpole
