// Experiments that pin down OSMesa/GL behaviours the renderer depends on.
// Each test is the experiment that found the behaviour.

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>

#include "cartpole/render/image.h"
#include "cartpole/render/offscreen_target.h"
#include "cartpole/render/osmesa_context.h"
#include "cartpole/render/renderer.h"
#include "cartpole/render/subprocess.h"
#include "test_render_support.h"

namespace cartpole {
namespace {

// Clears to red and fills the top half of the viewport (NDC y > 0) with green.
void draw_green_top_half() {
  glClearColor(1.0F, 0.0F, 0.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glColor3f(0.0F, 1.0F, 0.0F);
  glBegin(GL_QUADS);
  glVertex2f(-1.0F, 0.0F);
  glVertex2f(1.0F, 0.0F);
  glVertex2f(1.0F, 1.0F);
  glVertex2f(-1.0F, 1.0F);
  glEnd();
  glFinish();
}

TEST(OsmesaTraps, ContextIsLlvmpipeCompatibilityProfile) {
  OsmesaContext context(16, 16);
  std::printf("GL: %s\n", context.description().c_str());
  EXPECT_NE(context.description().find("Compatibility"), std::string::npos);
}

TEST(OsmesaTraps, OsmesaBufferIsBottomUp) {
  OsmesaContext context(8, 8);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, 8, 8);
  draw_green_top_half();
  const std::vector<unsigned char>& buffer = context.buffer();
  // First row in memory is the bottom of the picture: red. Last is the top: green.
  EXPECT_EQ(buffer[0], 255);
  EXPECT_EQ(buffer[1], 0);
  const std::size_t last_row = 7 * 8 * 4;
  EXPECT_EQ(buffer[last_row + 0], 0);
  EXPECT_EQ(buffer[last_row + 1], 255);
}

TEST(OsmesaTraps, OffscreenTargetImagesAreTopDown) {
  OsmesaContext context(8, 8);
  for (const int samples : {0, 4}) {
    OffscreenTarget target(8, 8, samples);
    if (target.samples() > 0) target.bind_multisampled();
    draw_green_top_half();
    if (target.samples() > 0) target.resolve({0, 0, 8, 8});
    Image image;
    target.read_rgb(image);
    ASSERT_EQ(image.rgb.size(), 8U * 8U * 3U);
    EXPECT_EQ(image.pixel(3, 0)[1], 255) << "top row should be green, samples " << samples;
    EXPECT_EQ(image.pixel(3, 7)[0], 255) << "bottom row should be red, samples " << samples;
  }
}

// The backdrop path (backdrop.h) relies on two copies being exact on
// llvmpipe: upload-and-blit into the picture, and a texel-for-pixel quad
// into the multisampled FBO that a resolve brings back unchanged (every
// sample of a pixel gets the same texel). The quad also resets the depth:
// a primitive drawn afterwards at any depth passes GL_LESS.
TEST(OsmesaTraps, BackdropCopiesAreExactAndResetTheDepth) {
  constexpr int kSide = 16;
  OsmesaContext context(kSide, kSide);
  std::vector<unsigned char> rgba(kSide * kSide * 4);
  for (std::size_t i = 0; i < rgba.size(); ++i) rgba[i] = static_cast<unsigned char>(i % 4 == 3 ? 255 : i * 37 + 11);
  const auto expected = [&](int x, int row_from_top, int k) {
    return rgba[(static_cast<std::size_t>(kSide - 1 - row_from_top) * kSide + x) * 4 + k];
  };
  OffscreenTarget target(kSide, kSide, 4);
  ASSERT_GT(target.samples(), 0);
  target.bind();
  target.copy_backdrop(rgba.data());
  Image copied;
  target.read_rgb(copied);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      for (int k = 0; k < 3; ++k) ASSERT_EQ(copied.pixel(x, y)[k], expected(x, y, k)) << x << ", " << y;
    }
  }
  // Into the multisampled FBO, over stale depth (a near quad drawn first),
  // a rectangle of the backdrop; then a grey quad at mid depth inside it.
  const PixelRect rect{4, 2, 8, 10};
  target.bind_multisampled();
  glClearDepth(0.0);
  glClear(GL_DEPTH_BUFFER_BIT);  // depth 0: nothing would pass GL_LESS
  glClearDepth(1.0);
  const PixelRect rects[1] = {rect};
  target.draw_backdrop(rects);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glColor3f(0.5F, 0.5F, 0.5F);
  glBegin(GL_QUADS);  // draw_backdrop left an ortho projection of the target in pixels
  glVertex3f(6.0F, 4.0F, 0.0F);
  glVertex3f(8.0F, 4.0F, 0.0F);
  glVertex3f(8.0F, 6.0F, 0.0F);
  glVertex3f(6.0F, 6.0F, 0.0F);
  glEnd();
  glDisable(GL_DEPTH_TEST);
  target.resolve(rect);
  target.bind();
  Image resolved;
  target.read_rgb(resolved);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      const int gl_y = kSide - 1 - y;
      const bool grey = x >= 6 && x < 8 && gl_y >= 4 && gl_y < 6;
      for (int k = 0; k < 3; ++k) {
        const int want = grey ? 128 : expected(x, y, k);
        ASSERT_NEAR(resolved.pixel(x, y)[k], want, grey ? 1 : 0) << x << ", " << y << " channel " << k;
      }
    }
  }
}

TEST(OsmesaTraps, ReadPixelsFromMultisampledFboIsAnError) {
  OsmesaContext context(8, 8);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  if (max_samples < 2) GTEST_SKIP() << "no MSAA here";
  GLuint fbo = 0, rb = 0;
  glGenFramebuffers(1, &fbo);
  glGenRenderbuffers(1, &rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, 8, 8);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), static_cast<GLenum>(GL_FRAMEBUFFER_COMPLETE));
  glViewport(0, 0, 8, 8);
  draw_green_top_half();
  unsigned char pixel[3] = {7, 7, 7};
  glReadPixels(0, 0, 1, 1, GL_RGB, GL_UNSIGNED_BYTE, pixel);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_INVALID_OPERATION));
  EXPECT_NE(pixel[0], 255) << "nothing is read without a resolve";
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(1, &rb);
}

// Blitting a multisampled FBO straight into OSMesa's own buffer: with an
// OSMESA_RGB buffer this gives black and no GL error (Mesa 22.3 llvmpipe;
// with OSMESA_RGBA it happens to work). OffscreenTarget therefore always
// resolves into an FBO of its own, which this test checks works.
TEST(OsmesaTraps, BlitIntoOsmesaRgbBufferIsSilentlyBlack) {
  const int w = 16, h = 16;
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGB, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 0, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  ASSERT_NE(context, nullptr);
  std::vector<unsigned char> buffer(w * h * 3, 7);
  ASSERT_TRUE(OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h));

  bool resolved_ok = false;
  {
    OffscreenTarget target(w, h, 4);
    target.bind_multisampled();
    glClearColor(0.0F, 0.0F, 1.0F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    target.resolve({0, 0, w, h});
    Image image;
    target.read_rgb(image);
    resolved_ok = image.pixel(5, 5)[2] == 255 && image.pixel(5, 5)[0] == 0;

    // Same picture, blitted from the multisampled FBO to the default
    // framebuffer (OSMesa's buffer).
    target.bind_multisampled();
    glClear(GL_COLOR_BUFFER_BIT);
    GLint draw_fbo = 0;
    glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw_fbo);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw_fbo));
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << "the failure is silent";
    glFinish();
  }
  const unsigned char* centre = &buffer[(h / 2 * w + w / 2) * 3];
  const bool black = centre[0] == 0 && centre[1] == 0 && centre[2] == 0;
  OSMesaDestroyContext(context);
  EXPECT_TRUE(resolved_ok) << "resolving into our own FBO must give the drawn colour";
  if (!black) {
    GTEST_SKIP() << "this Mesa blits into an RGB OSMesa buffer correctly (got " << int(centre[0])
                 << "," << int(centre[1]) << "," << int(centre[2]) << "); the trap is gone";
  }
}

// test_render_link_probe is linked with -lGL before libOSMesa. Its gl*
// calls go to libGL's dispatcher, which has no context: nothing draws and
// nothing fails, unless OsmesaContext's check catches it.
TEST(OsmesaTraps, LibGlLinkedFirstIsCaughtAtContextCreation) {
  const CaptureResult r = run_and_capture({CARTPOLE_RENDER_LINK_PROBE});
  std::printf("%s", r.out.c_str());
  EXPECT_NE(r.out.find("raw: GL_RENDERER is null"), std::string::npos);
  EXPECT_EQ(r.exit_code, 3) << r.out;
  EXPECT_NE(r.out.find("link it with -lOSMesa"), std::string::npos) << r.out;
}


// renderer_loader.cpp sets LP_NUM_THREADS=0 unless the user chose a value:
// a frame is then rasterized on the rendering thread, and llvmpipe starts
// no threads of its own (their names are "llvmpipe-N").
TEST(RendererModule, LlvmpipeRasterizesOnTheRenderingThread) {
  if (std::getenv("LP_NUM_THREADS") != nullptr) GTEST_SKIP() << "LP_NUM_THREADS is set by the user";
  const auto renderer = make_osmesa_renderer(test::one_run_setup(64, 48, 0.5));
  test::StateSpec state;
  renderer->render(FrameState{0.0, 0.0, {test::pose_of(state)}});
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
  int llvmpipe_threads = 0;
  for (const auto& task : std::filesystem::directory_iterator("/proc/self/task")) {
    std::ifstream comm(task.path() / "comm");
    std::string name;
    std::getline(comm, name);
    if (name.rfind("llvmpipe", 0) == 0) ++llvmpipe_threads;
  }
  EXPECT_EQ(llvmpipe_threads, 0);
}

}  // namespace
}  // namespace cartpole
