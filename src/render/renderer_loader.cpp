// make_osmesa_renderer: loads cartpole_gl.so (gl_module.cpp) once, then asks
// it for a renderer. The module's path is fixed at build time
// (CARTPOLE_GL_MODULE, the build tree); CARTPOLE_GL_MODULE in the
// environment overrides it, e.g. for a relocated build.
//
// Before it loads the module it sets LP_NUM_THREADS=0, unless the user set
// it: llvmpipe then rasterizes on the thread that renders instead of on
// threads of its own. Every frame goes to an encoder that runs beside it
// (ffmpeg, the PNG workers), and each compare video has its own renderer,
// so the cores are busy anyway: on 2 cores llvmpipe's threads cost ~25%
// more CPU a frame than they save (bench_render, README Performance). The
// variable is read when llvmpipe starts, i.e. at the first context.
#include <dlfcn.h>

#include <cstdlib>

#include <mutex>
#include <stdexcept>
#include <string>

#include "cartpole/base/module_loader.h"
#include "cartpole/render/renderer.h"

namespace cartpole {

namespace {

using MakeRenderer = Renderer* (*)(const SceneSetup*);

// Never unloaded: renderers it made call back into it until the process ends.
MakeRenderer load_module() {
  static std::once_flag once;
  static MakeRenderer make = nullptr;
  static std::string error;
  std::call_once(once, [] {
    // Inside call_once: the only thread here; the others that want a
    // renderer wait for it.
    ::setenv("LP_NUM_THREADS", "0", /*overwrite=*/0);
    void* module = open_module("CARTPOLE_GL_MODULE", CARTPOLE_GL_MODULE, "renderer", error);
    if (module == nullptr) return;
    make = reinterpret_cast<MakeRenderer>(::dlsym(module, "cartpole_gl_make_renderer"));
    if (make == nullptr) error = "the renderer module has no cartpole_gl_make_renderer";
  });
  if (make == nullptr) throw std::runtime_error(error);
  return make;
}

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(const SceneSetup& setup) {
  return std::unique_ptr<Renderer>(load_module()(&setup));
}

}  // namespace cartpole
