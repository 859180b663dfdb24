/* The options `render` and `figures` share: scene, maps, skin and renderer
 * parameters, output. Parsed one flag at a time from the command line
 * (cli/render_options.c); the scene file and defaults come first. */
#ifndef SF_RENDER_OPTIONS_H
#define SF_RENDER_OPTIONS_H

#include "cli.h"
#include "sf_generator.h"
#include "sf_mesh_bake.h"
#include "sf_renderer.h"
#include "sf_scene.h"
#include "sf_session.h"
#include "sf_texture_set.h"

typedef struct render_options {
    sf_scene scene;
    sf_render_settings settings;
    const char *gl, *out, *display, *display_view;
    const char *maps[SF_CHANNEL_COUNT];
    float albedo[3];
    bool has_albedo;
    bool lights_from_flags;
    bool timings;
    sf_preset *preset;        /* --preset: generated maps and skin parameters */
    int texture_size;         /* --texture-size: 0 = the preset's resolution */
    bool own_presets;         /* the command generates presets of its own, at
                               * texture_size (figures --presets, preview's PRESET) */
    sf_mesh_bake_desc bake;   /* --bake-size, --ao-distance, --ao-rays,
                               * --thickness-max: the model's bakes (zero: the
                               * defaults; size 0: sf_model_bakes_size's rule) */
} render_options;

/* The session the options describe (pointing into o, which must outlive
 * it), headless by --gl. */
sf_session_desc sf_render_options_session(const render_options *o);

/* The embedded defaults. */
void sf_render_options_defaults(render_options *o);
/* Uses a loaded preset (owned from now on): its maps and skin parameters. */
void sf_render_options_take_preset(render_options *o, sf_preset *preset);
/* Without --preset, a map or --albedo among the arguments: the built-in
 * default skin (octopus on the built-in models, human on a model file),
 * generated at DEFAULT_SKIN_TEXTURE_SIZE unless --texture-size says. */
enum { DEFAULT_SKIN_TEXTURE_SIZE = 1024 };
bool sf_render_options_take_default_skin(render_options *o, int argc, char **argv,
                                         sf_error *err);
/* Frees what parsing loaded (the preset). */
void sf_render_options_free(render_options *o);

/* One flag at args->next (and its value); false with err when it is wrong
 * or unknown. */
bool sf_render_options_parse(sf_args *args, render_options *o, sf_error *err);

/* What only the whole command line shows, once every flag is read: a
 * camera without a frame (the scene's checks), a translucency past its
 * mode's bound, --texture-size with nothing generated (no preset, no
 * own_presets). Messages start with
 * the command's name. */
bool sf_render_options_check(const render_options *o, const char *command, sf_error *err);

/* Flags that say how a model is baked (include/skinforge/sf_mesh_bake.h), shared by
 * every command that bakes: the size (size_flag: bake's --size, the
 * others' --bake-size), --ao-distance MM, --ao-rays N, --thickness-max MM.
 * True when args->next is one of them; then *ok says whether its value was
 * good (err, naming the flag and the range, when not). */
bool sf_bake_flag(sf_args *args, const char *size_flag, sf_mesh_bake_desc *bake, bool *ok,
                  sf_error *err);
/* Their help text. */
extern const char sf_bake_flags_usage[];

/* Flags that say which model and how it is loaded, for the commands that
 * take a model without a scene (info, generate, bake): --model M,
 * --subdivide N, --no-fit, --unit-mm N, as render's. Like sf_bake_flag. */
bool sf_model_flag(sf_args *args, sf_mesh_load_desc *model, bool *ok, sf_error *err);

/* The flags of the commands that generate a preset (generate, export):
 * --size N, --seed S, --preset-parameter NAME=X, the model and bake flags.
 * sf_generate_flag is like sf_bake_flag; sf_generate_flags_check refuses
 * model and bake flags without --model (they would be ignored). */
typedef struct sf_generate_flags {
    int size, seed;               /* 0: the preset's */
    const char *parameters[SF_CLI_MAX_PRESET_PARAMETERS];
    int parameter_count;
    sf_mesh_load_desc model;      /* path NULL: no model */
    sf_mesh_bake_desc bake;
} sf_generate_flags;
bool sf_generate_flag(sf_args *args, sf_generate_flags *flags, bool *ok, sf_error *err);
bool sf_generate_flags_check(const char *command, const sf_generate_flags *flags,
                             sf_error *err);

/* The help text of these options. */
extern const char sf_render_options_usage[];

/* Parses a whole command line of these options. Returns 1 to go on, 0
 * after printing the help (intro, then the options) for --help, -1 with
 * err on a bad option. */
int sf_render_options_parse_all(int argc, char **argv, const char *command,
                                const char *usage_intro, render_options *o, sf_error *err);

#endif
