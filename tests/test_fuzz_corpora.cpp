// Every seed and regression input of the fuzz targets, in the normal build:
// each must end in InputError or success, never a crash or another exception.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "fuzz/fuzz_targets.h"

namespace cartpole {
namespace {

namespace fs = std::filesystem;

void feed_corpus(const std::string& target, int (*entry)(const std::uint8_t*, std::size_t)) {
  const fs::path dir = fs::path(CARTPOLE_FUZZ_DIR) / target;
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file()) continue;
    std::ifstream in(e.path(), std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    const std::string bytes = s.str();
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()));
    ++files;
  }
  EXPECT_GT(files, 0u) << "no corpus in " << dir;
}

TEST(FuzzCorpora, Scenario) { feed_corpus("scenario", fuzz::scenario); }
TEST(FuzzCorpora, Trajectory) { feed_corpus("trajectory", fuzz::trajectory); }
TEST(FuzzCorpora, Urdf) { feed_corpus("urdf", fuzz::urdf); }
TEST(FuzzCorpora, SweepSpec) { feed_corpus("sweep_spec", fuzz::sweep_spec); }

}  // namespace
}  // namespace cartpole
