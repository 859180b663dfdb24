/* Texture-space diffusion blur (thesis 2.3.2). Reads: the lightmap.
 * Writes: the u-blurred temporary, then the blurred lightmap. The kernel
 * size is the translucency parameter in texels; below 2 the lightmap is
 * copied as it is. */
#include "renderer_internal.h"

#include <math.h>

bool sf_pass_tsd_blur_create(sf_pass_tsd_blur *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "tsd_blur.glsl", NULL, err);
    return pass->program != 0;
}

static void blur_once(const sf_pass_tsd_blur *pass, GLuint source, GLuint target, int size,
                      int step_x, int step_y, int radius, float sigma, bool mark_reached)
{
    glProgramUniform2i(pass->program, glGetUniformLocation(pass->program, "step_direction"),
                       step_x, step_y);
    glProgramUniform1i(pass->program, glGetUniformLocation(pass->program, "radius"), radius);
    glProgramUniform1f(pass->program, glGetUniformLocation(pass->program, "sigma"), sigma);
    glProgramUniform1i(pass->program, glGetUniformLocation(pass->program, "mark_reached"),
                       mark_reached);
    glBindTextureUnit(SF_UNIT_INPUTS, source);
    glBindImageTexture(0, target, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    sf_gpu_dispatch_2d(size, size);
}

void sf_pass_tsd_blur_run(const sf_pass_tsd_blur *pass, const sf_texture_space_targets *targets,
                          int kernel_size)
{
    int size = targets->size;
    if (kernel_size < 2) {
        glCopyImageSubData(targets->lightmap, GL_TEXTURE_2D, 0, 0, 0, 0,
                           targets->lightmap_blurred, GL_TEXTURE_2D, 0, 0, 0, 0, size, size, 1);
        return;
    }
    glUseProgram(pass->program);
    int radius = (kernel_size - 1) / 2;
    float sigma = (float)kernel_size / 6.0f;
    blur_once(pass, targets->lightmap, targets->blur_temporary, size, 1, 0, radius, sigma, false);
    blur_once(pass, targets->blur_temporary, targets->lightmap_blurred, size, 0, 1, radius,
              sigma, true);
}

void sf_pass_tsd_blur_destroy(sf_pass_tsd_blur *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
