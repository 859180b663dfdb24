/* Forward pass. Reads: mesh, texture set (albedo, normal, specular), frame
 * uniforms (camera, lights, irradiance). Writes: hdr_colour, depth. */
#include "renderer_internal.h"
#include "sf_gl_program.h"

bool sf_pass_forward_create(sf_pass_forward *pass, sf_error *err)
{
    pass->program = sf_gl_program_graphics("forward_vertex.glsl",
                                           "forward_fragment.glsl", NULL, err);
    return pass->program != 0;
}

/* A channel is either its texture or its constant; the shader branches on a
 * uniform, so the same program serves every combination. */
static void bind_channel(GLuint program, const sf_texture_set *set, sf_channel channel,
                         const char *constant_name, int *has_map)
{
    glProgramUniform4fv(program, glGetUniformLocation(program, constant_name), 1,
                        set->constants[channel]);
    *has_map = set->textures[channel] != 0;
    glBindTextureUnit(SF_UNIT_CHANNELS + channel, set->textures[channel]);
}

void sf_pass_forward_run(const sf_pass_forward *pass, const sf_frame_targets *targets,
                         GLuint vertex_array, GLsizei index_count,
                         const sf_texture_set *set)
{
    int has_map[4] = {0};
    bind_channel(pass->program, set, SF_CHANNEL_ALBEDO, "albedo_constant", &has_map[0]);
    bind_channel(pass->program, set, SF_CHANNEL_NORMAL, "normal_constant", &has_map[1]);
    bind_channel(pass->program, set, SF_CHANNEL_SPECULAR, "specular_constant", &has_map[2]);
    glProgramUniform4iv(pass->program, glGetUniformLocation(pass->program, "has_map"), 1,
                        has_map);

    glBindFramebuffer(GL_FRAMEBUFFER, targets->framebuffer);
    glViewport(0, 0, targets->width, targets->height);
    /* Only depth is cleared: the background pass writes every pixel the
     * mesh leaves empty. */
    const float far_depth = 1.0f;
    glClearNamedFramebufferfv(targets->framebuffer, GL_DEPTH, 0, &far_depth);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_CULL_FACE); /* scans and tentacle tips can be open */
    glUseProgram(pass->program);
    glBindVertexArray(vertex_array);
    glDrawElements(GL_TRIANGLES, index_count, GL_UNSIGNED_INT, NULL);
    glBindVertexArray(0);
}

void sf_pass_forward_destroy(sf_pass_forward *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
