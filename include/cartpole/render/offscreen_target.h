#pragma once
// OffscreenTarget: the framebuffers a frame is drawn into and read back from.
// In: size [px] and MSAA samples (0 = none); needs a current GL context.
// Out: read_rgb() fills an Image, rows top-down.
//
// The picture is a single-sample FBO (colour, depth-stencil): bind() draws
// into it. With samples > 0 there is also a multisampled FBO of the same
// size (bind_multisampled()); resolve(rect) averages a rectangle of it into
// the picture, so a frame can be multisampled where its edges are and
// single-sampled elsewhere (OsmesaRenderer). copy_backdrop and
// draw_backdrop put a CPU-computed image under the scene; both copies are
// exact (tests/test_render_osmesa.cpp). Verified traps
// (tests/test_render_osmesa.cpp): glReadPixels on a multisampled FBO is
// GL_INVALID_OPERATION and returns nothing, and a blit into OSMesa's own
// buffer silently yields black for an RGB buffer, so the picture is always
// an FBO of ours.

#include <span>

#include "cartpole/render/image.h"
#include "cartpole/render/pixel_rect.h"

namespace cartpole {

class OffscreenTarget {
 public:
  // Throws std::runtime_error if an FBO is incomplete. samples is clamped
  // to GL_MAX_SAMPLES.
  OffscreenTarget(int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // Binds the picture and sets the viewport to the whole target.
  void bind();
  // Binds the multisampled FBO (samples() > 0) and sets the viewport to the
  // whole target.
  void bind_multisampled();
  // Resolves `rect` of the multisampled FBO into the same pixels of the
  // picture (samples() > 0; one blit, which the scissor test clips).
  void resolve(const PixelRect& rect);
  // Copies a whole-target RGBA8 image (rows bottom-up, tightly packed) into
  // the picture's colour: an upload to the backdrop texture and a blit,
  // both plain copies on llvmpipe (~0.1 ms for 1280x720; a textured quad
  // over the frame costs ~5 ns a pixel).
  void copy_backdrop(const unsigned char* rgba);
  // Draws `rects` of the last backdrop into the bound framebuffer, texel
  // for pixel, and resets their depth to the far plane: quads in place of
  // scissored clears and blits (a blit into a multisampled FBO costs ~11 ns
  // a pixel). Leaves depth test, lighting, fog and blending off.
  void draw_backdrop(std::span<const PixelRect> rects);
  // Reads the picture: glReadPixels hands out GL's bottom row first, so the
  // rows are reversed in place after it.
  void read_rgb(Image& out);
  [[nodiscard]] int samples() const { return samples_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  unsigned picture_fbo_ = 0;
  unsigned multisampled_fbo_ = 0;          // 0 when samples_ == 0
  unsigned renderbuffers_[4] = {0, 0, 0, 0};  // picture colour, depth; multisampled colour, depth
  unsigned backdrop_texture_ = 0;
  unsigned backdrop_fbo_ = 0;
};

}  // namespace cartpole
