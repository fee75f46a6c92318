#pragma once
// The OSMesa renderer in this process image: needs libOSMesa linked (the
// GL module cartpole_gl.so and the white-box render tests). Everything else
// calls make_osmesa_renderer (renderer.h), which loads that module on first
// use, so programs that never render do not load OSMesa and LLVM.

#include <memory>

#include "cartpole/render/renderer.h"

namespace cartpole {

[[nodiscard]] std::unique_ptr<Renderer> make_osmesa_renderer_linked(const SceneSetup& setup);

}  // namespace cartpole
