/* sf_session: everything a frame of skinforge needs, open at once: the
 * colour config, the mesh, the environment, a GL context (skinforge's own
 * headless one, a window, or the caller's current context), the renderer,
 * the generator and the texture set it draws. Made from a descriptor in the
 * order that fails fastest (files before any GL work). The command line's
 * `render`, `figures`, `bench` and the preview are its clients, and so can
 * an application be that wants a skin on screen in a few calls
 * (examples/, docs/library.md).
 *
 * The fields of sf_session are the caller's to read (draw with
 * session.renderer, show session.set), not to replace. */
#ifndef SF_SESSION_H
#define SF_SESSION_H

#include "sf_api.h"
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_generator.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_mesh.h"
#include "sf_mesh_bake.h"
#include "sf_renderer.h"
#include "sf_scene.h"
#include "sf_texture_set.h"

#include <stdint.h>

SF_API_BEGIN

/* A model's bakes (sf_mesh_bake.h) kept with the model: the baker made on
 * first use, the maps baked again only when the mesh or the settings change.
 * Needs the GL context current throughout. */
typedef struct sf_model_bakes {
    sf_mesh_baker *baker;
    sf_mesh_maps maps;          /* size 0 until baked */
    sf_mesh_bake_stats stats;   /* the last bake's */
    uint64_t mesh_hash;         /* what the maps were baked from, */
    sf_mesh_bake_desc desc;     /* with these settings (resolved) */
} sf_model_bakes;

/* The bake size for maps that feed a texture set of texture_size texels
 * (the mesh_* nodes' masks): desc->size when given, else a quarter of the
 * set's size (at least SF_BAKE_MIN_SIZE, at most SF_BAKE_DEFAULT_SIZE):
 * 256 for the default skin's 1024, 512 for a shipped preset's 2048.
 * Occlusion, thickness and curvature change over millimetres of the model,
 * not over the patterns' texels, and the nodes filter the bake bilinearly;
 * its cost grows with texels times rays (the creature at 256 with 64 rays:
 * about 5 s on llvmpipe, at 1024 over a minute). */
int sf_model_bakes_size(const sf_mesh_bake_desc *desc, int texture_size);

/* Bakes `mesh` with `desc` into bakes->maps, unless they already hold
 * exactly that; without desc->cache_folder, in the default bake cache
 * (sf_mesh_bake_default_cache). On an error the maps are as they were. */
bool sf_model_bakes_update(sf_model_bakes *bakes, const sf_mesh *mesh,
                           const sf_mesh_bake_desc *desc, sf_error *err);

/* Deletes the maps and the baker; a zeroed sf_model_bakes is fine. */
void sf_model_bakes_release(sf_model_bakes *bakes);

/* What a session opens. Zero means default throughout. */
typedef struct sf_session_desc {
    const sf_scene *scene;        /* model, camera, lights, environment; NULL:
                                   * sf_scene_defaults() (the creature in the studio) */
    const sf_render_settings *settings; /* NULL: sf_render_settings_defaults() */
    /* Where it draws. With current_context the caller's GL 4.5 context,
     * current on this thread, is used (its functions loaded through it,
     * e.g. glfwGetProcAddress or eglGetProcAddress) and no context is made;
     * else skinforge makes one by `context` (zero: headless, by
     * $SKINFORGE_GL, else "egl,osmesa"). */
    sf_gl_proc_loader current_context;
    sf_gl_context_desc context;
    const char *display, *view;   /* the OCIO display and view; NULL: the config's */
    const char *maps[SF_CHANNEL_COUNT]; /* image files laid over the generated maps */
    const float *albedo;          /* linear RGB laid over the albedo, or NULL */
    sf_preset *preset;            /* generated into GL textures; not owned; NULL:
                                   * the set's constant defaults */
    int texture_size;             /* the preset's texels a side; 0: its resolution */
    sf_mesh_bake_desc bake;       /* the model's bakes (size 0: sf_model_bakes_size's
                                   * rule), made when the preset or settings read them */
} sf_session_desc;

typedef struct sf_session {
    sf_colour_config *colour;
    sf_mesh mesh;
    sf_environment environment;
    sf_gl_context *context;   /* NULL on the caller's context */
    sf_renderer *renderer;
    sf_generator *generator;  /* with a preset: owns the set's generated textures */
    sf_texture_set set;       /* what is drawn: generated maps under the desc's maps */
    sf_texture_set maps;      /* the desc's map images, owned */
    sf_generate_stats generated; /* with a preset: the first run's */
    sf_model_bakes bakes;     /* the model's, once sf_session_bake made them */
    const sf_mesh_maps *mesh_maps; /* &bakes.maps once baked, else NULL */
    bool gl_open;             /* GL objects were made: close releases them */
} sf_session;

/* Opens everything the descriptor names; on failure nothing stays open. */
bool sf_session_open(sf_session *session, const sf_session_desc *desc, sf_error *err);
void sf_session_close(sf_session *session);

/* Draws one frame of the desc's scene and settings (NULL: the defaults);
 * then read it (sf_session_write, sf_renderer_read_*) or show it
 * (sf_renderer_blit). */
bool sf_session_draw(sf_session *session, const sf_scene *scene,
                     const sf_render_settings *settings, sf_error *err);

/* Replaces the session's mesh by the model desc->scene names now (another
 * subdivision, another file): loaded, given to the renderer, and baked
 * again when the old one had bakes. On an error the session still closes
 * as ever. */
bool sf_session_set_model(sf_session *session, const sf_session_desc *desc, sf_error *err);

/* Bakes the session's mesh (ambient occlusion, bent normals, thickness,
 * curvature: sf_mesh_bake.h) with desc->bake, by default at
 * sf_model_bakes_size of the larger of the texture and lightmap sizes
 * (512 for the default 2048 lightmap). Once: calling it again bakes only
 * when the settings or mesh changed. Then session->mesh_maps points at the
 * maps, and the renderer has them. sf_session_open calls it when the preset
 * reads the bakes or the settings need them. */
bool sf_session_bake(sf_session *session, const sf_session_desc *desc, sf_error *err);

/* Whether frames drawn with `settings` read the bakes: an AO mode with the
 * bake (ambient occlusion on), or a bake-* view. */
bool sf_render_settings_need_bakes(const sf_render_settings *settings);

/* How to generate `preset` at `size` (0: its resolution) in this session:
 * with the model's bakes when the preset reads them (baking first). */
bool sf_session_generate_desc(sf_session *session, const sf_session_desc *desc,
                              const sf_preset *preset, int size, sf_generate_desc *out,
                              sf_error *err);

/* The desc's map images and albedo laid over the set: after the set is
 * generated again too (the preview's reload), so they stay. */
void sf_session_lay_maps(sf_session *session, const sf_session_desc *desc);

/* Skin mode measures scattering in mm: a model whose file unit makes it
 * far larger or smaller than a person (glTF scans in other units) gets a
 * note naming its size and the unit to give (scene model.unit_mm, the
 * CLI's --unit-mm) in `note`; false when its size is plausible. */
bool sf_session_size_note(const sf_session *session, const sf_session_desc *desc, char *note,
                          size_t note_size);

/* PNG or EXR, from the extension; anything else is an error. */
bool sf_output_kind(const char *path, bool *exr, sf_error *err);

/* Writes the presented view of the last frame: PNG display-referred, EXR
 * scene-linear; creates the folders; atomic. */
bool sf_session_write(sf_session *session, const char *path, sf_error *err);

SF_API_END

#endif
