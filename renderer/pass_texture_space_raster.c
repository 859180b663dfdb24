/* Texture-space raster (thesis 2.3.1). Reads: the mesh and each triangle's
 * UV chart. Writes: the texture-space position (alpha = coverage), normal
 * (alpha = UV chart + 1), tangent and stretch (skin mode's: length per UV
 * unit). Runs when the mesh or the lightmap size changes, not every frame:
 * for a static mesh they do not change. */
#include "renderer_internal.h"

bool sf_pass_texture_space_raster_create(sf_pass_texture_space_raster *pass, sf_gpu *gpu,
                                         sf_error *err)
{
    pass->program = sf_gpu_graphics_program(gpu, "texture_space_raster_vertex.glsl",
                                            "texture_space_raster_fragment.glsl", err);
    return pass->program != 0;
}

void sf_pass_texture_space_raster_run(const sf_pass_texture_space_raster *pass,
                                      const sf_texture_space_targets *targets,
                                      GLuint vertex_array, GLsizei index_count,
                                      GLsizei gutter_index_count, GLuint triangle_charts)
{
    /* Alpha 0 everywhere first: what no triangle covers is background. This
     * clear runs once per mesh, so the graphics pipeline's cost is paid
     * once. */
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 4; i++)
        glClearNamedFramebufferfv(targets->framebuffer, GL_COLOR, i, zero);
    glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, triangle_charts);
    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->size, targets->size);
    glDisable(GL_DEPTH_TEST); /* no depth needed: UV charts do not overlap */
    glDisable(GL_CULL_FACE);
    glUseProgram(pass->program);
    glBindVertexArray(vertex_array);
    /* gl_PrimitiveID counts from 0 in each draw: the offset finds the
     * gutter's charts after the mesh's. */
    GLint offset = glGetUniformLocation(pass->program, "primitive_offset");
    if (gutter_index_count) {
        glProgramUniform1ui(pass->program, offset, (GLuint)index_count / 3);
        glDrawElements(GL_TRIANGLES, gutter_index_count, GL_UNSIGNED_INT,
                       (const void *)((size_t)index_count * sizeof(GLuint)));
    }
    glProgramUniform1ui(pass->program, offset, 0);
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void sf_pass_texture_space_raster_destroy(sf_pass_texture_space_raster *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
