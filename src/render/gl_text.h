#pragma once
// TextRenderer: UTF-8 text in pixel coordinates (origin top-left, y down,
// as set up by the overlay's orthographic projection). Needs a current GL
// context for its lifetime.
//
// With a TrueType font (the first of `font_paths` that loads; DejaVu Sans on
// Debian) glyphs for ASCII, the degree sign and a few Greek letters are
// baked with stb_truetype into one alpha texture per pixel size. Without
// one it falls back to stb_easy_font's built-in strokes, ASCII only (θ is
// written "th", ° "deg").

#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cartpole {

struct Rgba {
  float r = 0.0F, g = 0.0F, b = 0.0F, a = 1.0F;  // 0..1
};

// Candidate font files, best first.
[[nodiscard]] std::vector<std::string> default_font_paths();

class TextRenderer {
 public:
  explicit TextRenderer(const std::vector<std::string>& font_paths = default_font_paths());
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  // Draws `text` with its baseline at (x, baseline) [px]; returns its width [px].
  float draw(std::string_view text, float x, float baseline, float size_px, const Rgba& colour);
  // Width of `text` at size_px [px].
  [[nodiscard]] float width(std::string_view text, float size_px);
  // Distance from the baseline up to the top of capitals, approximately [px].
  [[nodiscard]] float cap_height(float size_px) const;
  [[nodiscard]] bool has_truetype() const { return !font_data_.empty(); }

 private:
  struct Atlas;
  Atlas& atlas(float size_px);
  float draw_fallback(std::string_view text, float x, float baseline, float size_px,
                      const Rgba& colour);

  std::vector<unsigned char> font_data_;  // the .ttf file, empty when using the fallback
  std::map<int, std::unique_ptr<Atlas>> atlases_;  // by pixel size
};

}  // namespace cartpole
