#include "gl_text.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iterator>

#include "gl_headers.h"

// stb_truetype is compiled into libstb: declarations only here.
#include <stb_truetype.h>

// stb_easy_font is header-only with static functions.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wconversion"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace cartpole {

namespace {

// Codepoints baked besides printable ASCII: ° · × − θ Δ ρ σ
constexpr int kExtraCodepoints[] = {0x00B0, 0x00B7, 0x00D7, 0x2212, 0x03B8,
                                    0x0394, 0x03C1, 0x03C3};

// Decodes one UTF-8 sequence at text[i], advancing i; U+FFFD when malformed.
std::uint32_t next_codepoint(std::string_view text, std::size_t& i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i++);
  if (c < 0x80) return c;
  int extra = 0;
  std::uint32_t cp = 0;
  if ((c & 0xE0) == 0xC0) {
    extra = 1;
    cp = c & 0x1F;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2;
    cp = c & 0x0F;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3;
    cp = c & 0x07;
  } else {
    return 0xFFFD;
  }
  for (int k = 0; k < extra; ++k) {
    if (i >= text.size() || (byte(i) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (byte(i++) & 0x3F);
  }
  return cp;
}

// ASCII stand-in for a codepoint the fallback font does not have.
std::string_view ascii_for(std::uint32_t cp) {
  switch (cp) {
    case 0x00B0: return "deg";
    case 0x00B7: return "-";
    case 0x00D7: return "x";
    case 0x2212: return "-";
    case 0x03B8: return "th";
    case 0x0394: return "D";
    case 0x03C1: return "rho";
    case 0x03C3: return "sigma";
    default: return "?";
  }
}

std::string to_ascii(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 8);
  for (std::size_t i = 0; i < text.size();) {
    const std::uint32_t cp = next_codepoint(text, i);
    if (cp < 0x80) {
      out.push_back(static_cast<char>(cp));
    } else {
      const std::string_view s = ascii_for(cp);
      out.insert(out.end(), s.begin(), s.end());
    }
  }
  return out;
}

// stb_easy_font glyphs are about 7 px tall at scale 1.
constexpr float kEasyFontCapHeight = 7.0F;

}  // namespace

std::vector<std::string> default_font_paths() {
  return {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
          "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
          "/usr/share/fonts/truetype/noto/NotoSans-Regular.ttf",
          "/usr/share/fonts/TTF/DejaVuSans.ttf"};
}

struct TextRenderer::Atlas {
  unsigned texture = 0;
  int width = 0;
  int height = 0;
  std::vector<int> codepoints;                // sorted
  std::vector<stbtt_packedchar> glyphs;       // parallel to codepoints
  float ascent = 0.0F;                        // [px]

  [[nodiscard]] const stbtt_packedchar* glyph(int codepoint, int* index) const {
    const auto it = std::lower_bound(codepoints.begin(), codepoints.end(), codepoint);
    if (it == codepoints.end() || *it != codepoint) return nullptr;
    *index = static_cast<int>(it - codepoints.begin());
    return &glyphs[static_cast<std::size_t>(*index)];
  }
};

TextRenderer::TextRenderer(const std::vector<std::string>& font_paths) {
  for (const std::string& path : font_paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) continue;
    std::vector<unsigned char> data{std::istreambuf_iterator<char>(in),
                                    std::istreambuf_iterator<char>()};
    stbtt_fontinfo info;
    if (data.empty() || stbtt_InitFont(&info, data.data(), 0) == 0) continue;
    font_data_ = std::move(data);
    break;
  }
}

TextRenderer::~TextRenderer() {
  for (auto& [size, atlas] : atlases_) glDeleteTextures(1, &atlas->texture);
}

TextRenderer::Atlas& TextRenderer::atlas(float size_px) {
  const int key = std::max(4, static_cast<int>(std::lround(size_px)));
  auto& slot = atlases_[key];
  if (slot) return *slot;

  auto atlas = std::make_unique<Atlas>();
  for (int c = 32; c < 127; ++c) atlas->codepoints.push_back(c);
  for (const int c : kExtraCodepoints) atlas->codepoints.push_back(c);
  std::sort(atlas->codepoints.begin(), atlas->codepoints.end());
  atlas->glyphs.resize(atlas->codepoints.size());

  const unsigned oversample = key <= 36 ? 2 : 1;
  std::vector<unsigned char> pixels;
  for (int side = 256;; side *= 2) {
    pixels.assign(static_cast<std::size_t>(side) * static_cast<std::size_t>(side), 0);
    stbtt_pack_context pack;
    stbtt_PackBegin(&pack, pixels.data(), side, side, 0, 1, nullptr);
    stbtt_PackSetOversampling(&pack, oversample, oversample);
    stbtt_pack_range range{};
    range.font_size = static_cast<float>(key);
    range.array_of_unicode_codepoints = atlas->codepoints.data();
    range.num_chars = static_cast<int>(atlas->codepoints.size());
    range.chardata_for_range = atlas->glyphs.data();
    const int ok = stbtt_PackFontRanges(&pack, font_data_.data(), 0, &range, 1);
    stbtt_PackEnd(&pack);
    if (ok != 0 || side >= 4096) {
      atlas->width = side;
      atlas->height = side;
      break;
    }
  }
  stbtt_fontinfo info;
  stbtt_InitFont(&info, font_data_.data(), 0);
  int ascent = 0, descent = 0, gap = 0;
  stbtt_GetFontVMetrics(&info, &ascent, &descent, &gap);
  atlas->ascent = static_cast<float>(ascent) * stbtt_ScaleForPixelHeight(&info, static_cast<float>(key));

  glGenTextures(1, &atlas->texture);
  glBindTexture(GL_TEXTURE_2D, atlas->texture);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_ALPHA8, atlas->width, atlas->height, 0, GL_ALPHA,
               GL_UNSIGNED_BYTE, pixels.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  slot = std::move(atlas);
  return *slot;
}

float TextRenderer::draw(std::string_view text, float x, float baseline, float size_px,
                         const Rgba& colour) {
  if (font_data_.empty()) return draw_fallback(text, x, baseline, size_px, colour);
  Atlas& a = atlas(size_px);
  const float scale = size_px / static_cast<float>(std::max(4, static_cast<int>(std::lround(size_px))));
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, a.texture);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glColor4f(colour.r, colour.g, colour.b, colour.a);
  glPushMatrix();
  glTranslatef(x, baseline, 0.0F);
  glScalef(scale, scale, 1.0F);
  float pen_x = 0.0F, pen_y = 0.0F;
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < text.size();) {
    const auto cp = static_cast<int>(next_codepoint(text, i));
    int index = 0;
    if (a.glyph(cp, &index) == nullptr && a.glyph('?', &index) == nullptr) continue;
    stbtt_aligned_quad q;
    stbtt_GetPackedQuad(a.glyphs.data(), a.width, a.height, index, &pen_x, &pen_y, &q, 0);
    glTexCoord2f(q.s0, q.t0);
    glVertex2f(q.x0, q.y0);
    glTexCoord2f(q.s0, q.t1);
    glVertex2f(q.x0, q.y1);
    glTexCoord2f(q.s1, q.t1);
    glVertex2f(q.x1, q.y1);
    glTexCoord2f(q.s1, q.t0);
    glVertex2f(q.x1, q.y0);
  }
  glEnd();
  glPopMatrix();
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_TEXTURE_2D);
  return pen_x * scale;
}

float TextRenderer::width(std::string_view text, float size_px) {
  if (font_data_.empty()) {
    std::string ascii = to_ascii(text);
    return static_cast<float>(stb_easy_font_width(ascii.data())) * size_px /
           (kEasyFontCapHeight / 0.72F);
  }
  Atlas& a = atlas(size_px);
  const float scale = size_px / static_cast<float>(std::max(4, static_cast<int>(std::lround(size_px))));
  float w = 0.0F;
  for (std::size_t i = 0; i < text.size();) {
    const auto cp = static_cast<int>(next_codepoint(text, i));
    int index = 0;
    const stbtt_packedchar* g = a.glyph(cp, &index);
    if (g == nullptr) g = a.glyph('?', &index);
    if (g != nullptr) w += g->xadvance;
  }
  return w * scale;
}

float TextRenderer::cap_height(float size_px) const { return 0.72F * size_px; }

float TextRenderer::draw_fallback(std::string_view text, float x, float baseline, float size_px,
                                  const Rgba& colour) {
  std::string ascii = to_ascii(text);
  // Scale so that the fallback's capitals match cap_height(size_px).
  const float scale = cap_height(size_px) / kEasyFontCapHeight;
  std::vector<char> vertices(ascii.size() * 1024 + 64);  // ~270 bytes per glyph on average
  const int quads = stb_easy_font_print(0.0F, 0.0F, ascii.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size()));
  glColor4f(colour.r, colour.g, colour.b, colour.a);
  glPushMatrix();
  glTranslatef(x, baseline - cap_height(size_px), 0.0F);
  glScalef(scale, scale, 1.0F);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(2, GL_FLOAT, 16, vertices.data());
  glDrawArrays(GL_QUADS, 0, quads * 4);
  glDisableClientState(GL_VERTEX_ARRAY);
  glPopMatrix();
  return static_cast<float>(stb_easy_font_width(ascii.data())) * scale;
}

}  // namespace cartpole
