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
  glGenTextures(1, &backdrop_texture_);
  glBindTexture(GL_TEXTURE_2D, backdrop_texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &backdrop_fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, backdrop_fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, backdrop_texture_, 0);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error(format_printf("backdrop framebuffer is incomplete (status 0x%04x)", status));
  }
  bind();
}

OffscreenTarget::~OffscreenTarget() {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &backdrop_fbo_);
  glDeleteTextures(1, &backdrop_texture_);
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

void OffscreenTarget::copy_backdrop(const unsigned char* rgba) {
  glBindTexture(GL_TEXTURE_2D, backdrop_texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, rgba);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_SCISSOR_TEST);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, backdrop_fbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, picture_fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  bind();
}

void OffscreenTarget::draw_backdrop(std::span<const PixelRect> rects) {
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, width_, 0.0, height_, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glViewport(0, 0, width_, height_);
  // The quad lies on the far plane and always passes: it resets the depth
  // as a clear would (the stencil is unused).
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glDepthMask(GL_TRUE);
  glDisable(GL_LIGHTING);
  glDisable(GL_FOG);
  glDisable(GL_BLEND);
  glEnable(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, backdrop_texture_);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
  const auto w = static_cast<GLfloat>(width_), h = static_cast<GLfloat>(height_);
  glBegin(GL_QUADS);  // one draw for all of them
  for (const PixelRect& rect : rects) {
    const auto x0 = static_cast<GLfloat>(rect.x), y0 = static_cast<GLfloat>(rect.y);
    const auto x1 = static_cast<GLfloat>(rect.x + rect.width), y1 = static_cast<GLfloat>(rect.y + rect.height);
    glTexCoord2f(x0 / w, y0 / h);
    glVertex3f(x0, y0, -1.0F);  // eye z -1: window depth 1, the far plane
    glTexCoord2f(x1 / w, y0 / h);
    glVertex3f(x1, y0, -1.0F);
    glTexCoord2f(x1 / w, y1 / h);
    glVertex3f(x1, y1, -1.0F);
    glTexCoord2f(x0 / w, y1 / h);
    glVertex3f(x0, y1, -1.0F);
  }
  glEnd();
  glDepthFunc(GL_LESS);
  glDisable(GL_DEPTH_TEST);
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glDisable(GL_TEXTURE_2D);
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
