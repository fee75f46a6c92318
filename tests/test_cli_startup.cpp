// The program loads OSMesa (and with it LLVM's llvmpipe) only when it renders:
// cartpole_gl.so is dlopened at the first frame (src/render/renderer_loader.cpp).
// Linked directly, they cost every process start ~0.1 s and ~48 MiB of RSS.
// Bullet likewise only when a Bullet plant or validate needs it:
// cartpole_bullet.so (src/app/bullet_module.cpp), ~5 ms of every start.
// Checked on the binary itself: its DT_NEEDED entries, read from the ELF
// dynamic section.
#include <elf.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"

namespace cartpole {
namespace {

std::vector<std::string> needed_libraries(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  const std::string image((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  Elf64_Ehdr header;
  std::memcpy(&header, image.data(), sizeof header);
  std::vector<Elf64_Shdr> sections(header.e_shnum);
  std::memcpy(sections.data(), image.data() + header.e_shoff, header.e_shnum * sizeof(Elf64_Shdr));
  std::vector<std::string> needed;
  for (const Elf64_Shdr& section : sections) {
    if (section.sh_type != SHT_DYNAMIC) continue;
    const char* strings = image.data() + sections[section.sh_link].sh_offset;
    for (std::size_t off = 0; off + sizeof(Elf64_Dyn) <= section.sh_size; off += sizeof(Elf64_Dyn)) {
      Elf64_Dyn entry;
      std::memcpy(&entry, image.data() + section.sh_offset + off, sizeof entry);
      if (entry.d_tag == DT_NEEDED) needed.emplace_back(strings + entry.d_un.d_val);
    }
  }
  return needed;
}

TEST(Startup, TheProgramDoesNotLinkOsmesaLlvmOrBullet) {
  const std::vector<std::string> needed = needed_libraries(CARTPOLE_CLI_PATH);
  bool libstdcxx = false;
  for (const std::string& lib : needed) {
    EXPECT_EQ(lib.find("OSMesa"), std::string::npos) << lib;
    EXPECT_EQ(lib.find("LLVM"), std::string::npos) << lib;
    EXPECT_EQ(lib.find("Bullet"), std::string::npos) << lib;
    EXPECT_EQ(lib.find("LinearMath"), std::string::npos) << lib;
    libstdcxx = libstdcxx || lib.find("libstdc++") != std::string::npos;
  }
  EXPECT_TRUE(libstdcxx);  // the reader works
}

TEST(Startup, BulletRunsAndValidateStillWorkThroughTheModule) {
  const std::string out = testing::fresh_dir("startup_bullet");
  const auto run = testing::run_cli({"run", testing::kPaperScenario, "--plant", "bullet", "--set",
                                     "sim.duration=0.2", "--out", out + "/run"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("on bullet: ok"), std::string::npos) << run.out;
  const auto validate = testing::run_cli({"validate", "--duration", "1", "--out", out + "/validate"});
  ASSERT_EQ(validate.exit_code, 0) << validate.err;
}

TEST(Startup, AMissingBulletModuleIsOneErrorLineAndNoRunFolder) {
  const std::string out = testing::fresh_dir("startup_no_module") + "/run";
  ::setenv("CARTPOLE_BULLET_MODULE", "/nonexistent/cartpole_bullet.so", 1);
  const auto run = testing::run_cli({"run", testing::kPaperScenario, "--plant", "bullet", "--out", out});
  const auto paper = testing::run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set",
                                       "sim.duration=0.1", "--out", out + "-paper"});
  ::unsetenv("CARTPOLE_BULLET_MODULE");
  EXPECT_NE(run.exit_code, 0);
  EXPECT_EQ(run.err, "error: cannot load the Bullet module /nonexistent/cartpole_bullet.so: "
                     "/nonexistent/cartpole_bullet.so: cannot open shared object file: No such file or directory\n");
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(paper.exit_code, 0) << paper.err;  // the other plants never need it
}

TEST(Startup, RenderingStillWorksThroughTheModule) {
  const std::string out = testing::fresh_dir("startup_render");
  const auto run = testing::run_cli({"run", testing::kPaperScenario, "--plant", "paper", "--set",
                                     "sim.duration=0.1", "--render", "--out", out});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_TRUE(std::ifstream(out + "/frames/frame_000001.png").good());
}

}  // namespace
}  // namespace cartpole
