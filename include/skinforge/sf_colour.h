/* sf_colour: colour management through OpenColorIO.
 *
 * skinforge lights in scene-linear Rec.709 primaries ("Linear Rec.709
 * (sRGB)"), the config's scene_linear role. Colour inputs (albedo sources)
 * are decoded from their colour space (sRGB by default) on load; the final
 * image goes through an OCIO display/view transform that runs on the GPU as
 * the GLSL OCIO generates for it.
 *
 * The config is $OCIO when set, else skinforge's own small config, embedded
 * in the binary (docs/colour.md lists its spaces, displays and views). */
#ifndef SF_COLOUR_H
#define SF_COLOUR_H

#include "sf_api.h"
#include "sf_error.h"
#include "sf_image.h"

SF_API_BEGIN

typedef struct sf_colour_config sf_colour_config;

/* Loads $OCIO, or the embedded config when OCIO is unset or empty. */
sf_colour_config *sf_colour_config_load(sf_error *err);
/* Loads a config file by path. */
sf_colour_config *sf_colour_config_load_file(const char *path, sf_error *err);
void sf_colour_config_free(sf_colour_config *config);

/* Where the config came from: a path, or "built-in". */
const char *sf_colour_config_source(const sf_colour_config *config);

/* Names the config offers (valid until the config is freed); NULL for an
 * index out of range. display NULL = the default display. */
int sf_colour_display_count(const sf_colour_config *config);
const char *sf_colour_display_name(const sf_colour_config *config, int index);
const char *sf_colour_default_display(const sf_colour_config *config);
int sf_colour_view_count(const sf_colour_config *config, const char *display);
const char *sf_colour_view_name(const sf_colour_config *config,
                                const char *display, int index);
const char *sf_colour_default_view(const sf_colour_config *config,
                                   const char *display);
int sf_colour_space_count(const sf_colour_config *config);
const char *sf_colour_space_name(const sf_colour_config *config, int index);

/* Converts an image's colour channels (the first three; alpha untouched) from
 * colour space `from` to the scene_linear role, in place. The image must be
 * SF_PIXEL_FLOAT with 3 or 4 channels (convert first). from = NULL means the
 * config's `texture_paint` role (the embedded config: "sRGB - Texture"), the
 * space albedo sources are authored in. */
bool sf_colour_to_scene_linear(const sf_colour_config *config, const char *from,
                               sf_image *image, sf_error *err);
/* The reverse: scene_linear to `to` (NULL: the texture_paint role). */
bool sf_colour_from_scene_linear(const sf_colour_config *config, const char *to,
                                 sf_image *image, sf_error *err);

/* The GPU side of a display/view transform: GLSL source of one function and
 * the lookup tables it samples. The caller (renderer/) compiles the GLSL into
 * its own shader and uploads the tables; this header stays free of GL. */
typedef enum sf_colour_lut_kind {
    SF_COLOUR_LUT_1D = 1, /* width x 1: a sampler1D */
    SF_COLOUR_LUT_2D,     /* a long 1D table OCIO folded into width x height
                             rows: a sampler2D (the GLSL computes the row) */
    SF_COLOUR_LUT_3D,     /* width = height = depth = edge: a sampler3D */
} sf_colour_lut_kind;

typedef struct sf_colour_lut {
    sf_colour_lut_kind kind;
    char sampler_name[128];  /* the sampler uniform the GLSL declares */
    int width, height, depth;
    int channels;            /* 1 or 3 */
    int linear_filter;       /* 1: GL_LINEAR, 0: GL_NEAREST */
    const float *values;     /* width*height*depth*channels floats in the
                                layout the GLSL samples: upload as they are */
} sf_colour_lut;

typedef struct sf_colour_display_shader {
    char *glsl;               /* declarations + `vec4 FUNCTION(vec4)` */
    char function_name[64];
    int lut_count;
    sf_colour_lut *luts;
    void *internal;           /* owns the tables */
} sf_colour_display_shader;

/* display/view NULL = the config's defaults. The shader is GLSL 4.0 and
 * declares its samplers as uniforms; the function maps scene-linear RGBA to
 * display-encoded RGBA in [0,1]. function_name (1 to 63 characters) also
 * prefixes the shader's samplers and helpers, so shaders with different
 * names can share one program. Fails for a transform that needs dynamic
 * uniforms (skinforge sets none). *out is zeroed on failure. */
bool sf_colour_display_shader_create(const sf_colour_config *config,
                                     const char *display, const char *view,
                                     const char *function_name,
                                     sf_colour_display_shader *out,
                                     sf_error *err);
void sf_colour_display_shader_free(sf_colour_display_shader *shader);

/* CPU version of the same transform (tests compare the two). In place on a
 * SF_PIXEL_FLOAT image of 3 or 4 channels; alpha untouched. */
bool sf_colour_apply_display(const sf_colour_config *config, const char *display,
                             const char *view, sf_image *image, sf_error *err);

SF_API_END
#endif
