// cartpole_gl.so: the OSMesa renderer as a module that renderer_loader.cpp
// loads with dlopen the first time a frame is wanted. Linking OSMesa (and
// through it LLVM's llvmpipe, ~100 MB with thousands of static constructors)
// into every program cost each process start about 0.1 s.
#include "osmesa_renderer.h"

extern "C" __attribute__((visibility("default"))) cartpole::Renderer* cartpole_gl_make_renderer(
    const cartpole::SceneSetup* setup) {
  return cartpole::make_osmesa_renderer_linked(*setup).release();
}
