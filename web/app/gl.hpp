// fieldstar demo: the GL functions the app calls itself (texture upload, clear, read-back). WebGL2 /
// OpenGL ES 3 in the browser; natively the same calls exist in OpenGL 3.3 core and GLES 3.0, and
// libGL (glvnd) dispatches them to whichever context SDL created.
#pragma once

#if defined(__EMSCRIPTEN__)
#include <GLES3/gl3.h>
#else
#include <GL/gl.h>
#endif
