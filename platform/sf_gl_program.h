/* GLSL programs from the shaders embedded in the binary (shaders/).
 *
 * Every program is "#version 450 core", then the caller's prelude (defines,
 * or generated code such as OCIO's display function), then the file, with
 * each `#include "NAME.glsl"` line replaced by shaders/NAME.glsl (once per
 * program, so shared includes can include each other). Compile and link
 * errors come back with the file name and the driver's log. */
#ifndef SF_GL_PROGRAM_H
#define SF_GL_PROGRAM_H

#include "sf_error.h"
#include "sf_gl.h"

#ifdef __cplusplus
extern "C" {
#endif

/* name: a file under shaders/, e.g. "display_transform.glsl". prelude may
 * be NULL. Returns the program, or 0 with err. */
GLuint sf_gl_program_compute(const char *name, const char *prelude, sf_error *err);
GLuint sf_gl_program_graphics(const char *vertex_name, const char *fragment_name,
                              const char *prelude, sf_error *err);

#ifdef __cplusplus
}
#endif
#endif
