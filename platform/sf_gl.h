/* The OpenGL 4.5 core API as skinforge sees it: glad 2's loader, generated
 * into the build tree at configure time (CMakeLists.txt) and filled in by the
 * active context backend's get-proc-address (platform/gl_context.c). Include
 * this instead of any system GL header. */
#ifndef SF_GL_H
#define SF_GL_H

#include <glad/gl.h>

#endif
