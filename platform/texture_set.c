#include "sf_texture_set.h"
#include "sf_gl_compute.h"
#include "sf_gpu_limits.h"
#include "sf_image.h"

#include <string.h>

static const char *const channel_names[SF_CHANNEL_COUNT] = {
    "albedo", "height", "normal", "reflectivity", "specular", "roughness",
};

static const char *const skin_key_names[SF_SKIN_KEY_COUNT] = {
    "bumpiness", "reflectivity", "translucency", "ambient", "diffuse", "specular",
    "specular_exponent", "scatter_radius_mm", "roughness", "ior",
};

const char *sf_skin_key_name(sf_skin_key key)
{
    return key >= 0 && key < SF_SKIN_KEY_COUNT ? skin_key_names[key] : "?";
}

static const char *const shading_names[SF_SHADING_COUNT] = {
    [SF_SHADING_SKIN] = "skin",
    [SF_SHADING_THESIS] = "thesis",
};

const char *sf_shading_name(sf_shading shading)
{
    return shading >= 0 && shading < SF_SHADING_COUNT ? shading_names[shading] : "?";
}

bool sf_shading_from_name(const char *name, sf_shading *out)
{
    for (int i = 0; i < SF_SHADING_COUNT; i++)
        if (strcmp(name, shading_names[i]) == 0) {
            *out = (sf_shading)i;
            return true;
        }
    return false;
}

const sf_json_range sf_skin_scatter_radius_range = {0, SF_MAX_SCATTER_RADIUS_MM, false, false};
const sf_json_range sf_skin_roughness_range = {0, 1, false, false};
const sf_json_range sf_skin_ior_range = {1, 3, false, false};

int sf_skin_key_components(sf_skin_key key)
{
    return key == SF_SKIN_SCATTER_RADIUS ? 3 : 1;
}

const char *sf_channel_name(sf_channel channel)
{
    return channel >= 0 && channel < SF_CHANNEL_COUNT ? channel_names[channel] : "?";
}

void sf_texture_set_defaults(sf_texture_set *set)
{
    memset(set, 0, sizeof *set);
    static const float defaults[SF_CHANNEL_COUNT][4] = {
        [SF_CHANNEL_ALBEDO] = {0.65f, 0.65f, 0.65f, 1.0f},
        [SF_CHANNEL_HEIGHT] = {0.5f, 0.5f, 0.5f, 1.0f},
        [SF_CHANNEL_NORMAL] = {0.5f, 0.5f, 1.0f, 1.0f},
        [SF_CHANNEL_REFLECTIVITY] = {1.0f, 1.0f, 1.0f, 1.0f},
        [SF_CHANNEL_SPECULAR] = {1.0f, 1.0f, 1.0f, 1.0f},
        [SF_CHANNEL_ROUGHNESS] = {1.0f, 1.0f, 1.0f, 1.0f},
    };
    memcpy(set->constants, defaults, sizeof defaults);
    set->owns_textures = 1;
    set->shading = -1;
}

/* A grey (or grey + alpha) colour map as RGB(A): OCIO converts colour, and
 * a grey sRGB value needs the same decoding as a colour one. */
static bool grey_to_rgb(sf_image *image, sf_error *err)
{
    sf_image rgb = {0};
    int channels = image->channels == 2 ? 4 : 3;
    if (!sf_image_alloc(&rgb, image->width, image->height, channels, SF_PIXEL_FLOAT, err))
        return false;
    const float *from = image->pixels;
    float *to = rgb.pixels;
    size_t count = (size_t)image->width * image->height;
    for (size_t i = 0; i < count; i++) {
        const float *grey = from + i * image->channels;
        float *colour = to + i * channels;
        colour[0] = colour[1] = colour[2] = grey[0];
        if (channels == 4)
            colour[3] = grey[1];
    }
    sf_image_free(image);
    *image = rgb;
    return true;
}

bool sf_texture_read_image(unsigned texture, sf_image *out, sf_error *err)
{
    int width = 0, height = 0;
    glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_WIDTH, &width);
    glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_HEIGHT, &height);
    if (!sf_image_alloc(out, width, height, 4, SF_PIXEL_FLOAT, err))
        return false;
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)sf_image_size_bytes(out),
                      out->pixels);
    sf_image_flip_rows(out);
    return true;
}

bool sf_texture_fits_the_gpu(void *limits, int width, int height, sf_error *err)
{
    sf_gpu_need need = {"the image", width, height,
                        sf_gpu_texture_bytes(GL_RGBA16F, width, height,
                                             sf_gpu_mip_levels(width, height)),
                        0};
    return sf_gpu_limits_check(limits, &need, err);
}

unsigned sf_texture_load_image(const char *path, const sf_colour_config *colour,
                               sf_image_decoding decoding, sf_error *err)
{
    sf_image file = {0}, pixels = {0};
    sf_gpu_limits limits = sf_gpu_limits_query();
    if (!sf_image_read_checked(path, sf_texture_fits_the_gpu, &limits, &file, err))
        return 0;
    /* Integer samples (PNG, JPEG, TIFF) hold display-encoded colour; float
     * ones (EXR, HDR) are scene-linear already, as those formats store it. */
    bool encoded = file.type == SF_PIXEL_U8 || file.type == SF_PIXEL_U16;
    bool ok = sf_image_convert(&file, SF_PIXEL_FLOAT, &pixels, err);
    sf_image_free(&file);
    if (ok && decoding == SF_DECODE_COLOUR && pixels.channels < 3)
        ok = grey_to_rgb(&pixels, err);
    if (ok && encoded && decoding != SF_DECODE_DATA && pixels.channels >= 3)
        ok = sf_colour_to_scene_linear(colour, NULL, &pixels, err);
    if (!ok) {
        sf_image_free(&pixels);
        sf_error_prefix(err, "%s", path);
        return 0;
    }
    /* UVs follow OpenGL's convention, v = 0 at the bottom of the image
     * (assimp converts glTF's top-left origin on import; the procedural
     * models are made that way), and GL's first row is t = 0: upload the
     * image bottom row first. */
    sf_image_flip_rows(&pixels);
    static const GLenum formats[5] = {0, GL_RED, GL_RG, GL_RGB, GL_RGBA};
    GLuint texture = sf_gl_texture_2d(GL_RGBA16F, pixels.width, pixels.height,
                                      sf_gpu_mip_levels(pixels.width, pixels.height),
                                      GL_LINEAR, GL_REPEAT);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, pixels.width, pixels.height,
                        formats[pixels.channels], GL_FLOAT, pixels.pixels);
    glGenerateTextureMipmap(texture);
    if (pixels.channels == 1) { /* grey maps read the same in every channel */
        const GLint swizzle[4] = {GL_RED, GL_RED, GL_RED, GL_ONE};
        glTextureParameteriv(texture, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
    }
    sf_image_free(&pixels);
    return texture;
}

bool sf_texture_set_load_image(sf_texture_set *set, sf_channel channel,
                               const char *path, const sf_colour_config *colour,
                               sf_error *err)
{
    GLuint texture = sf_texture_load_image(
        path, colour, channel == SF_CHANNEL_ALBEDO ? SF_DECODE_COLOUR : SF_DECODE_DATA, err);
    if (!texture)
        return false;
    if (set->owns_textures && set->textures[channel])
        glDeleteTextures(1, &set->textures[channel]);
    set->textures[channel] = texture;
    return true;
}

void sf_texture_set_release(sf_texture_set *set)
{
    if (set->owns_textures)
        for (int i = 0; i < SF_CHANNEL_COUNT; i++)
            if (set->textures[i])
                glDeleteTextures(1, &set->textures[i]);
    sf_texture_set_defaults(set);
}
