/* sf_mesh_maps: what a model's shape says about each texel of its UV
 * space, baked once per model (renderer/mesh_bake.c makes them) and read by
 * whoever needs them: the renderer (occlusion before diffusion), the
 * generator's mesh_* nodes (masks by cavity or thickness) and exports.
 * Like sf_texture_set, a platform type, so generator/ and renderer/ still
 * include nothing of each other.
 *
 * Both textures are in UV space, bottom row first (v = 0 at the bottom),
 * linear, repeating, and padded: texels no triangle covers take their
 * nearest covered neighbour's values out to SF_MESH_MAPS_PADDING texels, so
 * bilinear filtering and mipmaps never pull in the background. */
#ifndef SF_MESH_MAPS_H
#define SF_MESH_MAPS_H

#include "sf_api.h"
#include "sf_error.h"

#include <stdint.h>

SF_API_BEGIN

enum { SF_MESH_MAPS_PADDING = 16 };

typedef struct sf_mesh_maps {
    int size;                 /* texels per side; 0 = no maps */
    unsigned occlusion;       /* GL texture, RGBA16F: rgb the bent normal (world,
                               * unit: the mean unoccluded direction), a the
                               * ambient occlusion (1 = open, 0 = closed) */
    unsigned surface;         /* GL texture, RGBA32F: r thickness in mm along the
                               * inward normal, g mean curvature in 1/mm (> 0
                               * convex), b coverage (1 on the model, 0 in the
                               * padding and background), a 1 where the map
                               * has a value (the model and its padding) */
    float ao_distance_mm;     /* how far the occlusion looked */
    float thickness_max_mm;   /* a ray that leaves the model reads this */
    uint64_t key;             /* changes when the model or the bake's settings do
                               * (the generator's cache key) */
} sf_mesh_maps;

/* Writing the maps as files (`skinforge bake`, exports) into `folder`,
 * whole or nothing (sf_file_set.h), rows top-down as image files are:
 *   ao.png           ambient occlusion, 16-bit grey, 1 = open
 *   bent_normal.png  the bent normal, world space of the model as loaded
 *                    (glTF frame, +Y up), n * 0.5 + 0.5, 16-bit RGB
 *   thickness.exr    thickness along the inward normal, mm, float
 *   curvature.exr    mean curvature, 1/mm, > 0 convex, float
 *   curvature.png    for display: 0.5 + 0.5 clamp(H x 10 mm, -1, 1), 16-bit
 *                    grey (mesh_curvature's default radius)
 *   bake.json        what each file is, the model and the bake's settings,
 *                    its error bound and timings.
 * Texels beyond the padding hold 0 (0.5 in the two PNGs that map signed
 * values). Needs the maps' GL context current. */
enum { SF_MESH_MAPS_DISPLAY_RADIUS_MM = 10 };
typedef struct sf_mesh_maps_write_desc {
    const char *folder;
    const char *model;        /* the sidecar's: what was baked */
    uint64_t mesh_hash;       /* sf_mesh_hash */
    unsigned triangle_count;
    float mm_per_unit;        /* the model's unit */
    int ao_rays;
    double gpu_ms, wall_ms;   /* the bake's (sf_mesh_bake_stats); gpu_ms 0 = unknown */
} sf_mesh_maps_write_desc;
bool sf_mesh_maps_write(const sf_mesh_maps *maps, const sf_mesh_maps_write_desc *desc,
                        sf_error *err);

SF_API_END
#endif
