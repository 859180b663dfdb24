/* The renderer's GL objects, made in one place so they can be counted: a
 * parameter change must create nothing (tests/test_renderer_thesis.c). */
#include "renderer_internal.h"
#include "sf_gl_compute.h"
#include "sf_gl_program.h"

#include <stddef.h>

GLuint sf_gpu_texture(sf_gpu *gpu, GLenum internal_format, int width, int height,
                      int levels)
{
    /* An integer texture that filters is incomplete: it reads 0. */
    GLint filter = internal_format == GL_R32UI ? GL_NEAREST : GL_LINEAR;
    gpu->counters.gl_objects_created++;
    return sf_gl_texture_2d(internal_format, width, height, levels, filter, GL_CLAMP_TO_EDGE);
}

GLuint sf_gpu_framebuffer(sf_gpu *gpu)
{
    GLuint framebuffer;
    glCreateFramebuffers(1, &framebuffer);
    gpu->counters.gl_objects_created++;
    return framebuffer;
}

GLuint sf_gpu_buffer(sf_gpu *gpu, GLsizeiptr size, const void *data, GLbitfield flags)
{
    GLuint buffer;
    glCreateBuffers(1, &buffer);
    glNamedBufferStorage(buffer, size, data, flags);
    gpu->counters.gl_objects_created++;
    return buffer;
}

GLuint sf_gpu_mesh_vertex_array(sf_gpu *gpu, GLuint vertex_buffer, GLuint index_buffer)
{
    GLuint vao;
    glCreateVertexArrays(1, &vao);
    gpu->counters.gl_objects_created++;
    glVertexArrayVertexBuffer(vao, 0, vertex_buffer, 0, sizeof(sf_vertex));
    glVertexArrayElementBuffer(vao, index_buffer);
    static const struct { GLint size; size_t offset; } attributes[4] = {
        {3, offsetof(sf_vertex, position)},
        {3, offsetof(sf_vertex, normal)},
        {4, offsetof(sf_vertex, tangent)},
        {2, offsetof(sf_vertex, uv)},
    };
    for (GLuint i = 0; i < 4; i++) {
        glEnableVertexArrayAttrib(vao, i);
        glVertexArrayAttribFormat(vao, i, attributes[i].size, GL_FLOAT, GL_FALSE,
                                  (GLuint)attributes[i].offset);
        glVertexArrayAttribBinding(vao, i, 0);
    }
    return vao;
}

GLuint sf_gpu_compute_program(sf_gpu *gpu, const char *name, const char *prelude,
                              sf_error *err)
{
    gpu->counters.programs_linked++;
    return sf_gl_program_compute(name, prelude, err);
}

GLuint sf_gpu_graphics_program(sf_gpu *gpu, const char *vertex, const char *fragment,
                               sf_error *err)
{
    gpu->counters.programs_linked++;
    return sf_gl_program_graphics(vertex, fragment, NULL, err);
}

GLuint sf_gpu_texture_array(sf_gpu *gpu, GLenum internal_format, int size, int layers)
{
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &texture);
    glTextureStorage3D(texture, 1, internal_format, size, size, layers);
    /* One level: the default filter, which wants mipmaps, would leave it
     * incomplete, reading 0. */
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    gpu->counters.gl_objects_created++;
    return texture;
}

GLuint sf_gpu_sampler(sf_gpu *gpu, bool compare)
{
    GLuint sampler;
    glCreateSamplers(1, &sampler);
    glSamplerParameteri(sampler, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glSamplerParameteri(sampler, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    /* Outside the map: depth 1, nothing in the way. */
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glSamplerParameteri(sampler, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    const float border[4] = {1, 1, 1, 1};
    glSamplerParameterfv(sampler, GL_TEXTURE_BORDER_COLOR, border);
    if (compare) {
        glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glSamplerParameteri(sampler, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    }
    gpu->counters.gl_objects_created++;
    return sampler;
}

void sf_gpu_delete_texture(GLuint *texture)
{
    glDeleteTextures(1, texture);
    *texture = 0;
}

void sf_gpu_dispatch_2d(int width, int height)
{
    /* Later passes also draw into, blit or read back through framebuffers
     * what this one wrote. */
    sf_gl_dispatch_2d(width, height, GL_FRAMEBUFFER_BARRIER_BIT);
}

void sf_bind_texture_set(GLuint program, const sf_texture_set *set)
{
    GLint has_map[SF_CHANNEL_COUNT];
    for (int c = 0; c < SF_CHANNEL_COUNT; c++) {
        has_map[c] = set->textures[c] != 0;
        glBindTextureUnit(SF_UNIT_CHANNELS + c, set->textures[c]);
    }
    glProgramUniform4fv(program, glGetUniformLocation(program, "channel_constant"),
                        SF_CHANNEL_COUNT, &set->constants[0][0]);
    glProgramUniform1iv(program, glGetUniformLocation(program, "channel_has_map"),
                        SF_CHANNEL_COUNT, has_map);
}
