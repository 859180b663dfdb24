/* sf_export: a generated texture set as the files another engine takes
 * (docs/export.md). The exporter turns the set into the channels engines
 * need, on the GPU, once per set:
 *   bake_raster_*.glsl          the model at its UVs         -> chart mask
 *                               (sf_mesh_bake_coverage: the bakes' own raster)
 *   export_jump_flood.glsl      the mask                     -> nearest chart texel
 *   export_pad.glsl             each channel, nearest texel  -> padded channel
 *   export_derive.glsl          padded set, model bakes      -> roughness, AO, thickness
 *   export_pack.glsl            channels, a file's layout    -> one file's texels
 * and each target (export/target_NAME.c) is a descriptor: the files it
 * writes, each file's channels and how they are packed, its colour space,
 * bit depth and the normal's convention, plus an optional writer for what
 * is not a packed image (a sidecar, a material, a script, a model).
 *
 * Adding a target: write export/target_NAME.c defining
 * `const sf_export_target sf_export_target_NAME`, and add its line to the
 * registry in export/export_targets.c. A target reads everything through
 * the sf_export_context it is given (the generated textures, the padded
 * channels, packed images, the mesh, the bakes, the material's values) and
 * writes only into the sf_file_set it is given.
 *
 * Descriptors follow the project's zero-means-default style: a zeroed
 * field takes the default named in its comment. */
#ifndef SF_EXPORT_H
#define SF_EXPORT_H

#include "sf_api.h"
#include "sf_colour.h"
#include "sf_error.h"
#include "sf_file_set.h"
#include "sf_image.h"
#include "sf_mesh.h"
#include "sf_mesh_maps.h"
#include "sf_texture_set.h"

#include <stdint.h>

SF_API_BEGIN

/* What one channel of an exported file holds. Colour channels come three
 * at a time (R, G, B); the rest are one value. */
typedef enum sf_export_channel {
    SF_EXPORT_NONE,          /* ends a file's list */
    SF_EXPORT_BASE_COLOR,    /* RGB: the albedo (sRGB-encoded in a colour file) */
    SF_EXPORT_NORMAL,        /* RGB: tangent-space n * 0.5 + 0.5, the target's convention */
    SF_EXPORT_HEIGHT,        /* bump height 0..1 (1/128 of the UV square) */
    SF_EXPORT_REFLECTIVITY,  /* the set's environment reflection scale */
    SF_EXPORT_SPECULAR,      /* the set's highlight scale */
    SF_EXPORT_ROUGHNESS,     /* GGX perceptual roughness (docs/export.md, "Roughness") */
    SF_EXPORT_SMOOTHNESS,    /* 1 - roughness (Unity) */
    SF_EXPORT_AO,            /* ambient occlusion, 1 = open (1 without a model) */
    SF_EXPORT_METALLIC,      /* 0: skin is a dielectric */
    SF_EXPORT_THICKNESS,     /* thickness / thickness_max_mm, 1 without a model */
    SF_EXPORT_SUBSURFACE_MASK, /* 1: the whole surface scatters (skin) */
    SF_EXPORT_DETAIL_MASK,   /* 1: HDRP's detail map applies everywhere */
    SF_EXPORT_CHANNEL_COUNT
} sf_export_channel;

/* "base_color", "normal", ... as sidecars and layers name them. */
const char *sf_export_channel_name(sf_export_channel channel);

typedef enum sf_export_colour {
    SF_EXPORT_DATA,          /* linear values (default) */
    SF_EXPORT_SRGB,          /* colour, encoded sRGB as painted textures are */
} sf_export_colour;

typedef enum sf_export_normal {
    SF_EXPORT_NORMAL_OPENGL, /* +Y up (default): glTF, Unity, Godot, Blender */
    SF_EXPORT_NORMAL_DIRECTX, /* +Y down, G = 1 - G: Unreal */
} sf_export_normal;

enum { SF_EXPORT_MAX_FILE_CHANNELS = 4, SF_EXPORT_MAX_FILES = 12 };

/* One image file: up to four channels packed into R, G, B, A in order (a
 * colour channel takes three). */
typedef struct sf_export_file {
    const char *name;        /* "%s_ORM.png": %s is the material's name; the
                              * extension picks the format (.png, .exr) */
    sf_export_channel channels[SF_EXPORT_MAX_FILE_CHANNELS];
    sf_export_colour colour; /* SF_EXPORT_DATA */
    int bit_depth;           /* 0 = 8 for colour, 16 for data (.exr: half) */
    const char *meaning;     /* the sidecar's words for it */
} sf_export_file;

typedef struct sf_export_context sf_export_context;

typedef struct sf_export_target {
    const char *name;        /* "unreal", as --target names it */
    const char *summary;     /* one line for --help */
    sf_export_normal normal; /* SF_EXPORT_NORMAL_OPENGL */
    sf_export_file files[SF_EXPORT_MAX_FILES]; /* name NULL ends the list */
    /* What else the target writes (a sidecar, a material, a script), after
     * its files; NULL = nothing. */
    bool (*write)(sf_export_context *context, const struct sf_export_target *target,
                  sf_file_set *files, sf_error *err);
    /* The maps its write packs (sf_export_pack) and embeds itself rather
     * than as files[] (the glTF's, inside the .glb), named as images, not
     * files; a NULL name ends them; NULL = none. Listed so that a tool can
     * pack what the target packs (skinforge bench times it). */
    const sf_export_file *embedded;
} sf_export_target;

/* The registry (export/export_targets.c). */
int sf_export_target_count(void);
const sf_export_target *sf_export_target_at(int index);
const sf_export_target *sf_export_target_find(const char *name);
/* "maps, unreal, ...": for messages and --help. */
void sf_export_target_names(char *out, size_t size);

/* The material's values a target's sidecar carries, from the preset's skin
 * values (renderer defaults where it gives none) and the set itself. */
typedef struct sf_export_material {
    const char *name;        /* the preset's name: file names, material names */
    const char *preset;      /* its file, for sidecars */
    uint32_t seed;
    int size;                /* texels per side */
    int padding;             /* texels of island padding */
    const char *model;       /* the model whose UVs gave the charts, and whose
                              * bakes gave AO and thickness when `baked` */
    bool baked;
    float mm_per_unit;       /* the model's unit */
    float roughness;         /* the skin value the roughness map scales */
    bool roughness_from_specular; /* no roughness map: derived from specular */
    float ior;
    float translucency;
    float scatter_radius_mm[3];   /* the profile's width: radius x translucency */
    bool scatter_derived;         /* the preset gives no scatter radius: the
                                   * renderer's 1 mm x translucency */
    float rms_radius_mm[3];       /* the profile's RMS radius per channel */
    float surface_albedo[3];      /* mean linear base colour (over the UV square) */
    /* The same scatter as Burley's normalized diffusion, which Unreal, HDRP
     * and Cycles use: a Burley profile of shape d has an RMS radius of
     * sqrt(14) d, so d = rms / sqrt(14) (HDRP's scattering distance), and
     * its mean free path is d s(A), s(A) = 1.9 - A + 3.5 (A - 0.8)^2 for
     * the surface albedo A (Unreal's mean free path, Blender's radius). */
    float scatter_distance_mm[3];
    float mean_free_path_mm[3];
    float thickness_max_mm;       /* what thickness 1 stands for */
    bool exr_layers;              /* maps: every channel also as a layer of one EXR */
    bool no_mesh;                 /* gltf: the material alone (.gltf), not the model */
} sf_export_material;

/* --- Making the channels ------------------------------------------------- */

typedef struct sf_exporter sf_exporter;

/* Needs a current GL 4.5 context (the generator's). */
sf_exporter *sf_exporter_create(const sf_colour_config *colour, sf_error *err);
void sf_exporter_destroy(sf_exporter *exporter);

typedef struct sf_export_desc {
    const sf_texture_set *textures; /* the generated set (GPU), every texture one size */
    const sf_mesh *mesh;            /* whose UVs give the charts (required) */
    const sf_mesh_maps *bakes;      /* the model's AO and thickness; NULL = none */
    const char *name, *preset, *model;
    uint32_t seed;
    int padding;                    /* texels; 0 = size / 256, at least 2 */
    bool exr_layers;                /* sf_export_material.exr_layers */
    bool no_mesh;                   /* sf_export_material.no_mesh */
} sf_export_desc;

typedef struct sf_export_stats {
    double pad_ms;           /* chart mask and nearest-texel search, padding */
    double pack_ms;          /* derived channels and packing, until the bytes
                              * are readable on the CPU */
    double encode_ms;        /* file encoding (PNG, EXR, JSON), writes */
} sf_export_stats;

/* Makes the padded and derived channels of desc->textures; the context
 * holds them until sf_export_context_free. NULL with err. */
sf_export_context *sf_export_prepare(sf_exporter *exporter, const sf_export_desc *desc,
                                     sf_error *err);
void sf_export_context_free(sf_export_context *context);

/* What a target reads. */
const sf_export_material *sf_export_material_of(const sf_export_context *context);
const sf_texture_set *sf_export_generated(const sf_export_context *context);
/* The set's channels with island padding (GL textures the context owns). */
const sf_texture_set *sf_export_padded(const sf_export_context *context);
const sf_mesh *sf_export_mesh(const sf_export_context *context);
/* NULL without a model. */
const sf_mesh_maps *sf_export_bakes(const sf_export_context *context);
const sf_colour_config *sf_export_colour_config(const sf_export_context *context);
/* The chart mask, 1 where a triangle covers the texel, float, rows
 * top-down (as files), read back on the first call; the context owns it.
 * NULL with err. */
const sf_image *sf_export_chart_mask(sf_export_context *context, sf_error *err);

/* The sample type a file is written with: .exr half (bit_depth 32:
 * float), else U8 for 8 bits (colour's default), U16 for 16 (data's). */
sf_pixel_type sf_export_file_pixel_type(const sf_export_file *file);

/* `count` files' texels (1 to SF_EXPORT_MAX_FILES), out[i] for files[i],
 * as each descriptor packs them and as the file holds them
 * (sf_export_file_pixel_type), rows top-down: colour sRGB-encoded on the
 * GPU, data linear, the normal in `normal`'s convention. The pixels are
 * the exporter's read-back memory, written there by the GPU and read in
 * place: valid until the next sf_export_pack of the same exporter (any
 * context) or sf_exporter_destroy; never sf_image_free them. */
bool sf_export_pack(sf_export_context *context, const sf_export_file *files, int count,
                    sf_export_normal normal, sf_image *out, sf_error *err);

/* "%s_ORM.png" with the material's name. */
void sf_export_file_name(const sf_export_context *context, const sf_export_file *file,
                         char *out, size_t size);

/* Writes a target: each of its files packed and encoded, then its own
 * writer, into `files`. */
bool sf_export_write_target(sf_export_context *context, const sf_export_target *target,
                            sf_file_set *files, sf_error *err);

/* How many files a list holds: up to its first NULL name, at most
 * SF_EXPORT_MAX_FILES (a target's files[], its embedded maps; NULL: 0). */
int sf_export_file_count(const sf_export_file *files);

/* Starts and drops the folder FOLDER/TARGET of each target, so that an
 * unwritable one is found before any work (skinforge export does this
 * before it generates); creates only what sf_file_set_begin creates (a new
 * folder's parents). */
bool sf_export_check_folders(const sf_export_target *const *targets, int count,
                             const char *folder, sf_error *err);

/* A whole export of one set in one call, as `skinforge export` writes it
 * (docs/export.md): a file set started in FOLDER/TARGET for each of the
 * `count` targets (an unwritable folder fails before any GPU work), the
 * set prepared (sf_export_prepare), every target written
 * (sf_export_write_target), and the folders committed together only once
 * every file of every target is written (sf_file_set.h). A failure before
 * the commit (a full disk, a target's writer) leaves no new folder and an
 * existing folder's files as they were. *stats (NULL: not wanted) gets
 * the steps' times, encode including the commit. */
bool sf_export_write(sf_exporter *exporter, const sf_export_desc *desc,
                     const sf_export_target *const *targets, int count, const char *folder,
                     sf_export_stats *stats, sf_error *err);

/* A JSON object describing every file of the target (name, channels, colour
 * space, bit depth) and the material, for sidecars; the caller decrefs. */
json_t *sf_export_describe(const sf_export_context *context, const sf_export_target *target);

/* Time spent so far by the context's steps. */
sf_export_stats sf_export_stats_of(const sf_export_context *context);

SF_API_END
#endif
