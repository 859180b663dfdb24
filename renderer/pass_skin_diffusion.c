/* Skin mode's texture-space diffusion (d'Eon and Luebke, GPU Gems 3 ch. 14).
 * Reads: the irradiance (targets->lightmap) and the stretch map. Writes:
 * targets->blur_temporary and targets->gaussians, one Gaussian of the
 * profile after another, each into its own layer, and the weights that sum
 * them into the diffused light; for the lightmap-blurred view alone, that
 * sum into targets->lightmap_blurred. Each Gaussian costs the same two
 * seven-tap passes whatever its width, so the cost does not grow with the
 * scatter radius (shaders/skin_diffusion.glsl).
 *   The wide Gaussians are made at half the lightmap's size
 * (targets->gaussians_half): from the first one at least
 * HALF_SIZE_SIGMA_TEXELS lightmap texels wide, the last full-size one is
 * halved (skin_diffusion_downsample.glsl) and the chain goes on there, a
 * quarter of the texels a pass; their weighted sum is one more texture
 * (skin_diffusion_half_sum.glsl), which the composition filters. Such a
 * Gaussian keeps little at the half-size texels' Nyquist frequency (a
 * response of exp(-2 pi^2 sigma^2 / 16), sigma in full-size texels: 0.7%
 * at 2), and the halving and the bilinear reading add a known variance,
 * which the first half-size Gaussian blurs that much less. */
#include "renderer_internal.h"

#include <math.h>

/* In full-size texels at the mesh's mean texel size: the narrowest
 * channel's standard deviation from which the Gaussians are made at half
 * size. */
#define HALF_SIZE_SIGMA_TEXELS 2.0f
/* Per axis, in half-size texels: the 2 x 2 average (1/16: a box of two
 * full-size texels, 1/4 of theirs) and the bilinear reading (1/6, its
 * tent's mean over the texel). */
#define HALF_SIZE_ADDED_VARIANCE (1.0f / 16 + 1.0f / 6)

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
    pass->downsample_program =
        pass->program
            ? sf_gpu_compute_program(gpu, "skin_diffusion_downsample.glsl", NULL, err)
            : 0;
    pass->half_sum_program =
        pass->downsample_program
            ? sf_gpu_compute_program(gpu, "skin_diffusion_half_sum.glsl", NULL, err)
            : 0;
    pass->sum_program = pass->half_sum_program
                            ? sf_gpu_compute_program(gpu, "skin_diffusion_sum.glsl", NULL, err)
                            : 0;
    return pass->sum_program != 0;
}

/* A texture's one layer as an image (layer 0 of a 2D texture). */
typedef struct image_layer { GLuint texture; int layer; } image_layer;

/* One of a Gaussian's two passes, over target's size x size texels. */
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

/* One compute program from a layer into another of size x size. */
static void layer_to_layer(GLuint program, image_layer source, image_layer target, int size)
{
    glUseProgram(program);
    glBindImageTexture(1, source.texture, 0, GL_FALSE, source.layer, GL_READ_ONLY,
                       GL_RGBA16F);
    glBindImageTexture(0, target.texture, 0, GL_FALSE, target.layer, GL_WRITE_ONLY,
                       GL_RGBA16F);
    sf_gpu_dispatch_2d(size, size);
}

/* The uniforms of profile_gaussians.glsl, which the half-size sum shares. */
static void set_profile_uniforms(GLuint program, const sf_diffused_light *light)
{
    glProgramUniform1i(program, glGetUniformLocation(program, "profile_gaussian_count"),
                       light->count);
    glProgramUniform1i(program, glGetUniformLocation(program, "profile_first_half"),
                       light->first_half);
    glProgramUniform3fv(program, glGetUniformLocation(program, "profile_gaussian_weight"),
                        light->count, &light->weight[0][0]);
    float half_weight[3] = {0, 0, 0};
    for (int g = light->first_half; g < light->count; g++)
        for (int c = 0; c < 3; c++)
            half_weight[c] += light->weight[g][c];
    glProgramUniform3fv(program, glGetUniformLocation(program, "profile_half_weight"), 1,
                        half_weight);
}

void sf_pass_skin_diffusion_run(const sf_pass_skin_diffusion *pass,
                                const sf_texture_space_targets *targets,
                                const sf_diffusion_profile *profile, const float scale_mm[3],
                                float mm_per_unit, float texel_mm, sf_diffused_light *out)
{
    GLuint program = pass->program;
    glProgramUniform1f(program, glGetUniformLocation(program, "mm_per_unit"), mm_per_unit);
    glBindTextureUnit(SF_UNIT_INPUTS + 1, targets->stretch);
    bool diffuse = scale_mm[0] > 0 || scale_mm[1] > 0 || scale_mm[2] > 0;
    *out = (sf_diffused_light){.gaussians = targets->gaussians,
                               .half_sum = targets->half_sum,
                               .count = diffuse ? profile->count : 1,
                               .weight = {{1, 1, 1}}};
    out->first_half = out->count;
    image_layer source = {targets->lightmap, 0};
    image_layer temporary = {targets->blur_temporary, 0};
    int size = targets->size;
    float previous[3] = {0, 0, 0};
    for (int g = 0; g < out->count; g++) {
        float variance[3] = {0, 0, 0}, narrowest = INFINITY;
        for (int c = 0; c < 3 && diffuse; c++) {
            float v = profile->variance_mm2[g] * scale_mm[c] * scale_mm[c];
            variance[c] = v > previous[c] ? v - previous[c] : 0;
            previous[c] = v;
            out->weight[g][c] = profile->weight[g][c];
            narrowest = fminf(narrowest, sqrtf(v));
        }
        float added = 0;
        if (g > 0 && out->first_half == out->count && texel_mm > 0 &&
            narrowest >= HALF_SIZE_SIGMA_TEXELS * texel_mm) {
            out->first_half = g;
            size = (targets->size + 1) / 2;
            image_layer halved = {targets->gaussians_half, g - 1};
            layer_to_layer(pass->downsample_program, source, halved, size);
            source = halved;
            temporary = (image_layer){targets->blur_temporary_half, 0};
            added = HALF_SIZE_ADDED_VARIANCE;
        }
        glUseProgram(program);
        glProgramUniform3fv(program, glGetUniformLocation(program, "variance_mm2"), 1,
                            variance);
        glProgramUniform1f(program, glGetUniformLocation(program, "added_variance_texels2"),
                           added);
        image_layer gaussian = {g < out->first_half ? targets->gaussians : targets->gaussians_half,
                                g};
        blur_half(program, source, temporary, size, 1, 0);
        blur_half(program, temporary, gaussian, size, 0, 1);
        source = gaussian;
    }
    if (out->first_half < out->count) {
        glUseProgram(pass->half_sum_program);
        set_profile_uniforms(pass->half_sum_program, out);
        glBindTextureUnit(SF_UNIT_INPUTS + 6, targets->gaussians_half);
        glBindImageTexture(0, targets->half_sum, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
        sf_gpu_dispatch_2d(size, size);
    }
}

void sf_diffused_light_bind(GLuint program, const sf_diffused_light *light)
{
    glBindTextureUnit(SF_UNIT_INPUTS + 5, light->gaussians);
    glBindTextureUnit(SF_UNIT_INPUTS + 7, light->half_sum);
    set_profile_uniforms(program, light);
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
    glDeleteProgram(pass->downsample_program);
    glDeleteProgram(pass->half_sum_program);
    glDeleteProgram(pass->sum_program);
    pass->program = pass->downsample_program = pass->half_sum_program = pass->sum_program = 0;
}
