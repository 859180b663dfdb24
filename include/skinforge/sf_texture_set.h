/* sf_texture_set: where the generator (preset to maps) meets the renderer
 * (maps and mesh to frame). The only type the two share.
 *
 * A set is a group of GL textures in UV space, one per channel, all
 * scene-linear or plain data (colour maps are decoded to linear before they
 * get here). A channel without a texture takes its constant instead, so a
 * renderer never special-cases a missing map. */
#ifndef SF_TEXTURE_SET_H
#define SF_TEXTURE_SET_H

#include "sf_api.h"
#include "sf_colour.h"
#include "sf_error.h"
#include "sf_json.h"

#include <stdint.h>

SF_API_BEGIN

typedef enum sf_channel {
    SF_CHANNEL_ALBEDO,       /* linear RGB reflectance */
    SF_CHANNEL_HEIGHT,       /* bump height, R, 0..1 */
    SF_CHANNEL_NORMAL,       /* tangent-space normal, RGB = n * 0.5 + 0.5 (+Y up, OpenGL) */
    SF_CHANNEL_REFLECTIVITY, /* scales the environment reflection, R */
    SF_CHANNEL_SPECULAR,     /* scales the specular highlight, R */
    SF_CHANNEL_ROUGHNESS,    /* scales the skin-mode roughness, R */
    SF_CHANNEL_COUNT
} sf_channel;

/* The material's own values of the renderer's skin parameters (a preset
 * sets some): the renderer takes them as its starting point. */
typedef enum sf_skin_key {
    SF_SKIN_BUMPINESS,
    SF_SKIN_REFLECTIVITY,
    SF_SKIN_TRANSLUCENCY,
    SF_SKIN_AMBIENT,
    SF_SKIN_DIFFUSE,
    SF_SKIN_SPECULAR,
    SF_SKIN_SPECULAR_EXPONENT,
    SF_SKIN_SCATTER_RADIUS,  /* mm, R, G, B */
    SF_SKIN_ROUGHNESS,
    SF_SKIN_IOR,
    SF_SKIN_KEY_COUNT
} sf_skin_key;

/* How skin is shaded (docs/renderer.md has both pipelines pass by pass); a
 * material (preset) may ask for one.
 * SKIN: physically based, lengths in mm: d'Eon's sum-of-Gaussians profile
 * (GPU Gems 3 ch. 14) diffusing shadowed irradiance in texture space,
 * transmission through thin parts, a GGX specular lobe with Fresnel, the
 * prefiltered environment. THESIS: Fecko's model exactly (Equation 4). */
typedef enum sf_shading {
    SF_SHADING_SKIN,
    SF_SHADING_THESIS,
    SF_SHADING_COUNT
} sf_shading;

/* "skin", "thesis". */
const char *sf_shading_name(sf_shading shading);
bool sf_shading_from_name(const char *name, sf_shading *out);

/* A diffusion profile as a sum of Gaussians, R(r) = sum_i weight_i
 * G(variance_i, r) with G(v, r) = exp(-r^2 / 2v) / (2 pi v) (d'Eon and
 * Luebke, GPU Gems 3, ch. 14), variances at scatter radius 1 mm: a
 * material's own (a preset's "profile"), or d'Eon's skin by default. */
enum { SF_PROFILE_MAX_GAUSSIANS = 8 };
typedef struct sf_diffusion_profile {
    int count;                                    /* 0 = none given: d'Eon's */
    float variance_mm2[SF_PROFILE_MAX_GAUSSIANS]; /* increasing */
    float weight[SF_PROFILE_MAX_GAUSSIANS][3];    /* R, G, B; each channel sums to 1 */
} sf_diffusion_profile;

/* The widest scatter radius accepted: a 100 mm profile already spans a
 * whole head; the blur's cost does not depend on it. */
#define SF_MAX_SCATTER_RADIUS_MM 100.0f

/* The ranges of skin mode's keys, one for presets, scene files and flags
 * alike: scatter_radius_mm (each channel), roughness, ior. */
extern const sf_json_range sf_skin_scatter_radius_range;
extern const sf_json_range sf_skin_roughness_range;
extern const sf_json_range sf_skin_ior_range;

/* "bumpiness", "reflectivity", ... as preset and scene files name them. */
const char *sf_skin_key_name(sf_skin_key key);
/* How many numbers the key holds: 3 for scatter_radius_mm, else 1. */
int sf_skin_key_components(sf_skin_key key);

typedef struct sf_texture_set {
    unsigned textures[SF_CHANNEL_COUNT];  /* GL texture names; 0 = constant */
    float constants[SF_CHANNEL_COUNT][4];
    int owns_textures;                    /* 1: sf_texture_set_release deletes them */
    float skin[SF_SKIN_KEY_COUNT][3];     /* sf_skin_key_components(k) numbers each */
    unsigned skin_set;                    /* bit k: skin[k] is given */
    sf_diffusion_profile profile;         /* skin mode's, when the material gives one */
    int shading;                          /* an sf_shading the material asks for, or -1 */
} sf_texture_set;

/* Constants only: albedo 0.65 grey, height 0.5, flat normal, reflectivity,
 * specular and roughness 1 (they scale the renderer's parameters). */
void sf_texture_set_defaults(sf_texture_set *set);

/* Channel names as used on the command line and in files: "albedo",
 * "height", "normal", "reflectivity", "specular", "roughness". */
const char *sf_channel_name(sf_channel channel);

/* How an image file's values are taken. Colour is decoded from the
 * config's texture space (sRGB) only from integer files (PNG, JPEG, TIFF);
 * float files (EXR, HDR) hold scene-linear colour and are taken as they
 * are. */
typedef enum sf_image_decoding {
    SF_DECODE_DATA,           /* as they are (height, masks, normals) */
    SF_DECODE_COLOUR,         /* colour, grey images too */
    SF_DECODE_COLOUR_IF_RGB,  /* RGB(A) as colour, grey taken as data */
} sf_image_decoding;

/* An sf_image_size_check (sf_image.h) for an image bound for a texture
 * (RGBA16F with its mips): limits is an sf_gpu_limits (sf_gpu_limits.h).
 * sf_texture_load_image checks every image with it, from the file's
 * header, before its pixels are decoded. */
bool sf_texture_fits_the_gpu(void *limits, int width, int height, sf_error *err);

/* An image file as a mipmapped, repeating RGBA16F GL texture (needs a
 * current context), bottom row first so v = 0 is the image's bottom; grey
 * images read the same in every channel. Returns 0 with err. */
unsigned sf_texture_load_image(const char *path, const sf_colour_config *colour,
                               sf_image_decoding decoding, sf_error *err);

/* The inverse: level 0 of a GL texture as an RGBA float image, rows top
 * down as in files (GL's first row is v = 0, the image's bottom). */
bool sf_texture_read_image(unsigned texture, sf_image *out, sf_error *err);

/* Loads an image file into one channel as a mipmapped GL texture (needs a
 * current context). Albedo is colour (an 8- or 16-bit file decoded from
 * sRGB to scene-linear through OCIO, a float file taken as scene-linear);
 * the other channels are data, read as they are. */
bool sf_texture_set_load_image(sf_texture_set *set, sf_channel channel,
                               const char *path, const sf_colour_config *colour,
                               sf_error *err);

/* Writing a set for other engines (`skinforge generate`, the preview's
 * export): into `folder` (created), albedo.png (sRGB 8-bit), the data maps
 * as 16-bit PNG or float EXR, and textures.json saying what each file is.
 * Only channels with a texture are written; all files or none: a new
 * folder appears whole, and in one that exists only the set's files are
 * replaced, together (docs/reliability.md). */
typedef struct sf_texture_set_write_desc {
    const char *folder;
    bool exr;                 /* data maps as float EXR instead of 16-bit PNG */
    const char *preset;       /* the sidecar's "preset" */
    uint32_t seed;            /* the sidecar's "seed" */
    const char *model;        /* the sidecar's "model": the one whose bakes the
                               * set read (mesh_* nodes), or NULL (no key) */
} sf_texture_set_write_desc;
bool sf_texture_set_write(const sf_texture_set *set, const sf_colour_config *colour,
                          const sf_texture_set_write_desc *desc, sf_error *err);
/* The same files added to a set being written (an export writing several
 * folders that appear together); desc->folder names it in messages. */
typedef struct sf_file_set sf_file_set;
bool sf_texture_set_add_files(const sf_texture_set *set, const sf_colour_config *colour,
                              const sf_texture_set_write_desc *desc, sf_file_set *files,
                              sf_error *err);

/* Deletes the textures the set owns and resets it to the defaults. */
void sf_texture_set_release(sf_texture_set *set);

SF_API_END
#endif
