// make_osmesa_renderer: loads cartpole_gl.so (gl_module.cpp) once, then asks
// it for a renderer. The module's path is fixed at build time
// (CARTPOLE_GL_MODULE, the build tree); CARTPOLE_GL_MODULE in the
// environment overrides it, e.g. for a relocated build.
#include <dlfcn.h>

#include <cstdlib>
#include <mutex>
#include <stdexcept>
#include <string>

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
    const char* from_env = std::getenv("CARTPOLE_GL_MODULE");
    const std::string path = from_env != nullptr && *from_env != '\0' ? from_env : CARTPOLE_GL_MODULE;
    void* module = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (module == nullptr) {
      error = "cannot load the renderer module " + path + ": " + ::dlerror();
      return;
    }
    make = reinterpret_cast<MakeRenderer>(::dlsym(module, "cartpole_gl_make_renderer"));
    if (make == nullptr) error = "renderer module " + path + " has no cartpole_gl_make_renderer";
  });
  if (make == nullptr) throw std::runtime_error(error);
  return make;
}

}  // namespace

std::unique_ptr<Renderer> make_osmesa_renderer(const SceneSetup& setup) {
  return std::unique_ptr<Renderer>(load_module()(&setup));
}

}  // namespace cartpole
