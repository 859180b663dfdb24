/* Texture-space lighting (thesis 2.3.1, Equation 4 line 1). Reads: the
 * texture-space position, normal and tangent, the height map, frame
 * uniforms (lights, irradiance, skin parameters). Writes: the lightmap
 * (ambient + diffuse, alpha = coverage) and the bumped normal. */
#include "renderer_internal.h"

bool sf_pass_texture_space_lighting_create(sf_pass_texture_space_lighting *pass,
                                           sf_gpu *gpu, sf_error *err)
{
    pass->program = sf_gpu_compute_program(gpu, "texture_space_lighting.glsl", NULL, err);
    return pass->program != 0;
}

void sf_bind_texture_space_surface(GLuint program, const sf_texture_space_targets *targets,
                                   const sf_texture_set *set, bool keep_bumped_normal)
{
    glUseProgram(program);
    sf_bind_texture_set(program, set);
    const GLuint inputs[4] = {targets->position, targets->normal, targets->tangent,
                              targets->stretch};
    for (int i = 0; i < 4; i++)
        glBindTextureUnit(SF_UNIT_INPUTS + i, inputs[i]);
    glBindImageTexture(0, targets->lightmap, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glBindImageTexture(1, targets->bumped_normal, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    glProgramUniform1i(program, glGetUniformLocation(program, "keep_bumped_normal"),
                       keep_bumped_normal);
}

void sf_pass_texture_space_lighting_run(const sf_pass_texture_space_lighting *pass,
                                        const sf_texture_space_targets *targets,
                                        const sf_texture_set *set, bool keep_bumped_normal)
{
    sf_bind_texture_space_surface(pass->program, targets, set, keep_bumped_normal);
    sf_gpu_dispatch_2d(targets->size, targets->size);
}

void sf_pass_texture_space_lighting_destroy(sf_pass_texture_space_lighting *pass)
{
    glDeleteProgram(pass->program);
    pass->program = 0;
}
