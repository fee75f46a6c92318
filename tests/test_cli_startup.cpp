// The program loads OSMesa (and with it LLVM's llvmpipe) only when it renders:
// cartpole_gl.so is dlopened at the first frame (src/render/renderer_loader.cpp).
// Linked directly, they cost every process start ~0.1 s and ~48 MiB of RSS.
// Checked on the binary itself: its DT_NEEDED entries, read from the ELF
// dynamic section.
#include <elf.h>

#include <cstring>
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

TEST(Startup, TheProgramDoesNotLinkOsmesaOrLlvm) {
  const std::vector<std::string> needed = needed_libraries(CARTPOLE_CLI_PATH);
  ASSERT_FALSE(needed.empty());  // the reader works: Bullet and libstdc++ at least
  bool bullet = false;
  for (const std::string& lib : needed) {
    EXPECT_EQ(lib.find("OSMesa"), std::string::npos) << lib;
    EXPECT_EQ(lib.find("LLVM"), std::string::npos) << lib;
    bullet = bullet || lib.find("BulletDynamics") != std::string::npos;
  }
  EXPECT_TRUE(bullet);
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
