#pragma once
// OffscreenTarget: the framebuffer a frame is drawn into and read back from.
// In: size [px] and MSAA samples (0 = none); needs a current GL context.
// Out: read_rgb() fills an Image, rows top-down.
//
// Drawing goes to an FBO (multisampled when samples > 0), which read_rgb()
// blits, resolving and flipping it in one go, into a single-sample FBO and
// reads from there. Verified traps (tests/test_render_osmesa.cpp):
// glReadPixels on a multisampled FBO is GL_INVALID_OPERATION and returns
// nothing, and a blit into OSMesa's own buffer silently yields black for an
// RGB buffer, so the resolve target is always an FBO of ours.

#include "cartpole/render/image.h"

namespace cartpole {

class OffscreenTarget {
 public:
  // Throws std::runtime_error if the FBO is incomplete. samples is clamped
  // to GL_MAX_SAMPLES.
  OffscreenTarget(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // Binds the draw framebuffer and sets the viewport to the whole target.
  void bind();
  // Resolves (if multisampled) and flips in one blit, then reads the pixels.
  void read_rgb(Image& out);
  [[nodiscard]] int samples() const { return samples_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  unsigned draw_fbo_ = 0;       // multisampled when samples_ > 0
  unsigned resolve_fbo_ = 0;    // single-sample, holds the picture upside down
  unsigned renderbuffers_[3] = {0, 0, 0};  // draw colour, draw depth, resolve colour
};

}  // namespace cartpole
