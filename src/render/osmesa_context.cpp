#include "cartpole/render/osmesa_context.h"

#include <stdexcept>
#include <string>

#include "gl_headers.h"
// After gl.h: osmesa.h relies on its types.
#include <GL/osmesa.h>

namespace cartpole {

namespace {

std::string gl_string(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(s));
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0) {
    throw std::runtime_error("OSMesa context size must be positive, got " + std::to_string(width) +
                             "x" + std::to_string(height));
  }
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            0,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context_ == nullptr) {
    throw std::runtime_error("OSMesaCreateContextAttribs failed (compatibility profile, GL 3.0)");
  }
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  make_current();

  // A context that is current but draws nothing is what linking libGL
  // before libOSMesa produces: glGetString returns null and glClear is a
  // no-op. Check both, so that this fails loudly instead of writing black video.
  const std::string renderer = gl_string(GL_RENDERER);
  if (renderer.empty()) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error(
        "OSMesa context draws nothing: glGetString(GL_RENDERER) is null. The program's gl* "
        "calls do not reach libOSMesa; link it with -lOSMesa and without -lGL before it");
  }
  glClearColor(1.0F, 0.0F, 1.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glFinish();
  if (buffer_[0] != 255 || buffer_[1] != 0 || buffer_[2] != 255) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa context draws nothing: a cleared pixel did not read back");
  }
  description_ = renderer + ", " + gl_string(GL_VERSION);
}

OsmesaContext::~OsmesaContext() {
  if (context_ != nullptr) OSMesaDestroyContext(context_);
}

void OsmesaContext::make_current() {
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesaMakeCurrent failed for a " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " buffer");
  }
}

}  // namespace cartpole
