/* Multi-scale SSAO (thesis 3.2). Reads: depth, the view-space normal,
 * frame uniforms. Writes: the three raw maps (high, medium, low in r, g,
 * b), then their 3x3-blurred versions and Equation 2's combination (a). */
#include "renderer_internal.h"

bool sf_pass_ssao_create(sf_pass_ssao *pass, sf_gpu *gpu, sf_error *err)
{
    pass->sample_program = sf_gpu_compute_program(gpu, "ssao_sample.glsl", NULL, err);
    pass->combine_program =
        pass->sample_program ? sf_gpu_compute_program(gpu, "ssao_combine.glsl", NULL, err) : 0;
    return pass->combine_program != 0;
}

void sf_pass_ssao_run(const sf_pass_ssao *pass, const sf_screen_targets *targets,
                      const sf_ssao_scale scales[SF_SSAO_SCALES])
{
    /* The thesis's radii are for 1920x1080; they scale with the height. */
    float scale = (float)targets->height / 1080.0f;
    GLuint program = pass->sample_program;
    glUseProgram(program);
    glProgramUniform3i(program, glGetUniformLocation(program, "sample_counts"),
                       scales[0].samples, scales[1].samples, scales[2].samples);
    glProgramUniform3f(program, glGetUniformLocation(program, "radius_pixels"),
                       scales[0].radius_pixels * scale, scales[1].radius_pixels * scale,
                       scales[2].radius_pixels * scale);
    glBindTextureUnit(SF_UNIT_INPUTS + 0, targets->depth);
    glBindTextureUnit(SF_UNIT_INPUTS + 1, targets->normal);
    glBindImageTexture(0, targets->ssao_raw, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    sf_gpu_dispatch_2d(targets->width, targets->height);

    program = pass->combine_program;
    glUseProgram(program);
    glProgramUniform3f(program, glGetUniformLocation(program, "weights"), scales[0].weight,
                       scales[1].weight, scales[2].weight);
    glBindTextureUnit(SF_UNIT_INPUTS, targets->ssao_raw);
    glBindImageTexture(0, targets->ssao, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    sf_gpu_dispatch_2d(targets->width, targets->height);
}

void sf_pass_ssao_destroy(sf_pass_ssao *pass)
{
    glDeleteProgram(pass->sample_program);
    glDeleteProgram(pass->combine_program);
    pass->sample_program = pass->combine_program = 0;
}
