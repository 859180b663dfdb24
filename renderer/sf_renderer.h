/* sf_renderer: a mesh, a texture set and an environment to a frame.
 *
 * This is the foundation's simple renderer: forward shading that is correct
 * (scene-linear lighting, tangent-space normal maps, depth test, the
 * environment behind, the OCIO display transform on the GPU). The thesis
 * pipeline replaces the shading (renderer issue); the interface stays.
 *
 * Passes (one file each; each names what it reads and writes):
 *   pass_forward.c       mesh, texture set, lights, irradiance -> hdr_colour, depth
 *   pass_background.c    depth, environment                    -> hdr_colour
 *   pass_display.c       hdr_colour                            -> display_colour
 * hdr_colour is scene-linear RGBA16F; display_colour RGBA8 display-encoded. */
#ifndef SF_RENDERER_H
#define SF_RENDERER_H

#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_error.h"
#include "sf_image.h"
#include "sf_mesh.h"
#include "sf_scene.h"
#include "sf_texture_set.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct sf_renderer sf_renderer;

typedef struct sf_renderer_desc {
    const sf_colour_config *colour; /* required; must outlive the renderer */
    const char *display;            /* NULL = the config's default display */
    const char *view;               /* NULL = the display's default view */
} sf_renderer_desc;

/* Shading parameters that change per frame. Zero is a meaningful value for
 * most of them, so start from sf_render_settings_defaults(). */
typedef struct sf_render_settings {
    float exposure;           /* stops: the image is scaled by 2^exposure */
    float specular;           /* Blinn-Phong highlight strength */
    float specular_exponent;
    float normal_strength;    /* scales the normal map's tilt; 0 = geometric normals */
} sf_render_settings;

sf_render_settings sf_render_settings_defaults(void);

/* Needs a current GL 4.5 context. */
sf_renderer *sf_renderer_create(const sf_renderer_desc *desc, sf_error *err);
void sf_renderer_destroy(sf_renderer *renderer);

/* Uploads the mesh (replacing the last one). */
bool sf_renderer_set_mesh(sf_renderer *renderer, const sf_mesh *mesh, sf_error *err);
/* Uploads the environment radiance map and its irradiance. */
bool sf_renderer_set_environment(sf_renderer *renderer,
                                 const sf_environment *environment, sf_error *err);
/* The renderer samples the set's textures; it does not take ownership. */
void sf_renderer_set_texture_set(sf_renderer *renderer, const sf_texture_set *set);

/* Renders the scene at scene->width x scene->height (targets are resized
 * when the size changes). */
bool sf_renderer_draw(sf_renderer *renderer, const sf_scene *scene,
                      const sf_render_settings *settings, sf_error *err);

/* The last frame, rows top-down: display-encoded RGBA8, or scene-linear
 * RGBA float (before exposure and the display transform). */
bool sf_renderer_read_display(sf_renderer *renderer, sf_image *out, sf_error *err);
bool sf_renderer_read_linear(sf_renderer *renderer, sf_image *out, sf_error *err);

#ifdef __cplusplus
}
#endif
#endif
