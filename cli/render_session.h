/* What rendering from the command line needs open at once: the colour
 * config, the mesh, the environment, a GL context, the renderer and the
 * texture set, made from render_options in the order that fails fastest
 * (files before any GL work). Shared by `render` and `figures`. */
#ifndef SF_RENDER_SESSION_H
#define SF_RENDER_SESSION_H

#include "render_options.h"
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_mesh.h"

typedef struct render_session {
    sf_colour_config *colour;
    sf_mesh mesh;
    sf_environment environment;
    sf_gl_context *context;
    sf_renderer *renderer;
    sf_generator *generator;  /* with --preset: owns the set's generated textures */
    sf_texture_set set;       /* what is drawn: generated maps under the --*-map ones */
    sf_texture_set maps;      /* the --*-map images, owned */
    sf_generate_stats generated; /* with --preset: the first run's */
} render_session;

/* context: how to start GL; NULL = headless, by --gl (o->gl). */
bool sf_render_session_open(render_session *session, const render_options *o,
                            const sf_gl_context_desc *context, sf_error *err);
void sf_render_session_close(render_session *session);

/* The options' --*-map images and --albedo colour laid over the set: after
 * the set is generated again too (the preview's reload), so they stay. */
void sf_render_session_lay_maps(render_session *session, const render_options *o);

/* Skin mode measures scattering in mm: a model whose file unit makes it
 * far larger or smaller than a person (glTF scans in other units) gets one
 * line on stderr naming its size and --unit-mm. */
void sf_render_session_check_size(const render_session *session, const render_options *o);

/* PNG or EXR, from the extension; anything else is an error. */
bool sf_output_kind(const char *path, bool *exr, sf_error *err);

/* Writes the presented view of the last frame: PNG display-referred, EXR
 * scene-linear; creates the folders; atomic. */
bool sf_render_session_write(render_session *session, const char *path, sf_error *err);

#endif
