#pragma once
// Renderer: turns one FrameState into one Image. The OSMesa implementation
// draws a lit 3-D scene (ground, rail, the track's ends, cart with wheels,
// pole of its true length with its pivot, bent and with its tip mass as the
// run has them, a translucent ghost pole at theta_ref) and a text overlay,
// offscreen on the CPU (llvmpipe), so it runs on a headless machine.

#include <memory>

#include "cartpole/render/image.h"
#include "cartpole/render/scene.h"

namespace cartpole {

class Renderer {
 public:
  virtual ~Renderer() = default;
  // Draws the frame. The image stays valid until the next call.
  [[nodiscard]] virtual const Image& render(const FrameState& frame) = 0;
};

// Creates an OSMesa context of setup.width x setup.height. Throws
// std::runtime_error when OSMesa cannot make a working context (for example
// when the program links libGL before libOSMesa, which makes every GL call a
// silent no-op). One renderer per thread; the context is current on the
// thread that created it.
[[nodiscard]] std::unique_ptr<Renderer> make_osmesa_renderer(const SceneSetup& setup);

}  // namespace cartpole
