/* sf_gl_compute.h. */
#include "sf_gl_compute.h"

#include <stdbool.h>

GLuint sf_gl_texture_2d(GLenum internal_format, int width, int height, int levels,
                        GLint filter, GLint wrap)
{
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, levels, internal_format, width, height);
    bool trilinear = filter == GL_LINEAR && levels > 1;
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER,
                        trilinear ? GL_LINEAR_MIPMAP_LINEAR : filter);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, wrap);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, wrap);
    return texture;
}

void sf_gl_dispatch_2d(int width, int height, GLbitfield extra_barriers)
{
    glDispatchCompute((GLuint)(width + 7) / 8, (GLuint)(height + 7) / 8, 1);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT |
                    GL_TEXTURE_UPDATE_BARRIER_BIT | extra_barriers);
}
