#pragma once
// OsmesaContext: an offscreen OpenGL context (Mesa llvmpipe, compatibility
// profile, so legacy fixed-function GL works) made current on the thread
// that constructs it. In: a size [px]; out: a current GL context whose
// default framebuffer is an RGBA buffer owned by this object.
//
// Verified behaviours of OSMesa (tests/test_render_osmesa.cpp):
//  - OSMesa's buffer is bottom-up: row 0 in memory is the bottom row.
//  - If libGL is linked before libOSMesa, gl* calls resolve to libGL's
//    dispatcher, which has no current context: nothing is drawn and nothing
//    fails. The constructor detects that (glGetString(GL_RENDERER) is null
//    or a cleared pixel does not read back) and throws.

#include <string>
#include <vector>

struct osmesa_context;

namespace cartpole {

class OsmesaContext {
 public:
  // Throws std::runtime_error if the context cannot be created or draws nothing.
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current on the calling thread.
  void make_current();
  // GL_RENDERER and GL_VERSION, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Compatibility Profile) Mesa 22.3.6".
  [[nodiscard]] const std::string& description() const { return description_; }
  // OSMesa's own RGBA buffer (bottom-up rows), for tests.
  [[nodiscard]] const std::vector<unsigned char>& buffer() const { return buffer_; }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }

 private:
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;
  int width_ = 0;
  int height_ = 0;
  std::string description_;
};

}  // namespace cartpole
