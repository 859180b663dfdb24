/* Composition, Equation 4 (thesis 6.1). Reads: depth, normal, albedo, UV,
 * the combined SSAO or GTAO, the blurred lightmap, the environment, frame
 * uniforms. Writes: hdr_colour: the final image, or one of its terms. */
#include "renderer_internal.h"

bool sf_pass_compose_create(sf_pass_compose *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "compose.glsl", NULL, err);
    return pass->program != 0;
}

void sf_compose_bind(GLuint program, const sf_screen_targets *targets, GLuint lightmap,
                     GLuint environment, sf_render_view view)
{
    int term = view == SF_VIEW_SSS ? 1 : view == SF_VIEW_SPECULAR ? 2
             : view == SF_VIEW_REFLECTION ? 3 : view == SF_VIEW_AO ? 4 : 0;
    glUseProgram(program);
    glProgramUniform1i(program, glGetUniformLocation(program, "output_term"), term);
    glBindTextureUnit(SF_UNIT_ENVIRONMENT, environment);
    const GLuint inputs[7] = {targets->depth, targets->normal, targets->albedo, targets->uv,
                              targets->ssao, lightmap, targets->gtao};
    for (int i = 0; i < 7; i++)
        glBindTextureUnit(SF_UNIT_INPUTS + i, inputs[i]);
    glBindImageTexture(0, targets->hdr_colour, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
}

void sf_pass_compose_run(const sf_pass_compose *pass, const sf_screen_targets *targets,
                         GLuint lightmap_blurred, GLuint environment, sf_render_view view)
{
    sf_compose_bind(pass->program, targets, lightmap_blurred, environment, view);
    sf_gpu_dispatch_2d(targets->width, targets->height);
}

void sf_pass_compose_destroy(sf_pass_compose *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
