/* Skin mode's texture-space diffusion (d'Eon and Luebke, GPU Gems 3 ch. 14).
 * Reads: the irradiance (targets->lightmap) and the stretch map. Writes:
 * targets->blur_temporary and targets->gaussian, one Gaussian of the profile
 * after another, and their RGB-weighted sum into targets->lightmap_blurred.
 * Each Gaussian costs the same two seven-tap passes whatever its width, so
 * the cost does not grow with the scatter radius (shaders/skin_diffusion.glsl). */
#include "renderer_internal.h"

/* GPU Gems 3, Table 14-1: the sum of Gaussians fitted to the three-layer
 * skin model, variances in mm^2. */
sf_diffusion_profile sf_diffusion_profile_deon(void)
{
    return (sf_diffusion_profile){
        .count = 6,
        .variance_mm2 = {0.0064f, 0.0484f, 0.187f, 0.567f, 1.99f, 7.41f},
        .weight = {{0.233f, 0.455f, 0.649f},
                   {0.100f, 0.336f, 0.344f},
                   {0.118f, 0.198f, 0.0f},
                   {0.113f, 0.007f, 0.007f},
                   {0.358f, 0.004f, 0.0f},
                   {0.078f, 0.0f, 0.0f}},
    };
}

bool sf_pass_skin_diffusion_create(sf_pass_skin_diffusion *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "skin_diffusion.glsl", NULL, err);
    return pass->program != 0;
}

static void blur_half(GLuint program, GLuint source, GLuint target, int size, int step_x,
                      int step_y, int sum_mode)
{
    glProgramUniform2i(program, glGetUniformLocation(program, "step_direction"), step_x,
                       step_y);
    glProgramUniform1i(program, glGetUniformLocation(program, "sum_mode"), sum_mode);
    glBindTextureUnit(SF_UNIT_INPUTS + 0, source);
    glBindImageTexture(0, target, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    sf_gpu_dispatch_2d(size, size);
}

void sf_pass_skin_diffusion_run(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffusion_profile *profile, const float scale_mm[3],
                                float mm_per_unit)
{
    GLuint program = pass->program;
    glUseProgram(program);
    glProgramUniform1f(program, glGetUniformLocation(program, "mm_per_unit"), mm_per_unit);
    glBindTextureUnit(SF_UNIT_INPUTS + 1, targets->stretch);
    glBindImageTexture(1, targets->lightmap_blurred, 0, GL_FALSE, 0, GL_READ_WRITE,
                       GL_RGBA16F);
    const float no_width[3] = {0, 0, 0};
    const float one[3] = {1, 1, 1};
    bool diffuse = scale_mm[0] > 0 || scale_mm[1] > 0 || scale_mm[2] > 0;
    int count = diffuse ? profile->count : 1;
    GLuint source = targets->lightmap;
    float previous[3] = {0, 0, 0};
    for (int g = 0; g < count; g++) {
        float variance[3];
        for (int c = 0; c < 3; c++) {
            float v = diffuse ? profile->variance_mm2[g] * scale_mm[c] * scale_mm[c] : 0;
            variance[c] = v > previous[c] ? v - previous[c] : 0;
            previous[c] = v;
        }
        glProgramUniform3fv(program, glGetUniformLocation(program, "variance_mm2"), 1,
                            diffuse ? variance : no_width);
        glProgramUniform3fv(program, glGetUniformLocation(program, "sum_weight"), 1,
                            diffuse ? profile->weight[g] : one);
        blur_half(program, source, targets->blur_temporary, targets->size, 1, 0, 0);
        blur_half(program, targets->blur_temporary, targets->gaussian, targets->size, 0, 1,
                  g == 0 ? 1 : 2);
        source = targets->gaussian;
    }
}

void sf_pass_skin_diffusion_destroy(sf_pass_skin_diffusion *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
