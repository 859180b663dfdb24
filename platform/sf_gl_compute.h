/* What every compute pass of the generator, the renderer and the exporter
 * shares: its 2D textures and its dispatch over them in 8x8 work groups
 * (each 2D pass's local_size). Internal. */
#ifndef SF_GL_COMPUTE_H
#define SF_GL_COMPUTE_H

#include "sf_gl.h"

/* A 2D texture of immutable storage. filter: GL_NEAREST or GL_LINEAR, the
 * latter trilinear where there are mips; wrap: GL_REPEAT or
 * GL_CLAMP_TO_EDGE, for both axes. */
GLuint sf_gl_texture_2d(GLenum internal_format, int width, int height, int levels,
                        GLint filter, GLint wrap);

/* Dispatches the bound compute program over width x height, then a barrier
 * for what a later pass reads through samplers, images or a texture
 * read-back, plus extra_barriers (0 for none). */
void sf_gl_dispatch_2d(int width, int height, GLbitfield extra_barriers);

#endif
