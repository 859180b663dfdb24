/* Exports for other engines (include/skinforge/sf_export.h, cli/command_export.c):
 *  - padding, on the creature's UVs and the shared head's: chart texels
 *    are the generated ones bit for bit; every background texel within
 *    the padding equals a chart texel at its nearest chart distance (jump
 *    flooding's ties: within a texel of it); one beyond keeps its value;
 *  - with the model's bakes, AO and thickness vary over the charts, in 0..1,
 *    padded as the rest;
 *  - packing: every file of every target, at a few hundred texels, equals
 *    its channels after the documented transform (sRGB base colour,
 *    DirectX green = 1 - G, smoothness = 1 - roughness, roughness from the
 *    specular map as r s^-1/4, metallic 0, AO and thickness 1 without a
 *    model, masks 1);
 *    The packed samples are within one step (1/255, 1/65535) of those
 *    values from the generated set;
 *  - files: colour PNGs 8-bit and tagged sRGB, data PNGs 16-bit and tagged
 *    linear (gAMA 1), each read back through OIIO as the very samples
 *    packed; layers.exr holds every channel as a named half layer equal
 *    to the maps' own files within half their step; the maps are
 *    generate's files, byte for byte on the charts;
 *  - the sidecars: Unreal's mean free path, HDRP's IOR, Godot's material and
 *    the textures it names; a preset without a scatter radius gets one
 *    from translucency, and says so;
 *  - Blender (where installed) runs the blender target's build_material.py
 *    into a material on its default cube, maps in their colour spaces;
 *  - images encoded together: one failing leaves nothing of its set;
 *  - sf_export_write: two targets' folders written whole; with a target
 *    whose writer fails, no new folder, no temporary and an existing
 *    folder's files as they were;
 *  - the command: a batch of seeds writes one folder per preset and seed
 *    and prints its progress; an unknown target, an unwritable folder and
 *    a model without UVs each give one line, a non-zero exit and nothing.
 * Sizes 256 (512 for the head): llvmpipe is slow. The head comes from
 * ../shared/assets; without it the rest runs and the test ends skipped. */
#include "sf_colour.h"
#include "sf_export.h"
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_mesh_bake.h"
#include "test_util.h"

#include <jansson.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { SIZE = 256, PADDING = 8, SAMPLES = 300 };

static sf_colour_config *colour;
static sf_generator *generator;
static sf_exporter *exporter;
static char output[16384];

/* A preset generated at `size` and prepared for export on `mesh`. */
static sf_export_context *prepare_without(const char *preset_name, int size, const sf_mesh *mesh,
                                          const sf_mesh_maps *bakes, unsigned drop_skin,
                                          sf_texture_set *set)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/presets/%s.json", SKINFORGE_SOURCE_DIR, preset_name);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    sf_texture_set_defaults(set);
    bool ok = preset && sf_generator_run(generator, preset, &(sf_generate_desc){.size = size},
                                         set, NULL, &err);
    set->skin_set &= ~drop_skin;   /* as a preset without those skin values */
    sf_export_context *context =
        ok ? sf_export_prepare(exporter,
                               &(sf_export_desc){.textures = set, .mesh = mesh, .bakes = bakes,
                                                 .name = preset_name, .preset = path,
                                                 .padding = PADDING, .exr_layers = true},
                               &err)
           : NULL;
    CHECK_MSG(context, "%s: %s", preset_name, err.message);
    sf_preset_free(preset);
    return context;
}

static sf_export_context *prepare(const char *preset_name, int size, const sf_mesh *mesh,
                                  const sf_mesh_maps *bakes, sf_texture_set *set)
{
    return prepare_without(preset_name, size, mesh, bakes, 0, set);
}

static sf_image read_texture(unsigned texture)
{
    sf_image image = {0};
    sf_error err = {0};
    CHECK_MSG(sf_texture_read_image(texture, &image, &err), "%s", err.message);
    return image;
}

static const float *texel(const sf_image *image, int x, int y)
{
    return (const float *)image->pixels + ((size_t)y * image->width + x) * image->channels;
}

/* The chart texels, and background texels within the padding (a window
 * search) and beyond it, of a context's chart mask. */
typedef struct texel_groups {
    int size;
    int *charts, *band, *beyond;
    int chart_count, band_count, beyond_count;
} texel_groups;

static bool group_texels(sf_export_context *context, const char *label, texel_groups *g)
{
    sf_error err = {0};
    const sf_image *mask = sf_export_chart_mask(context, &err);
    CHECK_MSG(mask, "%s", err.message);
    if (!mask)
        return false;
    const float *chart = mask->pixels;
    int size = g->size = mask->width;
    g->charts = malloc(sizeof(int) * (size_t)size * size);
    g->band = malloc(sizeof(int) * (size_t)size * size);
    g->beyond = malloc(sizeof(int) * (size_t)size * size);
    g->chart_count = g->band_count = g->beyond_count = 0;
    for (int i = 0; i < size * size; i++) {
        if (chart[i] > 0.5f) {
            g->charts[g->chart_count++] = i;
            continue;
        }
        int x = i % size, y = i / size;
        bool near = false;
        for (int dy = -PADDING; !near && dy <= PADDING; dy++)
            for (int dx = -PADDING; !near && dx <= PADDING; dx++) {
                int u = x + dx, v = y + dy;
                near = u >= 0 && v >= 0 && u < size && v < size &&
                       dx * dx + dy * dy <= PADDING * PADDING && chart[v * size + u] > 0.5f;
            }
        if (near)
            g->band[g->band_count++] = i;
        else
            g->beyond[g->beyond_count++] = i;
    }
    CHECK_MSG(g->chart_count > size * size / 10 && g->band_count > SAMPLES,
              "%s: %d chart texels, %d in the padding", label, g->chart_count, g->band_count);
    return true;
}

static void free_groups(texel_groups *g)
{
    free(g->charts);
    free(g->band);
    free(g->beyond);
}

/* Of SAMPLES padded texels of `to`, how many do not hold the value of a
 * chart texel of `from` at their nearest chart distance (within a texel of
 * it: jump flooding's ties). Float images of one layout. */
static int band_misses(const texel_groups *g, const sf_image *from, const sf_image *to)
{
    int misses = 0, size = g->size;
    size_t bytes = sizeof(float) * (size_t)to->channels;
    for (int s = 0; s < SAMPLES; s++) {
        int i = g->band[(long)s * g->band_count / SAMPLES], x = i % size, y = i / size;
        long nearest = -1;
        for (int k = 0; k < g->chart_count; k++) {
            long dx = g->charts[k] % size - x, dy = g->charts[k] / size - y, d = dx * dx + dy * dy;
            if (nearest < 0 || d < nearest)
                nearest = d;
        }
        double reach = sqrt((double)nearest) + 1.0;
        bool found = false;
        for (int k = 0; !found && k < g->chart_count; k++) {
            int u = g->charts[k] % size, v = g->charts[k] / size;
            double d = sqrt((double)(u - x) * (u - x) + (double)(v - y) * (v - y));
            found = d <= reach && memcmp(texel(to, x, y), texel(from, u, v), bytes) == 0;
        }
        misses += !found;
    }
    return misses;
}

/* The padding's promises for every channel of the set (see the top). */
static void check_padding(sf_export_context *context, const char *label)
{
    texel_groups g;
    if (!group_texels(context, label, &g))
        return;
    int size = g.size;
    const sf_texture_set *generated = sf_export_generated(context), *padded = sf_export_padded(context);
    int channels_checked = 0;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++) {
        if (!generated->textures[c])
            continue;
        channels_checked++;
        sf_image from = read_texture(generated->textures[c]), to = read_texture(padded->textures[c]);
        int changed_charts = 0, changed_beyond = 0;
        for (int k = 0; k < g.chart_count; k++)
            changed_charts += memcmp(texel(&from, g.charts[k] % size, g.charts[k] / size),
                                     texel(&to, g.charts[k] % size, g.charts[k] / size),
                                     sizeof(float) * 4) != 0;
        int wrong_band = band_misses(&g, &from, &to);
        for (int s = 0; s < SAMPLES && g.beyond_count; s++) {
            int i = g.beyond[(long)s * g.beyond_count / SAMPLES];
            changed_beyond += memcmp(texel(&from, i % size, i / size),
                                     texel(&to, i % size, i / size), sizeof(float) * 4) != 0;
        }
        CHECK_MSG(changed_charts == 0 && wrong_band == 0 && changed_beyond == 0,
                  "%s, %s: %d chart texels changed, %d of %d padded texels not their nearest "
                  "chart texel's value, %d beyond the padding changed",
                  label, sf_channel_name(c), changed_charts, wrong_band, SAMPLES, changed_beyond);
        sf_image_free(&from);
        sf_image_free(&to);
    }
    CHECK(channels_checked >= 3);
    free_groups(&g);
}

/* With the model's bakes: AO and thickness vary over the creature's charts
 * (its creases and thin tentacles), stay in 0..1, and are padded as the
 * set's channels are (the bakes read at each texel's padding source). */
static void check_baked(sf_export_context *context)
{
    CHECK(sf_export_material_of(context)->baked);
    texel_groups g;
    if (!group_texels(context, "baked", &g))
        return;
    static const sf_export_channel channels[2] = {SF_EXPORT_AO, SF_EXPORT_THICKNESS};
    for (int c = 0; c < 2; c++) {
        sf_export_file file = {.name = "baked.png", .channels = {channels[c]}};
        sf_image stored = {0}, values = {0};
        sf_error err = {0};
        CHECK_MSG(sf_export_pack(context, &file, 1, SF_EXPORT_NORMAL_OPENGL, &stored, &err) &&
                      sf_image_convert(&stored, SF_PIXEL_FLOAT, &values, &err),
                  "%s", err.message);
        float low = 1, high = 0;
        for (int k = 0; values.pixels && k < g.chart_count; k++) {
            float v = ((const float *)values.pixels)[g.charts[k]];
            low = v < low ? v : low;
            high = v > high ? v : high;
        }
        CHECK_MSG(low >= 0 && high <= 1 && high - low > 0.2f, "%s on the charts: %g to %g",
                  sf_export_channel_name(channels[c]), low, high);
        CHECK_MSG(values.pixels && band_misses(&g, &values, &values) == 0,
                  "%s: padded texels not their nearest chart texel's value",
                  sf_export_channel_name(channels[c]));
        sf_image_free(&values);
    }
    free_groups(&g);
}

/* What a file channel should hold at texel i, from the padded set read
 * back (rgba per channel; albedo already sRGB-encoded). */
typedef struct expected_set {
    sf_image channel[SF_CHANNEL_COUNT];   /* 4 floats; pixels NULL: constant */
    const sf_texture_set *set;
    const sf_export_material *material;
} expected_set;

static float set_value(const expected_set *e, sf_channel c, size_t i, int component)
{
    return e->channel[c].pixels ? ((const float *)e->channel[c].pixels)[i * 4 + component]
                                : e->set->constants[c][component];
}

static float expected(const expected_set *e, sf_export_channel channel, int component,
                      sf_export_normal normal, size_t i)
{
    float r = e->material->roughness, s = 0;
    switch (channel) {
    case SF_EXPORT_BASE_COLOR:
        return set_value(e, SF_CHANNEL_ALBEDO, i, component);
    case SF_EXPORT_NORMAL: {
        float n = set_value(e, SF_CHANNEL_NORMAL, i, component);
        return component == 1 && normal == SF_EXPORT_NORMAL_DIRECTX ? 1 - n : n;
    }
    case SF_EXPORT_HEIGHT:
        return set_value(e, SF_CHANNEL_HEIGHT, i, 0);
    case SF_EXPORT_REFLECTIVITY:
        return set_value(e, SF_CHANNEL_REFLECTIVITY, i, 0);
    case SF_EXPORT_SPECULAR:
        return set_value(e, SF_CHANNEL_SPECULAR, i, 0);
    case SF_EXPORT_ROUGHNESS:
    case SF_EXPORT_SMOOTHNESS:
        s = set_value(e, SF_CHANNEL_SPECULAR, i, 0);
        if (e->material->roughness_from_specular)
            r = fminf(fmaxf(r * powf(fmaxf(s, 1.0f / 256), -0.25f), 0), 1);
        return channel == SF_EXPORT_ROUGHNESS ? r : 1 - r;
    case SF_EXPORT_METALLIC:
        return 0;
    default: /* AO and thickness without a model, the masks */
        return 1;
    }
}

static void check_packing(sf_export_context *context)
{
    expected_set e = {.set = sf_export_padded(context), .material = sf_export_material_of(context)};
    CHECK_MSG(e.material->roughness_from_specular, "human has a specular map: roughness "
                                                   "should come from it");
    sf_error err = {0};
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (e.set->textures[c])
            e.channel[c] = read_texture(e.set->textures[c]);
    CHECK(e.channel[SF_CHANNEL_ALBEDO].pixels &&
          sf_colour_from_scene_linear(colour, NULL, &e.channel[SF_CHANNEL_ALBEDO], &err));
    /* The alpha of an sRGB-encoded image is left as it is. */
    int files = 0;
    for (int t = 0; t < sf_export_target_count(); t++) {
        const sf_export_target *target = sf_export_target_at(t);
        for (int f = 0; f < SF_EXPORT_MAX_FILES && target->files[f].name; f++) {
            const sf_export_file *file = &target->files[f];
            sf_image stored = {0}, packed = {0};
            CHECK_MSG(sf_export_pack(context, file, 1, target->normal, &stored, &err) &&
                          sf_image_convert(&stored, SF_PIXEL_FLOAT, &packed, &err),
                      "%s: %s", file->name, err.message);
            /* Within one step of the file's samples: the GPU's sRGB curve
             * and roughness against OCIO's and C's, then rounded. */
            double tolerance = (stored.type == SF_PIXEL_U8 ? 1.0 / 255 : 1.0 / 65535) + 1e-6;
            int wrong = 0;
            double worst = 0;
            for (int s = 0; packed.pixels && s < SAMPLES; s++) {
                size_t i = (size_t)s * (SIZE * SIZE - 1) / (SAMPLES - 1);
                int at = 0;
                for (int k = 0; k < SF_EXPORT_MAX_FILE_CHANNELS && file->channels[k]; k++) {
                    int width = file->channels[k] == SF_EXPORT_BASE_COLOR ||
                                        file->channels[k] == SF_EXPORT_NORMAL
                                    ? 3
                                    : 1;
                    for (int w = 0; w < width; w++, at++) {
                        double d = fabs(((const float *)packed.pixels)[i * packed.channels + at] -
                                        expected(&e, file->channels[k], w, target->normal, i));
                        worst = d > worst ? d : worst;
                        wrong += d > tolerance;
                    }
                }
            }
            CHECK_MSG(wrong == 0, "%s %s: %d values off their channels (worst %g)", target->name,
                      file->name, wrong, worst);
            files++;
            sf_image_free(&packed);
        }
    }
    CHECK(files >= 15);
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        sf_image_free(&e.channel[c]);
}

/* The colour space a PNG says: "sRGB" (an sRGB chunk), "linear" (gAMA
 * 1.0) or "" (neither). */
static const char *png_colour_space(const char *path)
{
    static char found[16];
    unsigned char bytes[4096];
    FILE *file = fopen(path, "rb");
    size_t length = file ? fread(bytes, 1, sizeof bytes, file) : 0;
    if (file)
        fclose(file);
    found[0] = '\0';
    for (size_t at = 8; at + 12 <= length;) {
        unsigned size = (unsigned)bytes[at] << 24 | bytes[at + 1] << 16 | bytes[at + 2] << 8 |
                        bytes[at + 3];
        const unsigned char *type = bytes + at + 4, *data = bytes + at + 8;
        if (memcmp(type, "sRGB", 4) == 0)
            return "sRGB";
        if (memcmp(type, "gAMA", 4) == 0 && at + 12 <= length &&
            ((unsigned)data[0] << 24 | data[1] << 16 | data[2] << 8 | data[3]) == 100000)
            snprintf(found, sizeof found, "linear");
        if (memcmp(type, "IDAT", 4) == 0)
            break;
        at += 12 + size;
    }
    return found;
}

static bool same_within(const sf_image *a, const sf_image *b, double tolerance, double *worst)
{
    *worst = 0;
    if (a->width != b->width || a->height != b->height || a->channels != b->channels)
        return false;
    sf_image fa = {0}, fb = {0};
    sf_error err = {0};
    bool ok = sf_image_convert(a, SF_PIXEL_FLOAT, &fa, &err) &&
              sf_image_convert(b, SF_PIXEL_FLOAT, &fb, &err);
    for (size_t i = 0; ok && i < (size_t)a->width * a->height * a->channels; i++) {
        double d = fabs(((float *)fa.pixels)[i] - ((float *)fb.pixels)[i]);
        *worst = d > *worst ? d : *worst;
    }
    sf_image_free(&fa);
    sf_image_free(&fb);
    return ok && *worst <= tolerance;
}

/* Every file of the targets written, read back, typed and tagged; the
 * maps' layers against the maps' files. */
static void check_files(sf_export_context *context, const char *dir)
{
    static const char *const names[] = {"unreal", "unity-hdrp", "godot", "maps", "blender"};
    sf_error err = {0};
    char folder[4096], path[4700];
    for (int t = 0; t < 5; t++) {
        const sf_export_target *target = sf_export_target_find(names[t]);
        snprintf(folder, sizeof folder, "%s/%s", dir, names[t]);
        sf_file_set *files = sf_file_set_begin(folder, &err);
        CHECK_MSG(files && sf_export_write_target(context, target, files, &err) &&
                      sf_file_set_commit(files, &err),
                  "%s: %s", names[t], err.message);
        /* All the target's files packed in one call, as the export does. */
        int count = 0;
        while (count < SF_EXPORT_MAX_FILES && target->files[count].name)
            count++;
        sf_image packed_files[SF_EXPORT_MAX_FILES] = {{0}};
        CHECK(count == 0 ||
              sf_export_pack(context, target->files, count, target->normal, packed_files, &err));
        for (int f = 0; f < count; f++) {
            const sf_export_file *file = &target->files[f];
            char name[512];
            sf_export_file_name(context, file, name, sizeof name);
            snprintf(path, sizeof path, "%s/%s", folder, name);
            sf_image packed = packed_files[f], read = {0};
            CHECK_MSG(sf_image_read(path, &read, &err), "%s", err.message);
            bool colour_file = file->colour == SF_EXPORT_SRGB;
            CHECK_MSG(read.type == (colour_file ? SF_PIXEL_U8 : SF_PIXEL_U16),
                      "%s: sample type %d", path, read.type);
            CHECK_MSG(strcmp(png_colour_space(path), colour_file ? "sRGB" : "linear") == 0,
                      "%s: tagged '%s'", path, png_colour_space(path));
            /* Through OIIO and back: the very samples packed. */
            CHECK_MSG(read.type == packed.type && sf_image_size_bytes(&read) == sf_image_size_bytes(&packed) &&
                          memcmp(read.pixels, packed.pixels, sf_image_size_bytes(&read)) == 0,
                      "%s: does not read back as packed", path);
            sf_image_free(&read);
        }
    }
    /* layers.exr: maps with --exr-layers. */
    snprintf(path, sizeof path, "%s/maps/layers.exr", dir);
    static const struct {
        const char *layer, *file;
    } layers[] = {{"base_color", "albedo.png"}, {"normal", "normal.png"}, {"height", "height.png"},
                  {"specular", "specular.png"}};
    for (int l = 0; l < 4; l++) {
        char file_path[4200];
        snprintf(file_path, sizeof file_path, "%s/maps/%s", dir, layers[l].file);
        sf_image layer = {0}, file = {0};
        CHECK_MSG(sf_image_read_layer(path, layers[l].layer, &layer, &err), "%s", err.message);
        CHECK_MSG(sf_image_read(file_path, &file, &err), "%s", err.message);
        if (l == 0)
            CHECK(sf_colour_from_scene_linear(colour, NULL, &layer, &err));
        double worst;
        /* The layers hold the set's half floats as they are; the files
         * round them to their steps. */
        CHECK_MSG(same_within(&layer, &file, (l == 0 ? 0.5 / 255 : 0.5 / 65535) + 1e-6, &worst),
                  "layer %s differs from %s by %g", layers[l].layer, layers[l].file, worst);
        sf_image_free(&layer);
        sf_image_free(&file);
    }
    sf_image roughness = {0};
    CHECK(sf_image_read_layer(path, "roughness", &roughness, &err) && roughness.channels == 1);
    sf_image_free(&roughness);

    /* maps is generate's own output, padded: on the charts, generate's
     * files byte for byte. */
    char generated[4200];
    snprintf(generated, sizeof generated, "%s/generated", dir);
    const sf_export_material *m = sf_export_material_of(context);
    CHECK_MSG(sf_texture_set_write(sf_export_generated(context), colour,
                                   &(sf_texture_set_write_desc){.folder = generated,
                                                                .preset = m->name,
                                                                .seed = m->seed},
                                   &err),
              "%s", err.message);
    const sf_image *mask = sf_export_chart_mask(context, &err);
    static const char *const maps[] = {"albedo.png", "height.png", "normal.png", "specular.png"};
    for (int i = 0; mask && i < 4; i++) {
        char a[4400], b[4400];
        snprintf(a, sizeof a, "%s/%s", generated, maps[i]);
        snprintf(b, sizeof b, "%s/maps/%s", dir, maps[i]);
        sf_image from = {0}, to = {0};
        CHECK(sf_image_read(a, &from, &err) && sf_image_read(b, &to, &err));
        size_t texel_bytes = sf_pixel_type_size(from.type) * (size_t)from.channels;
        int differ = 0;
        for (size_t t = 0; from.pixels && to.pixels && t < (size_t)from.width * from.height; t++)
            if (((const float *)mask->pixels)[t] > 0.5f)
                differ += memcmp((const char *)from.pixels + t * texel_bytes,
                                 (const char *)to.pixels + t * texel_bytes, texel_bytes) != 0;
        CHECK_MSG(from.pixels && to.pixels && differ == 0,
                  "maps/%s: %d chart texels differ from generate's", maps[i], differ);
        sf_image_free(&from);
        sf_image_free(&to);
    }
}

/* Images encoded together (sf_file_set_add_images): one that fails leaves
 * nothing of the set, temporaries included. */
static void check_parallel_failure(const char *dir)
{
    sf_image image = {0};
    sf_error err = {0};
    CHECK(sf_image_alloc(&image, 64, 64, 3, SF_PIXEL_U16, &err));
    char folder[4200];
    snprintf(folder, sizeof folder, "%s/failing", dir);
    sf_file_set *set = sf_file_set_begin(folder, &err);
    sf_file_set_image images[3] = {{"a.png", &image, {0}}, {"b.unknown", &image, {0}},
                                   {"c.exr", &image, {0}}};
    CHECK(set && !sf_file_set_add_images(set, images, 3, &err) && strstr(err.message, "b.unknown"));
    sf_file_set_discard(set);
    CHECK_MSG(!sf_test_file_exists(folder), "%s is left after a failed set", folder);
    CHECK_MSG(sf_test_count_temporaries(dir, false) == 0, "a temporary is left in %s", dir);
    sf_image_free(&image);
}

/* A target whose writer fails after its file is encoded. */
static bool fail_writing(sf_export_context *context, const sf_export_target *target,
                         sf_file_set *files, sf_error *err)
{
    (void)context, (void)target, (void)files;
    return sf_error_set(err, "the failing target's writer");
}

/* sf_export_write: two targets into their folders, whole; then with a
 * target that fails, nothing new (no folder, no temporary) and an existing
 * folder's files as they were. */
static void check_write(const sf_mesh *mesh, const char *dir)
{
    static const sf_export_target failing = {
        .name = "failing", .files = {{"%s_BaseColor.png", {SF_EXPORT_BASE_COLOR}, SF_EXPORT_SRGB}},
        .write = fail_writing};
    char preset_path[4096], folder[4200], path[4800];
    snprintf(preset_path, sizeof preset_path, "%s/presets/octopus.json", SKINFORGE_SOURCE_DIR);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(preset_path, &err);
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    CHECK_MSG(preset && sf_generator_run(generator, preset, &(sf_generate_desc){.size = 64}, &set,
                                         NULL, &err),
              "%s", err.message);
    sf_preset_free(preset);
    sf_export_desc desc = {.textures = &set, .mesh = mesh, .name = "octopus", .preset = preset_path};
    const sf_export_target *targets[3] = {sf_export_target_find("unreal"),
                                          sf_export_target_find("godot"), &failing};
    snprintf(folder, sizeof folder, "%s/write", dir);
    sf_export_stats stats = {0};
    CHECK_MSG(sf_export_write(exporter, &desc, targets, 2, folder, &stats, &err), "%s",
              err.message);
    CHECK_MSG(stats.pad_ms > 0 && stats.pack_ms > 0 && stats.encode_ms > 0,
              "stats: pad %g, pack %g, encode %g ms", stats.pad_ms, stats.pack_ms,
              stats.encode_ms);
    static const char *const written[] = {"unreal/T_octopus_BaseColor.png",
                                          "unreal/T_octopus_Normal.png",
                                          "unreal/T_octopus_ORM.png",
                                          "unreal/octopus_SubsurfaceProfile.json",
                                          "godot/octopus_albedo.png", "godot/octopus_orm.png",
                                          "godot/octopus_thickness.png", "godot/octopus.tres"};
    for (int i = 0; i < 8; i++) {
        snprintf(path, sizeof path, "%s/%s", folder, written[i]);
        CHECK_MSG(sf_test_file_exists(path), "%s is missing", path);
    }
    /* Again with the failing target: the old files stay as they were. */
    snprintf(path, sizeof path, "%s/unreal/T_octopus_ORM.png", folder);
    CHECK(sf_test_write_file(path, "the old file"));
    CHECK(!sf_export_write(exporter, &desc, targets, 3, folder, NULL, &err) &&
          strstr(err.message, "the failing target's writer"));
    char old[64] = "";
    FILE *file = fopen(path, "rb");
    size_t length = file ? fread(old, 1, sizeof old - 1, file) : 0;
    old[length] = '\0';
    if (file)
        fclose(file);
    CHECK_MSG(strcmp(old, "the old file") == 0, "%s was replaced by a failed export", path);
    snprintf(path, sizeof path, "%s/failing", folder);
    CHECK_MSG(!sf_test_file_exists(path), "%s is left after a failed export", path);
    CHECK_MSG(sf_test_count_temporaries(folder, true) == 0, "a temporary is left in %s", folder);
}

/* Blender runs build_material.py (where Blender is installed): the
 * material on the default cube, its maps in their colour spaces, the
 * subsurface on. */
static void check_blender(const char *dir)
{
    if (system("command -v blender > /dev/null 2>&1") != 0) {
        printf("note: no blender: build_material.py not run\n");
        return;
    }
    char check[4200], command[12000];
    snprintf(check, sizeof check, "%s/check_material.py", dir);
    CHECK(sf_test_write_file(
        check, "import bpy, sys\n"
               "m = bpy.data.materials['human']\n"
               "b = m.node_tree.nodes['Principled BSDF']\n"
               "spaces = {i.name: i.colorspace_settings.name for i in bpy.data.images}\n"
               "ok = (bpy.data.objects['Cube'].data.materials[0] == m and\n"
               "      b.inputs['Base Color'].is_linked and b.inputs['Normal'].is_linked and\n"
               "      b.inputs['Roughness'].is_linked and b.inputs['Metallic'].default_value == 0 and\n"
               "      spaces['human_base_color.png'] == 'sRGB' and\n"
               "      spaces['human_normal.png'] == 'Non-Color' and\n"
               "      spaces['human_roughness.png'] == 'Non-Color' and\n"
               "      max(b.inputs['Subsurface Radius'].default_value) > 0)\n"
               "print('material check', 'ok' if ok else 'failed', spaces)\n"
               "sys.exit(0 if ok else 1)\n"));
    snprintf(command, sizeof command,
             "blender -b --factory-startup --python-exit-code 3 --python '%s/blender/build_material.py' "
             "--python '%s' > '%s/blender.log' 2>&1",
             dir, check, dir);
    int status = system(command);
    CHECK_MSG(status == 0, "Blender exited %d on build_material.py (see %s/blender.log)", status,
              dir);
}

/* The sidecars carry the subsurface values: Unreal's mean free path in cm
 * (skin: well under a centimetre), HDRP's IOR the preset's, Godot's
 * material with scattering on and every texture it names beside it; and a
 * preset without a scatter radius gets one from translucency, said so. */
static void check_sidecars(sf_export_context *context, const char *dir, const sf_mesh *mesh)
{
    const sf_export_material *m = sf_export_material_of(context);
    char path[4200];
    json_error_t error;
    snprintf(path, sizeof path, "%s/unreal/human_SubsurfaceProfile.json", dir);
    json_t *unreal = json_load_file(path, 0, &error);
    double distance = json_number_value(
        json_object_get(json_object_get(unreal, "subsurface_profile"), "mean_free_path_distance_cm"));
    CHECK_MSG(unreal && distance > 0.005 && distance < 1, "Unreal's mean free path: %g cm", distance);
    CHECK(unreal && strstr(json_string_value(json_object_get(
                               json_object_get(unreal, "subsurface_profile"), "scatter_source")),
                           "the preset's"));
    json_decref(unreal);
    snprintf(path, sizeof path, "%s/unity-hdrp/human_DiffusionProfile.json", dir);
    json_t *hdrp = json_load_file(path, 0, &error);
    json_t *profile = json_object_get(hdrp, "diffusion_profile");
    CHECK_MSG(hdrp && fabs(json_number_value(json_object_get(profile, "index_of_refraction")) - m->ior) < 1e-6 &&
                  json_number_value(json_object_get(profile, "multiplier_mm")) > 0,
              "%s: %s", path, hdrp ? "IOR or multiplier" : error.text);
    json_decref(hdrp);
    snprintf(path, sizeof path, "%s/godot/human.tres", dir);
    FILE *file = fopen(path, "r");
    char text[8192] = "";
    size_t length = file ? fread(text, 1, sizeof text - 1, file) : 0;
    text[length] = '\0';
    if (file)
        fclose(file);
    CHECK_MSG(strstr(text, "[gd_resource type=\"ORMMaterial3D\"") == text &&
                  strstr(text, "subsurf_scatter_enabled = true") &&
                  strstr(text, "subsurf_scatter_transmittance_enabled = true"),
              "%s:\n%s", path, text);
    int named = 0;
    for (const char *at = text; (at = strstr(at, "path=\"")); named++) {
        char name[256] = "", texture[4600];
        sscanf(at + 6, "%255[^\"]", name);
        snprintf(texture, sizeof texture, "%s/godot/%s", dir, name);
        CHECK_MSG(sf_test_file_exists(texture), "%s names %s, which is not there", path, name);
        at += 6;
    }
    CHECK(named == 4);

    sf_texture_set set;
    sf_export_context *derived =
        prepare_without("human", 64, mesh, NULL, 1u << SF_SKIN_SCATTER_RADIUS, &set);
    const sf_export_material *d = derived ? sf_export_material_of(derived) : NULL;
    CHECK_MSG(d && d->scatter_derived && fabsf(d->scatter_radius_mm[0] - d->translucency) < 1e-6f &&
                  d->mean_free_path_mm[0] > 0,
              "a preset without a scatter radius: derived %d, radius %g mm, translucency %g",
              d ? d->scatter_derived : -1, d ? d->scatter_radius_mm[0] : 0, d ? d->translucency : 0);
    sf_export_context_free(derived);
}

static int lines(const char *text)
{
    int count = 0;
    for (; *text; text++)
        count += *text == '\n';
    return count;
}

static void check_command(const char *dir)
{
    char arguments[16384], out[4096], path[4200];
    /* A batch: one folder per preset and seed, progress per set. */
    snprintf(out, sizeof out, "%s/batch", dir);
    snprintf(arguments, sizeof arguments,
             "export '%s/presets/octopus.json' --target unity-urp --target godot --size 64 "
             "--seeds 3-4 --out '%s'",
             SKINFORGE_SOURCE_DIR, out);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0 && strstr(output, "[1/2] octopus seed 3") &&
                  strstr(output, "[2/2] octopus seed 4") && strstr(output, "0 left"),
              "batch exited %d:\n%s", status, output);
    snprintf(path, sizeof path, "%s/octopus/seed-4/godot/octopus.tres", out);
    CHECK_MSG(sf_test_file_exists(path), "%s is missing", path);
    snprintf(path, sizeof path, "%s/octopus/seed-3/unity-urp/octopus_MetallicSmoothness.png", out);
    CHECK_MSG(sf_test_file_exists(path), "%s is missing", path);

    /* Bad input: one line, a non-zero exit, nothing written. */
    char blocker[4200], no_uvs[4200];
    snprintf(blocker, sizeof blocker, "%s/a-file", dir);
    CHECK(sf_test_write_file(blocker, "not a folder"));
    snprintf(no_uvs, sizeof no_uvs, "%s/no-uvs.obj", dir);
    CHECK(sf_test_write_file(no_uvs, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    struct {
        const char *flags, *out, *message;
    } bad[] = {
        {"--target unity", "%s/unknown", "unknown target 'unity'"},
        {"--target unreal", "%s/a-file/out", "a-file"},
        {"--target unreal --model '%s'", "%s/no-uvs", "no-uvs.obj"},
    };
    for (int b = 0; b < 3; b++) {
        char flags[4600];
        snprintf(flags, sizeof flags, bad[b].flags, no_uvs);
        snprintf(out, sizeof out, bad[b].out, dir);
        snprintf(arguments, sizeof arguments,
                 "export '%s/presets/octopus.json' %s --size 64 --out '%s'", SKINFORGE_SOURCE_DIR,
                 flags, out);
        status = sf_test_run_cli(arguments, output, sizeof output);
        CHECK_MSG(status != 0 && lines(output) == 1 && strstr(output, "error") &&
                      strstr(output, bad[b].message) && !sf_test_file_exists(out),
                  "'%s' exited %d (expected non-zero, one line naming '%s', nothing at %s):\n%s",
                  arguments, status, bad[b].message, out, output);
    }
}

int main(void)
{
    const char *dir = sf_test_tmpdir("export");
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(&(sf_gl_context_desc){0}, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    colour = sf_colour_config_load(&err);
    generator = colour ? sf_generator_create(colour, &err) : NULL;
    exporter = generator ? sf_exporter_create(colour, &err) : NULL;
    CHECK_MSG(exporter, "%s", err.message);
    sf_mesh creature = {0};
    CHECK(sf_mesh_open(&(sf_mesh_load_desc){.path = "creature"}, &creature, &err));

    sf_texture_set set;
    sf_export_context *octopus = prepare("octopus", SIZE, &creature, NULL, &set);
    if (octopus)
        check_padding(octopus, "creature");
    sf_export_context_free(octopus);

    sf_export_context *human = prepare("human", SIZE, &creature, NULL, &set);
    if (human) {
        check_packing(human);
        check_files(human, dir);
        check_blender(dir);
        check_sidecars(human, dir, &creature);
    }
    sf_export_context_free(human);
    /* A small, quick bake: its values, not its quality, are checked. */
    sf_mesh_baker *baker = sf_mesh_baker_create(&err);
    sf_mesh_maps bakes = {0};
    CHECK_MSG(baker && sf_mesh_bake(baker, &creature,
                                    &(sf_mesh_bake_desc){.size = 64, .ao_rays = 16}, &bakes,
                                    NULL, &err),
              "%s", err.message);
    sf_export_context *baked = bakes.size ? prepare("octopus", SIZE, &creature, &bakes, &set) : NULL;
    if (baked)
        check_baked(baked);
    sf_export_context_free(baked);
    if (bakes.size)
        sf_mesh_maps_release(&bakes);
    sf_mesh_baker_destroy(baker);

    check_command(dir);
    check_parallel_failure(dir);
    check_write(&creature, dir);

    char head_path[4096];
    snprintf(head_path, sizeof head_path, "%s/head/LeePerrySmith.glb", SKINFORGE_SHARED_ASSETS);
    bool head = access(head_path, R_OK) == 0;
    sf_mesh mesh = {0};
    if (head) {
        CHECK_MSG(sf_mesh_open(&(sf_mesh_load_desc){.path = head_path}, &mesh, &err), "%s",
                  err.message);
        sf_export_context *on_head = prepare("octopus", 2 * SIZE, &mesh, NULL, &set);
        if (on_head)
            check_padding(on_head, "head");
        sf_export_context_free(on_head);
    }
    sf_mesh_free(&mesh);
    sf_mesh_free(&creature);
    sf_exporter_destroy(exporter);
    sf_generator_destroy(generator);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    if (!head && sf_test_failures == 0)
        sf_test_skip("shared asset %s is absent: the head's padding was not checked", head_path);
    return sf_test_finish("test_export");
}
