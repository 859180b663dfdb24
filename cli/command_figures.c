/* skinforge figures: the thesis's comparison figures as labelled PNG
 * contact sheets, one parameter or effect varied across four tiles. */
#include "render_options.h"
#include "sf_file.h"
#include "sf_generator.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

static const char usage_intro[] =
    "usage: skinforge figures --out DIR [options]\n"
    "\n"
    "Writes the thesis's comparison sheets for one model (default: the\n"
    "creature) as DIR/MODEL-SHEET.png, four labelled tiles each:\n"
    "  bumpiness      0 / 0.75 / 1 / 3 (Fig. 9, 28; needs a height map)\n"
    "  reflectivity   0.07 / 0.18 / 0.35 / 0.70 (Fig. 29)\n"
    "  translucency   0 / 5 / 13 / 25 texels (Fig. 30)\n"
    "  sss-steps      lighting, blurred, with SSAO, with specular (Fig. 31)\n"
    "  effects        SSS, + reflections, + SSAO, both (Fig. 32)\n"
    "  ssao           high, medium, low, combined (Fig. 22)\n"
    "  modes          the thesis's model and skin mode, final and diffuse\n"
    "The thesis's sheets are drawn in thesis mode (--shading thesis), the\n"
    "modes sheet in both.\n"
    "With --presets A.json,B.json,...: instead, one sheet of up to 8 skins,\n"
    "DIR/MODEL-presets.png, each preset generated on the GPU (at\n"
    "--texture-size, if given) and rendered with its own skin parameters.\n"
    "Tiles are 480x360 unless --size says otherwise (at most 4096x4096).\n"
    "Every render option applies to every tile:\n\n";

/* No parameter varies (the effects and view do). */
#define NONE SIZE_MAX

/* Effects a tile switches off, and the mode it is drawn in (thesis unless
 * SKIN_MODE). */
enum { NO_DIFFUSION = 1, NO_SSAO = 2, NO_SPECULAR = 4, NO_REFLECTIONS = 8, SKIN_MODE = 16 };

typedef struct figure_tile {
    const char *label;
    sf_render_view view;
    size_t parameter;   /* offset of a float in sf_render_settings, or NONE */
    float value;
    unsigned flags;
} figure_tile;

typedef struct figure_sheet {
    const char *name, *title;
    bool needs_height_map;
    figure_tile tiles[4];
} figure_sheet;

#define SKIN(member) offsetof(sf_render_settings, skin.member)
static const figure_sheet sheets[] = {
    {"bumpiness", "Bumpiness (thesis Fig. 9, 28)", true,
     {{"bumpiness 0", SF_VIEW_FINAL, SKIN(bumpiness), 0, 0},
      {"bumpiness 0.75", SF_VIEW_FINAL, SKIN(bumpiness), 0.75f, 0},
      {"bumpiness 1", SF_VIEW_FINAL, SKIN(bumpiness), 1, 0},
      {"bumpiness 3", SF_VIEW_FINAL, SKIN(bumpiness), 3, 0}}},
    {"reflectivity", "Reflectivity (thesis Fig. 29)", false,
     {{"reflectivity 0.07", SF_VIEW_FINAL, SKIN(reflectivity), 0.07f, 0},
      {"reflectivity 0.18", SF_VIEW_FINAL, SKIN(reflectivity), 0.18f, 0},
      {"reflectivity 0.35", SF_VIEW_FINAL, SKIN(reflectivity), 0.35f, 0},
      {"reflectivity 0.70", SF_VIEW_FINAL, SKIN(reflectivity), 0.70f, 0}}},
    {"translucency", "Translucency: lightmap blur (thesis Fig. 30)", false,
     {{"0x0 texels", SF_VIEW_FINAL, SKIN(translucency), 0, 0},
      {"5x5 texels", SF_VIEW_FINAL, SKIN(translucency), 5, 0},
      {"13x13 texels", SF_VIEW_FINAL, SKIN(translucency), 13, 0},
      {"25x25 texels", SF_VIEW_FINAL, SKIN(translucency), 25, 0}}},
    {"sss-steps", "Sub-surface scattering, step by step (thesis Fig. 31)", false,
     {{"ambient + diffuse", SF_VIEW_SSS, NONE, 0, NO_DIFFUSION | NO_SSAO | NO_SPECULAR},
      {"blurred", SF_VIEW_SSS, NONE, 0, NO_SSAO | NO_SPECULAR},
      {"+ SSAO", SF_VIEW_SSS, NONE, 0, NO_SPECULAR},
      {"+ specular", SF_VIEW_SSS, NONE, 0, 0}}},
    {"effects", "Composition of the effects (thesis Fig. 32)", false,
     {{"SSS", SF_VIEW_FINAL, NONE, 0, NO_SSAO | NO_REFLECTIONS},
      {"SSS + reflections", SF_VIEW_FINAL, NONE, 0, NO_SSAO},
      {"SSS + SSAO", SF_VIEW_FINAL, NONE, 0, NO_REFLECTIONS},
      {"SSS + SSAO + reflections", SF_VIEW_FINAL, NONE, 0, 0}}},
    {"ssao", "Screen-space ambient occlusion (thesis Fig. 22)", false,
     {{"high: 12 px", SF_VIEW_SSAO_HIGH, NONE, 0, 0},
      {"medium: 60 px", SF_VIEW_SSAO_MEDIUM, NONE, 0, 0},
      {"low: 170 px", SF_VIEW_SSAO_LOW, NONE, 0, 0},
      {"combined (Equation 2)", SF_VIEW_SSAO, NONE, 0, 0}}},
    {"modes", "The thesis's model and skin mode (--shading thesis, skin)", false,
     {{"thesis: Equation 4", SF_VIEW_FINAL, NONE, 0, 0},
      {"skin", SF_VIEW_FINAL, NONE, 0, SKIN_MODE},
      {"thesis: SSS", SF_VIEW_SSS, NONE, 0, 0},
      {"skin: diffused light x albedo", SF_VIEW_SSS, NONE, 0, SKIN_MODE}}},
};

enum { GAP = 8, TITLE_HEIGHT = 44, LABEL_HEIGHT = 36 };

static sf_render_settings tile_settings(const sf_render_settings *base, const figure_tile *tile)
{
    sf_render_settings settings = *base;
    sf_render_settings_set_shading(&settings, tile->flags & SKIN_MODE ? SF_SHADING_SKIN
                                                                      : SF_SHADING_THESIS);
    settings.view = tile->view;
    if (tile->parameter != NONE)
        *(float *)((char *)&settings + tile->parameter) = tile->value;
    if (tile->flags & NO_DIFFUSION)
        settings.effects.diffusion = false;
    if (tile->flags & NO_SSAO)
        settings.effects.ssao = false;
    if (tile->flags & NO_SPECULAR)
        settings.effects.specular = false;
    if (tile->flags & NO_REFLECTIONS)
        settings.effects.reflections = false;
    return settings;
}

/* Copies an RGBA8 tile into the RGB sheet at (x, y). */
static void place_tile(sf_image *sheet, const sf_image *tile, int x, int y)
{
    const unsigned char *from = tile->pixels;
    unsigned char *to = sheet->pixels;
    for (int row = 0; row < tile->height; row++)
        for (int column = 0; column < tile->width; column++)
            memcpy(to + 3 * ((size_t)(y + row) * sheet->width + x + column),
                   from + 4 * ((size_t)row * tile->width + column), 3);
}

static bool write_sheet(sf_session *session, const render_options *o,
                        const figure_sheet *sheet, const char *path, sf_error *err)
{
    int width = o->scene.width, height = o->scene.height;
    sf_image image = {0};
    if (!sf_image_alloc(&image, 4 * width + 5 * GAP, TITLE_HEIGHT + height + LABEL_HEIGHT,
                        3, SF_PIXEL_U8, err))
        return false;
    memset(image.pixels, 24, sf_image_size_bytes(&image)); /* dark grey */
    const float white[3] = {0.92f, 0.92f, 0.92f}, grey[3] = {0.7f, 0.7f, 0.7f};
    bool ok = sf_image_draw_text(&image, GAP, 30, sheet->title, 22, white, err);
    for (int i = 0; ok && i < 4; i++) {
        sf_render_settings settings = tile_settings(&o->settings, &sheet->tiles[i]);
        sf_image tile = {0};
        int x = GAP + i * (width + GAP);
        ok = sf_renderer_draw(session->renderer, &o->scene, &settings, err) &&
             sf_renderer_read_display(session->renderer, &tile, err);
        if (ok && (tile.width != width || tile.height != height))
            ok = sf_error_set(err, "figures: the %s view is %dx%d, not frame sized",
                              sf_render_view_name(settings.view), tile.width, tile.height);
        if (ok)
            place_tile(&image, &tile, x, TITLE_HEIGHT);
        sf_image_free(&tile);
        ok = ok && sf_image_draw_text(&image, x + 4, TITLE_HEIGHT + height + 25,
                                      sheet->tiles[i].label, 18, grey, err);
    }
    ok = ok && sf_file_make_parent_folders(path, err) && sf_image_write(path, &image, NULL, err);
    sf_image_free(&image);
    return ok;
}

/* --presets A.json,B.json: up to 8 presets, each loaded now, so that an
 * empty list, an empty entry or a file that does not load is refused
 * before any rendering, naming the entry. */
enum { MAX_PRESETS = 8 };
typedef struct preset_list {
    sf_preset *presets[MAX_PRESETS];
    int count;
} preset_list;

static void free_presets(preset_list *list)
{
    for (int i = 0; i < list->count; i++)
        sf_preset_free(list->presets[i]);
    list->count = 0;
}

static bool load_presets(const char *text, preset_list *list, sf_error *err)
{
    int entries = 1;
    for (const char *c = text; *c; c++)
        entries += *c == ',';
    if (entries > MAX_PRESETS)
        return sf_error_set(err, "figures: --presets: at most %d presets, got %d", MAX_PRESETS,
                            entries);
    const char *cursor = text;
    for (int i = 0; i < entries; i++) {
        size_t length = strcspn(cursor, ",");
        char name[4096];
        if (length == 0 || length >= sizeof name) {
            free_presets(list);
            return sf_error_set(err, "figures: --presets '%s': entry %d of %d is %s", text, i + 1,
                                entries, length ? "too long" : "empty");
        }
        snprintf(name, sizeof name, "%.*s", (int)length, cursor);
        list->presets[i] = sf_preset_load(name, err);
        if (!list->presets[i]) {
            free_presets(list);
            return sf_error_prefix(err, "figures: --presets entry %d of %d", i + 1, entries);
        }
        list->count = i + 1;
        cursor += length + 1;
    }
    return true;
}

/* The presets sheet: the presets in up to two rows of four, each
 * generated, applied and rendered in turn with the same model, camera and
 * lights. */
static bool write_presets_sheet(sf_session *session, const render_options *o,
                                const preset_list *list, const char *path, sf_error *err)
{
    int count = list->count;
    int columns = count < 4 ? count : 4, rows = (count + 3) / 4;
    int width = o->scene.width, height = o->scene.height;
    sf_image image = {0};
    if (!sf_image_alloc(&image, columns * (width + GAP) + GAP,
                        TITLE_HEIGHT + rows * (height + LABEL_HEIGHT), 3, SF_PIXEL_U8, err))
        return false;
    memset(image.pixels, 24, sf_image_size_bytes(&image));
    const float white[3] = {0.92f, 0.92f, 0.92f}, grey[3] = {0.7f, 0.7f, 0.7f};
    bool ok = sf_image_draw_text(&image, GAP, 30, "Skin presets, generated on the GPU", 22,
                                 white, err);
    sf_generator *generator = ok ? sf_generator_create(session->colour, err) : NULL;
    ok = ok && generator;
    for (int i = 0; ok && i < count; i++) {
        const sf_preset *preset = list->presets[i];
        sf_texture_set set;
        sf_render_settings settings = o->settings;
        sf_image tile = {0};
        sf_generate_desc desc;
        sf_session_desc session_desc = sf_render_options_session(o);
        ok = sf_session_generate_desc(session, &session_desc, preset, o->texture_size, &desc,
                                      err) &&
             sf_generator_run(generator, preset, &desc, &set, NULL, err);
        if (ok) {
            sf_render_settings_apply_texture_set(&settings, &set);
            sf_renderer_set_texture_set(session->renderer, &set);
            ok = sf_renderer_draw(session->renderer, &o->scene, &settings, err) &&
                 sf_renderer_read_display(session->renderer, &tile, err);
        }
        int x = GAP + (i % 4) * (width + GAP), y = TITLE_HEIGHT + (i / 4) * (height + LABEL_HEIGHT);
        if (ok)
            place_tile(&image, &tile, x, y);
        ok = ok && sf_image_draw_text(&image, x + 4, y + height + 25, sf_preset_name(preset), 18,
                                      grey, err);
        sf_image_free(&tile);
    }
    sf_renderer_set_texture_set(session->renderer, &session->set);
    sf_generator_destroy(generator);
    ok = ok && sf_file_make_parent_folders(path, err) && sf_image_write(path, &image, NULL, err);
    sf_image_free(&image);
    return ok;
}

/* "../heads/head.glb" -> "head" */
static void model_stem(const char *model, char *out, size_t size)
{
    const char *slash = strrchr(model, '/');
    const char *name = slash ? slash + 1 : model;
    const char *dot = strrchr(name, '.');
    int length = dot && dot != name ? (int)(dot - name) : (int)strlen(name);
    snprintf(out, size, "%.*s", length, name);
}

/* A sheet is four tiles wide: tiles up to 4096 keep it within 16.4k
 * pixels (200 MB of RGB). */
enum { MAX_TILE_SIZE = 4096 };

int sf_command_figures(int argc, char **argv)
{
    render_options options;
    sf_render_options_defaults(&options);
    options.scene.width = 480;
    options.scene.height = 360;
    sf_error err = {0};
    /* --presets is this command's own option: take it out before the
     * shared ones. */
    const char *presets = NULL;
    for (int i = 0; i < argc; i++)
        if (strcmp(argv[i], "--presets") == 0) {
            if (i + 1 == argc) {
                sf_error_set(&err, "figures --presets: missing value (see skinforge figures "
                             "--help)");
                return sf_cli_fail(&err);
            }
            presets = argv[i + 1];
            for (int k = i; k + 2 < argc; k++)
                argv[k] = argv[k + 2];
            argc -= 2;
            options.own_presets = true;
            break;
        }
    int parsed = sf_render_options_parse_all(argc, argv, "figures", usage_intro, &options, &err);
    preset_list list = {.count = 0};
    bool ok = parsed > 0;
    if (ok && !options.out)
        ok = sf_error_set(&err, "figures: --out DIR is required (see skinforge figures --help)");
    if (ok && (options.scene.width > MAX_TILE_SIZE || options.scene.height > MAX_TILE_SIZE))
        ok = sf_error_set(&err, "figures: --size: tiles of at most %dx%d, got %dx%d",
                          MAX_TILE_SIZE, MAX_TILE_SIZE, options.scene.width,
                          options.scene.height);
    ok = ok && (!presets || load_presets(presets, &list, &err));
    sf_session session;
    sf_session_desc session_desc = sf_render_options_session(&options);
    if (!ok || !sf_session_open(&session, &session_desc, &err)) {
        sf_render_options_free(&options);
        free_presets(&list);
        return parsed == 0 ? 0 : sf_cli_fail(&err);
    }
    char stem[256];
    model_stem(options.scene.model, stem, sizeof stem);
    for (size_t i = 0; ok && !presets && i < sizeof sheets / sizeof sheets[0]; i++) {
        if (sheets[i].needs_height_map && !session.set.textures[SF_CHANNEL_HEIGHT]) {
            printf("SKIP: %s sheet: no height map (give --height-map FILE)\n", sheets[i].name);
            continue;
        }
        char path[4096];
        snprintf(path, sizeof path, "%s/%s-%s.png", options.out, stem, sheets[i].name);
        ok = write_sheet(&session, &options, &sheets[i], path, &err);
        if (ok)
            printf("wrote %s\n", path);
    }
    if (ok && presets) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s-presets.png", options.out, stem);
        ok = write_presets_sheet(&session, &options, &list, path, &err);
        if (ok)
            printf("wrote %s\n", path);
    }
    sf_session_close(&session);
    sf_render_options_free(&options);
    free_presets(&list);
    return ok ? 0 : sf_cli_fail(&err);
}
