/* Skin mode's composition (shaders/skin_compose.glsl). Reads: depth,
 * normal (+ specular map), albedo (+ roughness map), UV, SSAO or GTAO, the
 * diffused light (the profile's Gaussians and their weights), the shadow
 * maps, the environment, frame uniforms. Writes: hdr_colour: the final
 * image or one of its terms. */
#include "renderer_internal.h"

bool sf_pass_skin_compose_create(sf_pass_skin_compose *pass, sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "skin_compose.glsl", NULL, err);
    return pass->program != 0;
}

void sf_pass_skin_compose_run(const sf_pass_skin_compose *pass,
                              const sf_screen_targets *targets,
                              const sf_diffused_light *diffused, GLuint environment,
                              const sf_shadow_targets *shadows, sf_render_view view)
{
    sf_bind_shadow_maps(shadows);
    sf_compose_bind(pass->program, targets, diffused->gaussians, environment, view);
    sf_diffused_light_bind(pass->program, diffused);
    sf_gpu_dispatch_2d(targets->width, targets->height);
}

void sf_pass_skin_compose_destroy(sf_pass_skin_compose *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
