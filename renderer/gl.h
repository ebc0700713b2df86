// The OpenGL 4.5 core API, as exported by GLVND's libOpenGL and dispatched to
// the current EGL context.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

namespace glint {

// Throws glint::Error naming `where` when glGetError() reports an error.
void check_gl(const char* where);

}  // namespace glint
