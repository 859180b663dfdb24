/* Skin mode's texture-space irradiance (shaders/skin_irradiance.glsl).
 * Reads: the texture-space position, normal, tangent and stretch, the
 * height and roughness maps, the shadow maps, frame uniforms and the
 * profile (for transmission). Writes: the lightmap (the light entering the
 * skin, a = UV chart + 1) and the bumped normal. */
#include "renderer_internal.h"

bool sf_pass_skin_irradiance_create(sf_pass_skin_irradiance *pass, sf_gpu *gpu,
                                    sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "skin_irradiance.glsl", NULL, err);
    return pass->program != 0;
}

void sf_pass_skin_irradiance_run(const sf_pass_skin_irradiance *pass,
                                 const sf_texture_space_targets *targets,
                                 const sf_shadow_targets *shadows,
                                 const sf_diffusion_profile *profile,
                                 const sf_texture_set *set, bool keep_bumped_normal)
{
    GLuint program = pass->program;
    sf_bind_texture_space_surface(program, targets, set, keep_bumped_normal);
    sf_bind_shadow_maps(shadows);
    glProgramUniform1i(program, glGetUniformLocation(program, "profile_count"), profile->count);
    glProgramUniform1fv(program, glGetUniformLocation(program, "profile_variance_mm2"),
                        profile->count, profile->variance_mm2);
    glProgramUniform3fv(program, glGetUniformLocation(program, "profile_weight"),
                        profile->count, &profile->weight[0][0]);
    sf_gpu_dispatch_2d(targets->size, targets->size);
}

void sf_pass_skin_irradiance_destroy(sf_pass_skin_irradiance *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
