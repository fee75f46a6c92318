#include "cartpole/render/offscreen_target.h"

#include <algorithm>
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

void check_complete(const char* what) {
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

  glGenRenderbuffers(3, renderbuffers_);
  glGenFramebuffers(1, &draw_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  attach(renderbuffers_[0], GL_COLOR_ATTACHMENT0, GL_RGBA8, samples_, width, height);
  attach(renderbuffers_[1], GL_DEPTH_STENCIL_ATTACHMENT, GL_DEPTH24_STENCIL8, samples_, width,
         height);
  check_complete(samples_ > 0 ? "multisampled draw" : "draw");

  glGenFramebuffers(1, &resolve_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolve_fbo_);
  attach(renderbuffers_[2], GL_COLOR_ATTACHMENT0, GL_RGBA8, 0, width, height);
  check_complete("resolve");
  bind();
}

OffscreenTarget::~OffscreenTarget() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &resolve_fbo_);
  glDeleteFramebuffers(1, &draw_fbo_);
  glDeleteRenderbuffers(3, renderbuffers_);
}

void OffscreenTarget::bind() {
  glBindFramebuffer(GL_FRAMEBUFFER, draw_fbo_);
  glViewport(0, 0, width_, height_);
}

void OffscreenTarget::read_rgb(Image& out) {
  // One blit resolves the samples and turns the picture upside down, so
  // that glReadPixels, which writes GL's bottom row first, hands out the
  // rows top-down straight into the image.
  glBindFramebuffer(GL_READ_FRAMEBUFFER, draw_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolve_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, height_, width_, 0, GL_COLOR_BUFFER_BIT,
                    GL_NEAREST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolve_fbo_);
  out.width = width_;
  out.height = height_;
  out.rgb.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGB, GL_UNSIGNED_BYTE, out.rgb.data());
  const GLenum error = glGetError();
  if (error != GL_NO_ERROR) {
    throw std::runtime_error(format_printf("read-back failed (GL error 0x%04x)", error));
  }
  bind();
}

}  // namespace cartpole
