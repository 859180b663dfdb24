/* sf_mesh: an indexed triangle mesh in CPU memory, as the renderer uses it.
 *
 * Every vertex has a position, a unit normal, a tangent (xyz unit, w = +1 or
 * -1: the handedness, so bitangent = w * cross(normal, tangent)) and UV set 0.
 * Texture-space work (the lightmap, the generator's maps) needs UV set 0,
 * so a mesh without it is refused at load.
 *
 * Units: positions are in the file's units unless fitted. Fitting recentres
 * the mesh on its bounding-box centre and scales it to a unit bounding
 * sphere; `fit_scale` records the factor (fitted = (file - fit_centre) *
 * fit_scale) and `metres_per_unit` how long one file unit is in metres, so
 * parameters given in millimetres stay meaningful after fitting. */
#ifndef SF_MESH_H
#define SF_MESH_H

#include "sf_api.h"
#include "sf_error.h"

#include <stddef.h>
#include <stdint.h>

SF_API_BEGIN

typedef struct sf_vertex {
    float position[3];
    float normal[3];
    float tangent[4];
    float uv[2];
} sf_vertex;

typedef struct sf_mesh {
    sf_vertex *vertices;
    uint32_t *indices;        /* 3 per triangle, counter-clockwise front */
    uint32_t vertex_count;
    uint32_t triangle_count;
    /* Fit record (identity when not fitted: scale 1, centre 0). */
    float fit_centre[3];
    float fit_scale;
    /* Length of one file unit in metres (glTF: 1; others: docs/models.md). */
    float metres_per_unit;
} sf_mesh;

typedef struct sf_mesh_bounds {
    float min[3], max[3];
    float centre[3];         /* bounding-box centre */
    float radius;            /* farthest vertex from centre */
} sf_mesh_bounds;

typedef struct sf_mesh_load_desc {
    const char *path;        /* glTF/GLB, OBJ, FBX, PLY, ... (assimp) */
    int no_fit;              /* 0 = fit to the unit sphere (default) */
    int subdivide;           /* rounds of 1-to-4 subdivision, 0 = none */
    float unit_mm;           /* length of one file unit in mm; 0 = the file's
                              * (glTF: 1000, docs/models.md) */
    int resources_anywhere;  /* 0 = the files a model names (glTF buffers and
                              * images, OBJ .mtl) must lie inside its folder */
} sf_mesh_load_desc;

/* Imports a file through assimp: all meshes of the scene flattened with
 * their node transforms, triangulated, normals generated where missing,
 * tangents from assimp's tangent space. Refused, with one line naming the
 * file and the mesh: a file that is not a regular one or is over 2 GiB, a
 * resource outside the model's folder, a face indexing past its mesh's
 * vertices, NaN or infinite positions or UVs, no polygons (a point cloud).
 * Ignores desc's subdivide and no_fit (sf_mesh_open applies them). */
bool sf_mesh_load(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err);
/* sf_mesh_load of a file's bytes in memory (the fuzzing front,
 * tests/fuzz/), through the same checks; name stands for the file (its
 * extension picks the format, else assimp guesses from the bytes), and
 * nothing else it names can be opened. */
bool sf_mesh_load_memory(const char *name, const void *data, size_t size, sf_mesh *out,
                         sf_error *err);

/* The procedural models. Each is deterministic and UV-mapped into [0,1]. */
typedef struct sf_sphere_desc {
    float radius;            /* 0 = 1 */
    int segments;            /* around the axis, 0 = 64 */
    int rings;               /* pole to pole, 0 = 32 */
} sf_sphere_desc;
bool sf_mesh_make_sphere(const sf_sphere_desc *desc, sf_mesh *out, sf_error *err);

typedef struct sf_plane_desc {
    float size;              /* edge length, 0 = 2; the plane is y = 0, normal +y */
    int divisions;           /* quads per edge, 0 = 1 */
} sf_plane_desc;
bool sf_mesh_make_plane(const sf_plane_desc *desc, sf_mesh *out, sf_error *err);

/* The default model: a creature bust (a head with a beard of tapered,
 * curling tentacles) in the spirit of the thesis's test model; every part
 * its own UV chart, laid out without overlap in one atlas. detail 0 = the
 * default (about 60K triangles or more). */
typedef struct sf_creature_desc {
    int detail;              /* 0 = the default, 2; 1 to 8 scale every part's grid
                              * by detail / 2 each way, the triangles by its square:
                              * 1 = 24K, 2 = 98K, 4 = 395K, 8 = 1.6M */
} sf_creature_desc;
bool sf_mesh_make_creature(const sf_creature_desc *desc, sf_mesh *out, sf_error *err);

/* Names accepted where a model file is expected: "creature" (the default),
 * "sphere", "plane". Returns false if name is not one of them. */
bool sf_mesh_is_builtin_name(const char *name);

/* Loads a built-in by name or a file by path, sets the unit, then
 * subdivides and fits. */
bool sf_mesh_open(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err);

/* N rounds of 1-to-4 subdivision: every edge gets one midpoint vertex
 * (shared by the triangles on both sides; vertices split at UV seams stay
 * split), attributes interpolated linearly, normals and tangents
 * renormalised. Triangles x4 per round. */
bool sf_mesh_subdivide(sf_mesh *mesh, int rounds, sf_error *err);

/* Recentres on the bounding-box centre and scales to radius 1. */
void sf_mesh_fit_unit_sphere(sf_mesh *mesh);

/* Per-vertex tangents from UV gradients (for meshes made here; imported
 * meshes take assimp's). Leaves normals as they are. */
void sf_mesh_compute_tangents(sf_mesh *mesh);

sf_mesh_bounds sf_mesh_compute_bounds(const sf_mesh *mesh);

/* Millimetres per scene unit: the file's unit through the fit. */
float sf_mesh_mm_per_unit(const sf_mesh *mesh);

/* UV charts: groups of triangles connected through shared vertices
 * (vertices that coincide in position and UV count as one, so a split made
 * only for normals does not split a chart). */
uint32_t sf_mesh_count_uv_charts(const sf_mesh *mesh);
/* The same, with each triangle's chart (0 to count - 1) written to
 * chart_of_triangle (triangle_count entries; may be NULL). Returns 0 when
 * out of memory. */
uint32_t sf_mesh_uv_chart_ids(const sf_mesh *mesh, uint32_t *chart_of_triangle);

/* The seam gutter (docs/models.md): the triangles across each UV chart's
 * seams (edges whose two triangles disagree on the UVs of their ends),
 * unfolded into that chart's UV frame ring by ring, so that a blur in
 * texture space reaches across the seam. Its vertices carry the source
 * surface's position, normal and tangent and, as uv, the unfolded position;
 * 3 vertices per triangle. Rasterise it before the mesh, whose own texels
 * then win where the two overlap. A mesh without seams (the plane) gives a
 * gutter with no triangles. */
typedef struct sf_seam_gutter_desc {
    float width_uv;          /* how far past the seam, in UV units; 0 = 1/128 */
    int max_rings;           /* triangles deep at most; 0 = 16 */
} sf_seam_gutter_desc;
/* host_triangles (may be NULL) receives, per gutter triangle, a triangle of
 * the mesh in the chart it extends (malloc'd; the caller frees it): the
 * renderer gives gutter texels that chart's number. */
bool sf_mesh_make_seam_gutter(const sf_mesh *mesh, const sf_seam_gutter_desc *desc,
                              sf_mesh *gutter, uint32_t **host_triangles, sf_error *err);

/* Whether a mesh is safe to draw: triangles, every index naming one of
 * its vertices, every position, normal, tangent and UV finite. sf_mesh_open
 * and sf_renderer_set_mesh refuse a mesh that is not, wherever it came
 * from. */
bool sf_mesh_check(const sf_mesh *mesh, sf_error *err);

/* FNV-1a 64 of the vertex and index arrays (determinism tests). */
uint64_t sf_mesh_hash(const sf_mesh *mesh);

void sf_mesh_free(sf_mesh *mesh);

SF_API_END
#endif
