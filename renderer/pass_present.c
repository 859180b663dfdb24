/* Presenting a view. Reads: one intermediate (and depth, to mask the
 * background). Writes: the presented linear image, at the source's size. */
#include "renderer_internal.h"

bool sf_pass_present_create(sf_pass_present *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "present_view.glsl", NULL, err);
    return pass->program != 0;
}

void sf_pass_present_run(const sf_pass_present *pass, const sf_present_targets *present,
                         GLuint source, GLuint depth, const sf_present_mapping *mapping)
{
    GLuint program = pass->program;
    glUseProgram(program);
    glProgramUniform1i(program, glGetUniformLocation(program, "mode"), mapping->mode);
    glProgramUniform1i(program, glGetUniformLocation(program, "mask"), mapping->mask);
    glProgramUniform4fv(program, glGetUniformLocation(program, "scale_offset"), 1,
                        mapping->scale_offset);
    glBindTextureUnit(SF_UNIT_INPUTS + 0, source);
    glBindTextureUnit(SF_UNIT_INPUTS + 1, depth);
    glBindImageTexture(0, present->linear, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    sf_gpu_dispatch_2d(present->width, present->height);
}

void sf_pass_present_destroy(sf_pass_present *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
