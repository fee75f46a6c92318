// Probe program for OsmesaTraps.LibGlLinkedFirstIsCaughtAtContextCreation:
// built with -lGL before libOSMesa on purpose. Prints what raw GL calls see,
// then whether OsmesaContext refuses the broken setup.
// Exit 0: GL works (the trap is absent); 3: OsmesaContext threw; 4: the
// trap is present but OsmesaContext did not notice.

#include <cstdio>
#include <exception>
#include <vector>

#include <GL/gl.h>
#include <GL/osmesa.h>

#include "cartpole/render/osmesa_context.h"

// See tests/test_render_support.cpp: Mesa's per-context leak.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

int main() {
  std::setvbuf(stdout, nullptr, _IONBF, 0);  // the output must survive any exit path
  {
    OSMesaContext raw = OSMesaCreateContext(OSMESA_RGBA, nullptr);
    std::vector<unsigned char> buffer(4 * 4 * 4, 0);
    OSMesaMakeCurrent(raw, buffer.data(), GL_UNSIGNED_BYTE, 4, 4);
    const GLubyte* renderer = glGetString(GL_RENDERER);  // also makes libGL needed
    glClearColor(1.0F, 1.0F, 1.0F, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    std::printf("raw: GL_RENDERER is %s, cleared pixel = %d\n",
                renderer ? reinterpret_cast<const char*>(renderer) : "null", buffer[0]);
    OSMesaDestroyContext(raw);
  }
  try {
    cartpole::OsmesaContext context(4, 4);
    std::printf("OsmesaContext: %s\n", context.description().c_str());
    return 0;
  } catch (const std::exception& e) {
    std::printf("OsmesaContext refused: %s\n", e.what());
    return 3;
  }
}
