#include "cartpole/render/offscreen_target.h"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <string>

#include "gl_headers.h"
#include "cartpole/base/number_format.h"

namespace cartpole {

namespace {

void attach(GLuint renderbuffer, GLenum attachment, GLenum format, int samples, int w, int h) {
  glBindRenderbuffer(GL_RENDERBUFFER, renderbuffer);
  if (samples > 0) {
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
  } else {
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
  }
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, renderbuffer);
}

// A colour + depth-stencil FBO of `samples` (0 = single-sample).
void make_fbo(GLuint fbo, const GLuint* renderbuffers, int samples, int w, int h, const char* what) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  attach(renderbuffers[0], GL_COLOR_ATTACHMENT0, GL_RGBA8, samples, w, h);
  attach(renderbuffers[1], GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, samples, w, h);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(std::string(what) +
                             format_printf(" framebuffer is incomplete (status 0x%04x)", status));
  }
}

}  // namespace

OffscreenTarget::OffscreenTarget(int width, int height, int samples)
    : width_(width), height_(height) {
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  samples_ = std::clamp(samples, 0, static_cast<int>(max_samples));
  if (samples_ == 1) samples_ = 0;

  glGenRenderbuffers(4, renderbuffers_);
  glGenFramebuffers(1, &picture_fbo_);
  make_fbo(picture_fbo_, renderbuffers_, 0, width, height, "picture");
  if (samples_ > 0) {
    glGenFramebuffers(1, &multisampled_fbo_);
    make_fbo(multisampled_fbo_, renderbuffers_ + 2, samples_, width, height, "multisampled");
  }
  bind();
}

OffscreenTarget::~OffscreenTarget() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  if (multisampled_fbo_ != 0) glDeleteFramebuffers(1, &multisampled_fbo_);
  glDeleteFramebuffers(1, &picture_fbo_);
  glDeleteRenderbuffers(4, renderbuffers_);
}

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, picture_fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::bind_multisampled() {
  if (multisampled_fbo_ == 0) throw std::logic_error("OffscreenTarget has no multisampled FBO");
  glBindFramebuffer(GL_FRAMEBUFFER, multisampled_fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::resolve(const PixelRect& rect) {
  if (multisampled_fbo_ == 0) throw std::logic_error("OffscreenTarget has no multisampled FBO");
  glBindFramebuffer(GL_READ_FRAMEBUFFER, multisampled_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, picture_fbo_);
  const int x1 = rect.x + rect.width, y1 = rect.y + rect.height;
  glBlitFramebuffer(rect.x, rect.y, x1, y1, rect.x, rect.y, x1, y1, GL_COLOR_BUFFER_BIT, GL_NEAREST);
}

void OffscreenTarget::read_rgb(Image& out) {
  glBindFramebuffer(GL_FRAMEBUFFER, picture_fbo_);
  out.width = width_;
  out.height = height_;
  const auto row_bytes = static_cast<std::size_t>(width_) * 3;
  out.rgb.resize(row_bytes * static_cast<std::size_t>(height_));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(format_printf("read-back failed (GL error 0x%04x)", error));
  }
  unsigned char* top = out.rgb.data();
  unsigned char* bottom = top + row_bytes * static_cast<std::size_t>(height_ - 1);
  for (; top < bottom; top += row_bytes, bottom -= row_bytes) std::swap_ranges(top, top + row_bytes, bottom);
  bind();
}

}  // namespace cartpole
