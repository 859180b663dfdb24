/* The prefiltered environment, split-sum specular's first factor (Karis
 * 2013; shaders/environment_prefilter.glsl). Reads: the environment map
 * (equirect radiance with its full mip chain). Writes: a new RGBA16F
 * equirect texture whose level k is the radiance convolved with GGX of
 * roughness k / (levels - 1). Runs once per environment. */
#include "renderer_internal.h"

bool sf_pass_environment_prefilter_create(sf_pass_environment_prefilter *pass, sf_gpu *gpu,
                                          sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "environment_prefilter.glsl", NULL, err);
    return pass->program != 0;
}

GLuint sf_pass_environment_prefilter_run(const sf_pass_environment_prefilter *pass,
                                         sf_gpu *gpu, GLuint environment, int width)
{
    /* Level 0 (a mirror) at most 512 wide, 0.7 degrees a texel; each level
     * halves the texels while its lobe widens faster (the reflected lobe's
     * half width at half maximum is about 1.3 alpha radians: 4.6 degrees
     * at roughness 0.25 on 1.4-degree texels, 18.5 at 0.5 on 2.8, 42 at
     * 0.75 on 5.6). */
    int base_width = width < 512 ? width : 512, levels = 1;
    while (levels < SF_PREFILTER_LEVELS && base_width >> levels > 1)
        levels++;
    GLuint prefiltered = sf_gpu_texture(gpu, GL_RGBA16F, base_width, base_width / 2, levels);
    glTextureParameteri(prefiltered, GL_TEXTURE_WRAP_S, GL_REPEAT); /* around the horizon */
    glUseProgram(pass->program);
    glBindTextureUnit(SF_UNIT_INPUTS, environment);
    GLint roughness = glGetUniformLocation(pass->program, "roughness");
    for (int k = 0; k < levels; k++) {
        glProgramUniform1f(pass->program, roughness, levels > 1 ? (float)k / (levels - 1) : 0);
        glBindImageTexture(0, prefiltered, k, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
        int level_width = base_width >> k, level_height = base_width / 2 >> k;
        sf_gpu_dispatch_2d(level_width, level_height > 0 ? level_height : 1);
    }
    return prefiltered;
}

void sf_pass_environment_prefilter_destroy(sf_pass_environment_prefilter *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
