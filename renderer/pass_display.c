/* Display pass (compute). Reads: the presented linear image. Writes: its
 * display encoding: colour views through exposure and the OCIO
 * display/view transform (the GLSL OCIO generates), data views as they are. */
#include "renderer_internal.h"

#include <math.h>
#include <string.h>

static GLuint upload_lut(sf_gpu *gpu, const sf_colour_lut *lut, GLenum *target)
{
    GLenum format = lut->channels == 1 ? GL_RED : GL_RGB;
    GLenum internal = lut->channels == 1 ? GL_R32F : GL_RGB32F;
    GLenum filter = lut->linear_filter ? GL_LINEAR : GL_NEAREST;
    GLuint texture;
    *target = lut->kind == SF_COLOUR_LUT_3D ? GL_TEXTURE_3D
              : lut->height > 1 || lut->kind == SF_COLOUR_LUT_2D ? GL_TEXTURE_2D
                                                                  : GL_TEXTURE_1D;
    glCreateTextures(*target, 1, &texture);
    gpu->counters.gl_objects_created++;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    if (*target == GL_TEXTURE_3D) {
        glTextureStorage3D(texture, 1, internal, lut->width, lut->height, lut->depth);
        glTextureSubImage3D(texture, 0, 0, 0, 0, lut->width, lut->height, lut->depth,
                            format, GL_FLOAT, lut->values);
    } else if (*target == GL_TEXTURE_2D) {
        glTextureStorage2D(texture, 1, internal, lut->width, lut->height);
        glTextureSubImage2D(texture, 0, 0, 0, lut->width, lut->height, format, GL_FLOAT,
                            lut->values);
    } else {
        glTextureStorage1D(texture, 1, internal, lut->width);
        glTextureSubImage1D(texture, 0, 0, lut->width, format, GL_FLOAT, lut->values);
    }
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, filter);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, filter);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    return texture;
}

bool sf_pass_display_create(sf_pass_display *pass, sf_gpu *gpu,
                            const sf_colour_config *colour, const char *display,
                            const char *view, sf_error *err)
{
    memset(pass, 0, sizeof *pass);
    sf_colour_display_shader shader = {0};
    if (!sf_colour_display_shader_create(colour, display, view, "sf_ocio_display",
                                         &shader, err))
        return false;
    if (shader.lut_count > 8) {
        sf_colour_display_shader_free(&shader);
        return sf_error_set(err, "OCIO view '%s' needs %d lookup tables (at most 8)",
                            view ? view : "(default)", shader.lut_count);
    }
    pass->program = sf_gpu_compute_program(gpu, "display_transform.glsl", shader.glsl, err);
    if (pass->program) {
        pass->exposure_location = glGetUniformLocation(pass->program, "exposure_scale");
        pass->lut_count = shader.lut_count;
        for (int i = 0; i < shader.lut_count; i++) {
            pass->luts[i] = upload_lut(gpu, &shader.luts[i], &pass->lut_targets[i]);
            glProgramUniform1i(pass->program,
                               glGetUniformLocation(pass->program, shader.luts[i].sampler_name),
                               SF_UNIT_DISPLAY_LUTS + i);
        }
    }
    sf_colour_display_shader_free(&shader);
    return pass->program != 0;
}

void sf_pass_display_run(const sf_pass_display *pass, const sf_present_targets *present,
                         float exposure, bool is_colour)
{
    glUseProgram(pass->program);
    glProgramUniform1f(pass->program, pass->exposure_location, exp2f(exposure));
    glProgramUniform1i(pass->program, glGetUniformLocation(pass->program, "is_colour"),
                       is_colour);
    glBindTextureUnit(SF_UNIT_INPUTS, present->linear);
    for (int i = 0; i < pass->lut_count; i++)
        glBindTextureUnit(SF_UNIT_DISPLAY_LUTS + i, pass->luts[i]);
    glBindImageTexture(0, present->display, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    sf_gpu_dispatch_2d(present->width, present->height);
}

void sf_pass_display_destroy(sf_pass_display *pass)
{
    glDeleteProgram(pass->program);
    if (pass->lut_count)
        glDeleteTextures(pass->lut_count, pass->luts);
    memset(pass, 0, sizeof *pass);
}
