#include "cartpole/render/png_encode.h"

#include <png.h>

#include <csetjmp>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace cartpole {

namespace {

constexpr int kLibpngFilters[] = {PNG_FILTER_NONE, PNG_FILTER_SUB, PNG_FILTER_UP, PNG_FILTER_AVG,
                                  PNG_FILTER_PAETH};
static_assert(kPngFilter >= 0 && kPngFilter < 5);

void append_bytes(png_structp png, png_bytep data, png_size_t size) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), size);
}

void flush_nothing(png_structp) {}

void ignore_message(png_structp, png_const_charp) {}

// Owns a libpng write struct and its info struct.
class PngWrite {
 public:
  PngWrite()
      : png_(png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, ignore_message, ignore_message)),
        info_(png_ != nullptr ? png_create_info_struct(png_) : nullptr) {
    if (info_ == nullptr) {
      png_destroy_write_struct(&png_, nullptr);
      throw std::runtime_error("PNG encoding failed: libpng could not allocate its state");
    }
  }
  ~PngWrite() { png_destroy_write_struct(&png_, &info_); }
  PngWrite(const PngWrite&) = delete;
  PngWrite& operator=(const PngWrite&) = delete;
  [[nodiscard]] png_structp png() const { return png_; }
  [[nodiscard]] png_infop info() const { return info_; }

 private:
  png_structp png_;
  png_infop info_;
};

// libpng reports an error by longjmp to here; nothing in this frame has a
// destructor, so the jump skips none.
bool write_image(png_structp png, png_infop info, const Image& image) {
  if (setjmp(png_jmpbuf(png)) != 0) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, kPngZlibLevel);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, kLibpngFilters[kPngFilter]);
  png_write_info(png, info);
  const std::size_t row_bytes = static_cast<std::size_t>(image.width) * 3;
  for (int row = 0; row < image.height; ++row) {
    png_write_row(png, image.rgb.data() + static_cast<std::size_t>(row) * row_bytes);
  }
  png_write_end(png, info);
  return true;
}

}  // namespace

std::string encode_png(const Image& image) {
  std::string out;
  out.reserve(image.rgb.size() / 8);
  PngWrite w;
  png_set_write_fn(w.png(), &out, append_bytes, flush_nothing);
  if (!write_image(w.png(), w.info(), image)) {
    throw std::runtime_error("PNG encoding failed for a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " image");
  }
  return out;
}

}  // namespace cartpole
