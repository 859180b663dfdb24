/* A bounding-volume hierarchy over a mesh's triangles, built on the CPU
 * for the bakes' ray casting on the GPU (shaders/bvh.glsl reads both arrays
 * as std430 buffers, in this layout). Private to renderer/. */
#ifndef SF_MESH_BVH_H
#define SF_MESH_BVH_H

#include "sf_error.h"
#include "sf_mesh.h"

#include <stdint.h>

/* A binary tree is built by the surface-area heuristic to at most
 * SF_BVH_MAX_DEPTH levels, leaves of up to SF_BVH_LEAF_TRIANGLES, then
 * every second level is removed, so each node holds up to four children
 * (a "QBVH", Dammertz et al. 2008): the GPU reads one 128-byte node and
 * tests four boxes where the binary tree took two nodes and three reads.
 * The four-wide tree is at most SF_BVH_MAX_DEPTH / 2 deep, and a traversal
 * that pops one entry and pushes up to four holds at most three more per
 * level: SF_BVH_STACK entries (shaders/bvh.glsl's stack). */
enum {
    SF_BVH_LEAF_TRIANGLES = 4,
    SF_BVH_MAX_DEPTH = 32,
    SF_BVH_STACK = 3 * (SF_BVH_MAX_DEPTH / 2) + 1,
    SF_BVH_WIDTH = 4,
};

/* A child: a node's index, or a leaf, SF_BVH_LEAF | (count - 1) <<
 * SF_BVH_COUNT_SHIFT | its first triangle (count triangles in a row). */
#define SF_BVH_LEAF 0x80000000u
#define SF_BVH_COUNT_SHIFT 29
#define SF_BVH_FIRST_MASK ((1u << SF_BVH_COUNT_SHIFT) - 1u)

/* The four children's boxes axis by axis, so the shader tests them as
 * vec4s. An unused slot's box is the point (FLT_MAX, FLT_MAX, FLT_MAX),
 * which no ray within reach enters. */
typedef struct sf_bvh_node {
    float lo_x[4], hi_x[4], lo_y[4], hi_y[4], lo_z[4], hi_z[4];
    uint32_t child[4];
    uint32_t unused[4]; /* to 128 bytes: one node, one cache line */
} sf_bvh_node;

/* A triangle as the ray test wants it: a corner and the two edges from it
 * (Moller and Trumbore 1997), w unused. */
typedef struct sf_bvh_triangle {
    float corner[4], edge1[4], edge2[4];
} sf_bvh_triangle;

typedef struct sf_mesh_bvh {
    sf_bvh_node *nodes;          /* the root first */
    sf_bvh_triangle *triangles;  /* in leaf order */
    uint32_t node_count, triangle_count;
} sf_mesh_bvh;

/* O(n log n): binned SAH splits (Wald 2007), about 0.3 s for 283K
 * triangles on one core. Fails only for an empty mesh, more than
 * SF_BVH_FIRST_MASK triangles or no memory. */
bool sf_mesh_bvh_build(const sf_mesh *mesh, sf_mesh_bvh *out, sf_error *err);
void sf_mesh_bvh_free(sf_mesh_bvh *bvh);

#endif
