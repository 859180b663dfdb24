/* GGX's BRDF table, split-sum specular's second factor (Karis 2013;
 * shaders/brdf_lut.glsl): (A, B) over (n.v, roughness), so that specular =
 * prefiltered radiance * (F0 A + B). Reads nothing. Writes: a new RG16F
 * texture, SF_BRDF_LUT_SIZE a side. Made once, with the renderer; the
 * program is not kept. */
#include "renderer_internal.h"

bool sf_pass_brdf_lut_make(sf_gpu *gpu, GLuint *lut, sf_error *err)
{
    GLuint program = sf_gpu_compute_program(gpu, "brdf_lut.glsl", NULL, err);
    if (!program)
        return false;
    *lut = sf_gpu_texture(gpu, GL_RG16F, SF_BRDF_LUT_SIZE, SF_BRDF_LUT_SIZE, 1);
    glUseProgram(program);
    glBindImageTexture(0, *lut, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG16F);
    sf_gpu_dispatch_2d(SF_BRDF_LUT_SIZE, SF_BRDF_LUT_SIZE);
    glDeleteProgram(program);
    return true;
}
