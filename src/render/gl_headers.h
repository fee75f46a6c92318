#pragma once
// OpenGL declarations for code that calls GL directly. libOSMesa exports
// every gl* entry point (including GL 3.0 framebuffer objects), so the
// prototypes are used as-is: no loader, and no libGL (which would shadow
// OSMesa's functions and make every call a no-op).

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
