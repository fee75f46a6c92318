// Text overlay: the TrueType path (DejaVu Sans when installed) and the
// stb_easy_font fallback both put readable ink where asked.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "cartpole/render/image.h"
#include "cartpole/render/offscreen_target.h"
#include "cartpole/render/osmesa_context.h"
#include "gl_headers.h"
#include "gl_text.h"
#include "overlay_painter.h"

namespace cartpole {
namespace {

// Draws black text on white at (10, 30) and returns the picture.
Image draw_text(TextRenderer& text, const std::string& s, float* width) {
  OffscreenTarget target(200, 50, 0);
  glClearColor(1.0F, 1.0F, 1.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  OverlayPainter overlay(text);
  overlay.begin(200, 50);
  *width = text.draw(s, 10.0F, 30.0F, 20.0F, Rgba{0.0F, 0.0F, 0.0F, 1.0F});
  Image image;
  target.read_rgb(image);
  return image;
}

struct Ink {
  int count = 0, min_col = 1 << 20, max_col = -1, min_row = 1 << 20, max_row = -1;
};

Ink ink_of(const Image& image) {
  Ink ink;
  for (int row = 0; row < image.height; ++row) {
    for (int col = 0; col < image.width; ++col) {
      if (image.pixel(col, row)[0] > 128) continue;
      ++ink.count;
      ink.min_col = std::min(ink.min_col, col);
      ink.max_col = std::max(ink.max_col, col);
      ink.min_row = std::min(ink.min_row, row);
      ink.max_row = std::max(ink.max_row, row);
    }
  }
  return ink;
}

void expect_text_box(const Ink& ink, float width) {
  EXPECT_GT(ink.count, 60);
  EXPECT_GE(ink.min_col, 9);
  EXPECT_NEAR(ink.max_col, 10.0F + width, 6.0F) << "advance includes the spacing after the last glyph";
  EXPECT_LE(ink.max_row, 31) << "glyphs sit on the baseline (t has no descender)";
  EXPECT_NEAR(ink.min_row, 30 - 20 * 0.72, 5.0) << "capitals reach about cap_height";
}

TEST(RenderText, TrueTypeFontDrawsOnTheBaseline) {
  OsmesaContext context(8, 8);
  TextRenderer text;
  if (!text.has_truetype()) GTEST_SKIP() << "no TrueType font installed";
  float width = 0.0F;
  const Ink ink = ink_of(draw_text(text, "THETA t", &width));
  EXPECT_NEAR(width, text.width("THETA t", 20.0F), 0.01F);
  expect_text_box(ink, width);
}

TEST(RenderText, FallbackFontWorksWithoutAnyFontFile) {
  OsmesaContext context(8, 8);
  TextRenderer text(std::vector<std::string>{"/nonexistent/font.ttf"});
  EXPECT_FALSE(text.has_truetype());
  float width = 0.0F;
  // Non-ASCII glyphs become ASCII stand-ins ("th", "deg") rather than nothing.
  const Ink ink = ink_of(draw_text(text, "THETA \xCE\xB8", &width));
  EXPECT_NEAR(width, text.width("THETA \xCE\xB8", 20.0F), 0.01F);
  EXPECT_GT(width, text.width("THETA ", 20.0F) + 5.0F);
  expect_text_box(ink, width);
}

TEST(RenderText, PanelNumbersUseSignsDegreesAndADashForMissing) {
  EXPECT_EQ(format_degrees(0.5235987755982988), "+30.0\xC2\xB0");
  EXPECT_EQ(format_signed(-4.2, 2, " N"), "\xE2\x88\x92" "4.20 N");
  EXPECT_EQ(format_signed(std::nan(""), 1, " N"), "\xE2\x80\x94");
}

}  // namespace
}  // namespace cartpole
