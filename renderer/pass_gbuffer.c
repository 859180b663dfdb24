/* G-buffer (thesis 2.3.3, 1.5). Reads: the mesh, the texture set, frame
 * uniforms. Writes: depth, view-space normal (+ specular map), albedo (+
 * reflectivity map), UV. Only depth is cleared: every pass after this one
 * reads the colour targets where depth says a surface is. */
#include "renderer_internal.h"

bool sf_pass_gbuffer_create(sf_pass_gbuffer *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_graphics_program(gpu, "gbuffer_vertex.glsl",
                                            "gbuffer_fragment.glsl", err);
    return pass->program != 0;
}

void sf_pass_gbuffer_run(const sf_pass_gbuffer *pass, const sf_screen_targets *targets,
                         GLuint vertex_array, GLsizei index_count,
                         const sf_texture_set *set)
{
    glUseProgram(pass->program);
    sf_bind_texture_set(pass->program, set);
    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->width, targets->height);
    const float far_depth = 1.0f;
    glClearNamedFramebufferfv(targets->framebuffer, GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE); /* scans and tentacle tips can be open */
    glBindVertexArray(vertex_array);
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void sf_pass_gbuffer_destroy(sf_pass_gbuffer *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
