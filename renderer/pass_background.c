/* Background pass. Reads: depth, the environment map, frame uniforms.
 * Writes: hdr_colour where the depth is still at the far plane. */
#include "renderer_internal.h"
#include "sf_gl_program.h"

bool sf_pass_background_create(sf_pass_background *pass, sf_error *err)
{
    pass->program = sf_gl_program_graphics("fullscreen_vertex.glsl",
                                           "background_fragment.glsl", NULL, err);
    glCreateVertexArrays(1, &pass->empty_vertex_array);
    return pass->program != 0;
}

void sf_pass_background_run(const sf_pass_background *pass,
                            const sf_frame_targets *targets, GLuint environment)
{
    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->width, targets->height);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL); /* the triangle sits at depth 1: empty pixels only */
    glDepthMask(GL_FALSE);
    glUseProgram(pass->program);
    glBindTextureUnit(SF_UNIT_ENVIRONMENT, environment);
    glBindVertexArray(pass->empty_vertex_array);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glDepthMask(GL_TRUE);
}

void sf_pass_background_destroy(sf_pass_background *pass)
{
    glDeleteProgram(pass->program);
    glDeleteVertexArrays(1, &pass->empty_vertex_array);
    pass->program = pass->empty_vertex_array = 0;
}
