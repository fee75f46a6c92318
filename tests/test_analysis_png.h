#pragma once
// PNG checks for the figure tests: the header's size, and (with stb_image)
// that the picture is not blank.

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#ifdef CARTPOLE_HAVE_STB
#include <stb_image.h>
#endif

namespace cartpole::testing {

struct PngInfo {
  bool valid = false;
  std::uint32_t width = 0;   // [px]
  std::uint32_t height = 0;  // [px]
  std::uintmax_t bytes = 0;
  double ink = -1.0;         // fraction of pixels that are not (near) white; -1 without stb
  std::size_t colours = 0;   // distinct colours among sampled pixels (0 without stb)
};

inline PngInfo inspect_png(const std::string& path) {
  PngInfo info;
  std::ifstream in(path, std::ios::binary);
  std::vector<unsigned char> head(24);
  if (!in.read(reinterpret_cast<char*>(head.data()), 24)) return info;
  static const unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  for (int i = 0; i < 8; ++i) {
    if (head[i] != kSignature[i]) return info;
  }
  if (head[12] != 'I' || head[13] != 'H' || head[14] != 'D' || head[15] != 'R') return info;
  const auto be32 = [&](int o) {
    return (std::uint32_t(head[o]) << 24) | (std::uint32_t(head[o + 1]) << 16) | (std::uint32_t(head[o + 2]) << 8) |
           std::uint32_t(head[o + 3]);
  };
  info.width = be32(16);
  info.height = be32(20);
  in.seekg(0, std::ios::end);
  info.bytes = static_cast<std::uintmax_t>(in.tellg());
  info.valid = true;
#ifdef CARTPOLE_HAVE_STB
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load(path.c_str(), &w, &h, &n, 3);
  if (pixels != nullptr) {
    std::size_t inked = 0;
    std::vector<std::uint32_t> seen;
    for (int i = 0; i < w * h; ++i) {
      const unsigned char* p = pixels + 3 * i;
      if (p[0] < 240 || p[1] < 240 || p[2] < 240) ++inked;
      if (i % 97 == 0) {
        const std::uint32_t c = (std::uint32_t(p[0]) << 16) | (std::uint32_t(p[1]) << 8) | p[2];
        bool found = false;
        for (std::uint32_t s : seen) found = found || s == c;
        if (!found && seen.size() < 4096) seen.push_back(c);
      }
    }
    info.ink = static_cast<double>(inked) / static_cast<double>(w * h);
    info.colours = seen.size();
    stbi_image_free(pixels);
  }
#endif
  return info;
}

}  // namespace cartpole::testing
