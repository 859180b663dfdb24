/* sf_mesh_baker: a model's ambient occlusion, bent normals, thickness and
 * curvature baked into its UV space on the GPU (docs/renderer.md, "Mesh
 * bakes"). The mesh is rasterised at its UVs (position and normal per
 * texel, as the texture-space pass does); from each texel a compute shader
 * casts rays against a bounding-volume hierarchy of the triangles
 * (renderer/mesh_bvh.c):
 *   occlusion: ao_rays cosine-distributed rays over the hemisphere of the
 *     interpolated normal, each open when it travels ao_distance_mm without
 *     hitting the model. Cosine-distributed rays make the plain fraction of
 *     open rays the cosine-weighted visibility (1/pi) integral V(w) (n.w)
 *     dw, what Cycles' AO pass computes; the error is the binomial
 *     sqrt(A(1-A)/N), at most 0.5/sqrt(ao_rays) per traced texel. Rays
 *     are cast from one texel in each 2x2 block; the others take a joint
 *     bilateral mean of traced neighbours on the same surface (within 1 mm,
 *     normals within 25 degrees; Kopf et al. 2007) or are traced where none
 *     is: on the head at 2048^2 a mean difference of 0.006 from tracing
 *     every texel (docs/renderer.md, "Mesh bakes");
 *   thickness: one ray along the inward normal, the distance to the first
 *     hit (what engines' thickness maps hold);
 *   curvature: the mean curvature of the surface, estimated per triangle
 *     from its vertex normals (Rusinkiewicz 2004) and averaged to the
 *     vertices (renderer/mesh_curvature.c), interpolated across texels.
 * Then the maps are padded (sf_mesh_maps.h).
 *
 * With a cache folder, a bake is kept there under its key (the mesh's data,
 * unit and the settings) and read back the next time the same model is
 * baked the same way, in any process: a model's bake costs once per
 * machine, not once per command (on a software renderer a 1024 bake of a
 * 100K-triangle model is minutes). The cache keeps the newest
 * SF_BAKE_CACHE_FILES bakes; a file that does not read back whole is baked
 * again, and a cache that cannot be written costs only the saving. */
#ifndef SF_MESH_BAKE_H
#define SF_MESH_BAKE_H

#include "sf_api.h"
#include "sf_error.h"
#include "sf_mesh.h"
#include "sf_mesh_maps.h"

#include <stddef.h>

SF_API_BEGIN

/* Defaults (zero in the descriptor takes them) and limits. 100 mm reaches
 * across a head's creases (eye sockets, under the nose and chin, behind the
 * ears) without the far side of the head darkening the cheek. */
#define SF_BAKE_DEFAULT_AO_DISTANCE_MM 100.0f
#define SF_BAKE_MAX_AO_DISTANCE_MM 10000.0f
#define SF_BAKE_DEFAULT_THICKNESS_MAX_MM 200.0f
enum {
    SF_BAKE_DEFAULT_SIZE = 1024,
    SF_BAKE_MIN_SIZE = 16,
    SF_BAKE_MAX_SIZE = 8192,
    SF_BAKE_DEFAULT_AO_RAYS = 64,
    SF_BAKE_MAX_AO_RAYS = 4096,
};

typedef struct sf_mesh_bake_desc {
    int size;                 /* texels per side; 0 = SF_BAKE_DEFAULT_SIZE */
    float ao_distance_mm;     /* 0 = SF_BAKE_DEFAULT_AO_DISTANCE_MM */
    int ao_rays;              /* per texel; 0 = SF_BAKE_DEFAULT_AO_RAYS */
    float thickness_max_mm;   /* 0 = SF_BAKE_DEFAULT_THICKNESS_MAX_MM */
    const char *cache_folder; /* NULL = no cache; created when missing */
} sf_mesh_bake_desc;

enum { SF_BAKE_CACHE_FILES = 16 };

typedef struct sf_mesh_bake_stats {
    double gpu_ms;            /* GL timestamps around the GPU work (llvmpipe: not the
                               * truth, see wall_ms), and its three steps: */
    double raster_ms;         /* the mesh at its UVs (position, normal, curvature) */
    double rays_ms;           /* occlusion, bent normal, thickness */
    double padding_ms;        /* padding and mip chains */
    double wall_ms;           /* the whole bake, BVH build and upload included */
    double bvh_ms;            /* building the hierarchy on the CPU */
    double upload_ms;         /* the mesh, its curvature and the hierarchy to the GPU and
                               * the bake's textures made, waited for (glFinish) before
                               * the GPU steps' first timestamp */
    int bvh_nodes;            /* 0 when read from the cache */
    bool from_cache;
    char cache_note[1024];    /* why the bake could not be cached, or "" */
    /* rays_ms by bake (issue budgets are per bake): */
    double occlusion_ms;      /* the occlusion rays: half size, then the edges at full */
    double thickness_ms;      /* one thickness ray a texel, in the pass that upsamples
                               * the occlusion (so that cost too) */
    double curvature_ms;      /* the mesh's mean curvature, on the CPU; on the GPU it is
                               * one more attribute of the raster */
} sf_mesh_bake_stats;

/* Where the command-line tools keep bakes: $SKINFORGE_CACHE_DIR (empty:
 * no cache), else $XDG_CACHE_HOME/skinforge/bakes, else
 * ~/.cache/skinforge/bakes. False (and out "") when there is none. */
bool sf_mesh_bake_default_cache(char *out, size_t out_size);

/* The descriptor with its defaults filled in, or false with a message
 * naming the value and its range. */
bool sf_mesh_bake_desc_resolve(const sf_mesh_bake_desc *desc, sf_mesh_bake_desc *out,
                               sf_error *err);

typedef struct sf_mesh_baker sf_mesh_baker;

/* Needs a current GL 4.5 context. */
sf_mesh_baker *sf_mesh_baker_create(sf_error *err);
void sf_mesh_baker_destroy(sf_mesh_baker *baker);

/* Bakes `mesh` into *out (new textures the caller releases with
 * sf_mesh_maps_release); on an error *out is untouched. */
bool sf_mesh_bake(sf_mesh_baker *baker, const sf_mesh *mesh, const sf_mesh_bake_desc *desc,
                  sf_mesh_maps *out, sf_mesh_bake_stats *stats, sf_error *err);

void sf_mesh_maps_release(sf_mesh_maps *maps);

/* The texels the mesh covers at its UVs, size x size, rasterised as a bake
 * is (so the charts are the bakes' charts): a new RGBA32F texture, a = 1
 * where a triangle covers the texel's centre, else 0 (exports pad from
 * it). The caller deletes it; 0 with err. */
unsigned sf_mesh_bake_coverage(sf_mesh_baker *baker, const sf_mesh *mesh, int size,
                               sf_error *err);

SF_API_END
#endif
