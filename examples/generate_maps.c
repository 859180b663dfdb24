/* generate_maps: a skin preset to texture maps on the GPU, headless.
 *
 *   generate_maps OUT.png [PRESET.json] [--size N]
 *
 * Makes skinforge's own headless GL context, runs the generator on a preset
 * (a file, or the built-in "human") into GL textures, reads the albedo map
 * back into memory and writes it as an 8-bit sRGB PNG with the example's
 * own code (png_write.c, on libpng): the library hands over pixels, the
 * application decides what becomes of them. */
#include <skinforge.h>

#include "png_write.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The generator's maps are scene-linear floats; 8-bit files hold values
 * encoded by the sRGB curve (IEC 61966-2-1), which this undoes. */
static unsigned char linear_to_srgb8(float linear)
{
    float v = linear <= 0.0031308f ? 12.92f * linear : 1.055f * powf(linear, 1 / 2.4f) - 0.055f;
    return (unsigned char)lrintf(fminf(fmaxf(v, 0), 1) * 255);
}

/* sf_texture_read_image gives RGBA floats, rows top down: RGB kept, encoded. */
static bool write_albedo(const char *path, const sf_image *albedo)
{
    size_t count = (size_t)albedo->width * albedo->height;
    unsigned char *rgb = malloc(count * 3);
    const float *rgba = albedo->pixels;
    for (size_t i = 0; rgb && i < count * 3; i++)
        rgb[i] = linear_to_srgb8(rgba[i / 3 * 4 + i % 3]);
    bool ok = rgb && png_write(path, albedo->width, albedo->height, 3, rgb, false);
    free(rgb);
    return ok;
}

int main(int argc, char **argv)
{
    const char *out = NULL, *preset_path = NULL;
    int size = 256; /* the preset's own resolution (2048) takes a while on a CPU */
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--size") == 0 && i + 1 < argc)
            size = atoi(argv[++i]);
        else if (!out)
            out = argv[i];
        else
            preset_path = argv[i];
    }
    if (!out || size < 1) {
        fprintf(stderr, "usage: generate_maps OUT.png [PRESET.json] [--size N]\n");
        return 2;
    }

    /* Every call that can fail fills err and returns false or NULL, so a
     * chain of && stops at the first failure with its message in err. A
     * zero desc makes the default headless context ($SKINFORGE_GL, else EGL,
     * else OSMesa), current on this thread. */
    sf_error err = {0};
    sf_colour_config *colour = NULL;
    sf_preset *preset = NULL;
    sf_generator *generator = NULL;
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats stats;
    sf_image albedo = {0};
    sf_gl_context *context = sf_gl_context_create(&(sf_gl_context_desc){0}, &err);
    bool ok = context && (colour = sf_colour_config_load(&err)) &&
              (preset = preset_path ? sf_preset_load(preset_path, &err)
                                    : sf_preset_load_builtin("human", &err)) &&
              (generator = sf_generator_create(colour, &err)) &&
              /* The set's textures are the generator's: valid until its next run. */
              sf_generator_run(generator, preset, &(sf_generate_desc){.size = size}, &set,
                               &stats, &err) &&
              (set.textures[SF_CHANNEL_ALBEDO] ||
               sf_error_set(&err, "%s makes no albedo map", sf_preset_name(preset))) &&
              sf_texture_read_image(set.textures[SF_CHANNEL_ALBEDO], &albedo, &err);
    if (ok && stats.note[0])
        fprintf(stderr, "note: %s\n", stats.note); /* e.g. mesh_* nodes without a model */
    if (ok && (ok = write_albedo(out, &albedo)))
        printf("wrote %s: the albedo of %s, %dx%d, %d nodes\n", out, sf_preset_name(preset),
               albedo.width, albedo.height, stats.nodes);
    else if (!ok && err.message[0])
        fprintf(stderr, "generate_maps: %s\n", err.message);

    sf_image_free(&albedo);
    sf_generator_destroy(generator);
    sf_preset_free(preset);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return ok ? 0 : 1;
}
