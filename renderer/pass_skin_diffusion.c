/* Skin mode's texture-space diffusion (d'Eon and Luebke, GPU Gems 3 ch. 14).
 * Reads: the irradiance (targets->lightmap) and the stretch map. Writes:
 * targets->blur_temporary and targets->gaussians, one Gaussian of the
 * profile after another, each into its own layer, and the weights that sum
 * them into the diffused light; for the lightmap-blurred view alone, that
 * sum into targets->lightmap_blurred. Each Gaussian costs the same two
 * seven-tap passes whatever its width, so the cost does not grow with the
 * scatter radius (shaders/skin_diffusion.glsl). */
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
    pass->sum_program =
        pass->program ? sf_gpu_compute_program(gpu, "skin_diffusion_sum.glsl", NULL, err) : 0;
    return pass->sum_program != 0;
}

/* A texture's one layer as an image (layer 0 of a 2D texture). */
typedef struct image_layer { GLuint texture; int layer; } image_layer;

static void blur_half(GLuint program, image_layer source, image_layer target, int size,
                      int step_x, int step_y)
{
    glProgramUniform2i(program, glGetUniformLocation(program, "step_direction"), step_x,
                       step_y);
    glBindImageTexture(1, source.texture, 0, GL_FALSE, source.layer, GL_READ_ONLY,
                       GL_RGBA16F);
    glBindImageTexture(0, target.texture, 0, GL_FALSE, target.layer, GL_WRITE_ONLY,
                       GL_RGBA16F);
    sf_gpu_dispatch_2d(size, size);
}

void sf_pass_skin_diffusion_run(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffusion_profile *profile, const float scale_mm[3],
                                float mm_per_unit, sf_diffused_light *out)
{
    GLuint program = pass->program;
    glUseProgram(program);
    glProgramUniform1f(program, glGetUniformLocation(program, "mm_per_unit"), mm_per_unit);
    glBindTextureUnit(SF_UNIT_INPUTS + 1, targets->stretch);
    bool diffuse = scale_mm[0] > 0 || scale_mm[1] > 0 || scale_mm[2] > 0;
    *out = (sf_diffused_light){.gaussians = targets->gaussians,
                               .count = diffuse ? profile->count : 1,
                               .weight = {{1, 1, 1}}};
    image_layer source = {targets->lightmap, 0};
    const image_layer temporary = {targets->blur_temporary, 0};
    float previous[3] = {0, 0, 0};
    for (int g = 0; g < out->count; g++) {
        float variance[3] = {0, 0, 0};
        for (int c = 0; c < 3 && diffuse; c++) {
            float v = profile->variance_mm2[g] * scale_mm[c] * scale_mm[c];
            variance[c] = v > previous[c] ? v - previous[c] : 0;
            previous[c] = v;
            out->weight[g][c] = profile->weight[g][c];
        }
        glProgramUniform3fv(program, glGetUniformLocation(program, "variance_mm2"), 1,
                            variance);
        image_layer gaussian = {targets->gaussians, g};
        blur_half(program, source, temporary, targets->size, 1, 0);
        blur_half(program, temporary, gaussian, targets->size, 0, 1);
        source = gaussian;
    }
}

void sf_diffused_light_bind(GLuint program, const sf_diffused_light *light)
{
    glBindTextureUnit(SF_UNIT_INPUTS + 5, light->gaussians);
    glProgramUniform1i(program, glGetUniformLocation(program, "profile_gaussian_count"),
                       light->count);
    glProgramUniform3fv(program, glGetUniformLocation(program, "profile_gaussian_weight"),
                        light->count, &light->weight[0][0]);
}

void sf_pass_skin_diffusion_sum(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffused_light *light)
{
    glUseProgram(pass->sum_program);
    sf_diffused_light_bind(pass->sum_program, light);
    glBindImageTexture(0, targets->lightmap_blurred, 0, GL_FALSE, 0, GL_WRITE_ONLY,
                       GL_RGBA16F);
    sf_gpu_dispatch_2d(targets->size, targets->size);
}

void sf_pass_skin_diffusion_destroy(sf_pass_skin_diffusion *pass)
{
    glDeleteProgram(pass->program);
    glDeleteProgram(pass->sum_program);
    pass->program = pass->sum_program = 0;
}
