/* The bakes' bounding-volume hierarchy (mesh_bvh.h). A binary tree by the
 * surface-area heuristic with binned splits (Wald 2007, "On fast
 * Construction of SAH-based Bounding Volume Hierarchies"), then collapsed
 * to four children a node by removing every second level (Dammertz, Hanika
 * and Keller 2008, "Shallow Bounding Volume Hierarchies for Fast SIMD Ray
 * Tracing of Incoherent Rays"). Against the median split it replaces,
 * the head's rays took about half the time on llvmpipe, the SAH alone a
 * fifth less (docs/renderer.md, "Mesh bakes"). */
#include "mesh_bvh.h"

#include <float.h>
#include <stdlib.h>
#include <string.h>

/* The SAH's bins per axis (Wald 2007: 16 cost within a few percent of a
 * sweep over every triangle), and its costs: a node visit against a
 * triangle test, as the GPU sees them about alike. */
enum { SAH_BINS = 16 };
#define SAH_NODE_COST 1.0f

typedef struct box {
    float lo[3], hi[3];
} box;

static const box empty_box = {{FLT_MAX, FLT_MAX, FLT_MAX}, {-FLT_MAX, -FLT_MAX, -FLT_MAX}};

static void box_grow(box *b, const box *by)
{
    for (int a = 0; a < 3; a++) {
        b->lo[a] = by->lo[a] < b->lo[a] ? by->lo[a] : b->lo[a];
        b->hi[a] = by->hi[a] > b->hi[a] ? by->hi[a] : b->hi[a];
    }
}

/* Half the surface area: the SAH compares ratios. 0 for an empty box. */
static float box_area(const box *b)
{
    float d[3];
    for (int a = 0; a < 3; a++)
        d[a] = b->hi[a] > b->lo[a] ? b->hi[a] - b->lo[a] : 0;
    return d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
}

/* A binary node: inner ones have children first and first + 1. */
typedef struct binary_node {
    box bounds;
    uint32_t first, count; /* count 0: inner */
} binary_node;

typedef struct build_state {
    uint32_t *order;   /* triangle indices, partitioned in place */
    box *triangle;     /* each triangle's bounds */
    float (*centre)[3];
    binary_node *nodes;
    uint32_t node_count;
} build_state;

/* Levels a median split of `count` triangles needs below its node. */
static int median_levels(uint32_t count)
{
    int levels = 0;
    for (uint32_t leaves = SF_BVH_LEAF_TRIANGLES; leaves < count; leaves *= 2)
        levels++;
    return levels;
}

static int bin_of(float c, float lo, float scale)
{
    int bin = (int)((c - lo) * scale);
    return bin < 0 ? 0 : bin >= SAH_BINS ? SAH_BINS - 1 : bin;
}

typedef struct split {
    int axis, bin;   /* triangles whose centre's bin is below `bin` go left */
    float cost;      /* in triangle tests, relative to the node's area */
} split;

/* The cheapest binned split of order[first, first + count), or cost
 * FLT_MAX when the centres all lie in one bin on every axis. */
static split best_split(const build_state *s, uint32_t first, uint32_t count,
                        const box *centres, float area)
{
    split best = {0, 0, FLT_MAX};
    for (int axis = 0; axis < 3; axis++) {
        float extent = centres->hi[axis] - centres->lo[axis];
        if (!(extent > 0))
            continue;
        float scale = SAH_BINS / extent;
        box bounds[SAH_BINS];
        uint32_t in_bin[SAH_BINS] = {0};
        for (int b = 0; b < SAH_BINS; b++)
            bounds[b] = empty_box;
        for (uint32_t i = first; i < first + count; i++) {
            uint32_t t = s->order[i];
            int b = bin_of(s->centre[t][axis], centres->lo[axis], scale);
            box_grow(&bounds[b], &s->triangle[t]);
            in_bin[b]++;
        }
        /* Sweep from the right, then from the left: the areas and counts
         * on either side of each of the SAH_BINS - 1 planes. */
        float right_cost[SAH_BINS];
        box right = empty_box;
        uint32_t right_count = 0;
        for (int b = SAH_BINS - 1; b > 0; b--) {
            box_grow(&right, &bounds[b]);
            right_count += in_bin[b];
            right_cost[b] = box_area(&right) * (float)right_count;
        }
        box left = empty_box;
        uint32_t left_count = 0;
        for (int b = 1; b < SAH_BINS; b++) {
            box_grow(&left, &bounds[b - 1]);
            left_count += in_bin[b - 1];
            if (left_count == 0 || left_count == count)
                continue;
            float cost = SAH_NODE_COST + (box_area(&left) * (float)left_count + right_cost[b]) / area;
            if (cost < best.cost)
                best = (split){axis, b, cost};
        }
    }
    return best;
}

/* Reorders order[first, first + count) so the k-th smallest centre along
 * `axis` is at first + k, smaller ones before it (quickselect). */
static void select_median(const build_state *s, uint32_t first, uint32_t count, uint32_t k,
                          int axis)
{
    uint32_t lo = first, hi = first + count - 1, target = first + k;
    while (lo < hi) {
        float pivot = s->centre[s->order[(lo + hi) / 2]][axis];
        uint32_t i = lo, j = hi;
        while (i <= j) {
            while (s->centre[s->order[i]][axis] < pivot)
                i++;
            while (s->centre[s->order[j]][axis] > pivot)
                j--;
            if (i <= j) {
                uint32_t swap = s->order[i];
                s->order[i] = s->order[j];
                s->order[j] = swap;
                i++;
                if (j == 0)
                    break;
                j--;
            }
        }
        if (target <= j)
            hi = j;
        else if (target >= i)
            lo = i;
        else
            return;
    }
}

/* Splits node `index` (at `depth`, root 1) and its children, depth first.
 * A split is the SAH's while the larger side could still be finished by
 * median splits within SF_BVH_MAX_DEPTH, else the median's, which always
 * fits: so the four-wide tree's depth, and the GPU's stack, are bounded. */
static void build_binary(build_state *s, uint32_t index, int depth)
{
    binary_node *node = &s->nodes[index];
    uint32_t first = node->first, count = node->count;
    box bounds = empty_box, centres = empty_box;
    for (uint32_t i = first; i < first + count; i++) {
        uint32_t t = s->order[i];
        box_grow(&bounds, &s->triangle[t]);
        box_grow(&centres, &(box){{s->centre[t][0], s->centre[t][1], s->centre[t][2]},
                                  {s->centre[t][0], s->centre[t][1], s->centre[t][2]}});
    }
    node->bounds = bounds;
    if (count == 1)
        return;
    split best = best_split(s, first, count, &centres, box_area(&bounds));
    if (count <= SF_BVH_LEAF_TRIANGLES && (!(best.cost < (float)count) || depth == SF_BVH_MAX_DEPTH))
        return;
    uint32_t half = 0;
    if (best.cost < FLT_MAX) {
        float scale = SAH_BINS / (centres.hi[best.axis] - centres.lo[best.axis]);
        uint32_t i = first, j = first + count;
        while (i < j) {
            uint32_t t = s->order[i];
            if (bin_of(s->centre[t][best.axis], centres.lo[best.axis], scale) < best.bin) {
                i++;
            } else {
                s->order[i] = s->order[--j];
                s->order[j] = t;
            }
        }
        half = i - first;
    }
    uint32_t larger = half > count - half ? half : count - half;
    if (best.cost == FLT_MAX || depth + 1 + median_levels(larger) > SF_BVH_MAX_DEPTH) {
        int axis = 0;
        for (int a = 1; a < 3; a++)
            if (centres.hi[a] - centres.lo[a] > centres.hi[axis] - centres.lo[axis])
                axis = a;
        half = count / 2;
        select_median(s, first, count, half, axis);
    }
    uint32_t left = s->node_count;
    s->node_count += 2;
    s->nodes[left] = (binary_node){.first = first, .count = half};
    s->nodes[left + 1] = (binary_node){.first = first + half, .count = count - half};
    node = &s->nodes[index];
    node->first = left;
    node->count = 0;
    build_binary(s, left, depth + 1);
    build_binary(s, left + 1, depth + 1);
}

/* The four-wide node made of binary node `index`: its children, each
 * inner child replaced by its own two. Returns the node's index. */
static uint32_t collapse(const build_state *s, uint32_t index, sf_mesh_bvh *out)
{
    uint32_t slots[SF_BVH_WIDTH], used = 0;
    const binary_node *node = &s->nodes[index];
    if (node->count > 0) {
        slots[used++] = index; /* the root is a leaf */
    } else {
        for (uint32_t c = node->first; c < node->first + 2; c++) {
            const binary_node *child = &s->nodes[c];
            if (child->count > 0) {
                slots[used++] = c;
            } else {
                slots[used++] = child->first;
                slots[used++] = child->first + 1;
            }
        }
    }
    uint32_t at = out->node_count++;
    sf_bvh_node wide;
    memset(&wide, 0, sizeof wide);
    for (uint32_t k = 0; k < SF_BVH_WIDTH; k++) {
        const binary_node *child = k < used ? &s->nodes[slots[k]] : NULL;
        box b = child ? child->bounds : (box){{FLT_MAX, FLT_MAX, FLT_MAX}, {FLT_MAX, FLT_MAX, FLT_MAX}};
        wide.lo_x[k] = b.lo[0], wide.lo_y[k] = b.lo[1], wide.lo_z[k] = b.lo[2];
        wide.hi_x[k] = b.hi[0], wide.hi_y[k] = b.hi[1], wide.hi_z[k] = b.hi[2];
        if (!child)
            continue;
        wide.child[k] = child->count > 0 ? SF_BVH_LEAF | (child->count - 1) << SF_BVH_COUNT_SHIFT |
                                               child->first
                                         : collapse(s, slots[k], out);
    }
    out->nodes[at] = wide;
    return at;
}

bool sf_mesh_bvh_build(const sf_mesh *mesh, sf_mesh_bvh *out, sf_error *err)
{
    uint32_t n = mesh->triangle_count;
    if (n == 0)
        return sf_error_set(err, "the mesh has no triangles to bake");
    if (n > SF_BVH_FIRST_MASK)
        return sf_error_set(err, "%u triangles: the bake's hierarchy holds at most %u", n,
                            SF_BVH_FIRST_MASK);
    /* A binary tree with leaves of at least one triangle has fewer than 2n
     * nodes; the four-wide one no more than the binary one's inner nodes. */
    build_state s = {malloc(sizeof(uint32_t) * n), malloc(sizeof(box) * n),
                     malloc(sizeof(float[3]) * n), malloc(sizeof(binary_node) * 2 * (size_t)n), 1};
    sf_mesh_bvh bvh = {.nodes = malloc(sizeof(sf_bvh_node) * n),
                       .triangles = malloc(sizeof(sf_bvh_triangle) * n),
                       .triangle_count = n};
    bool ok = s.order && s.triangle && s.centre && s.nodes && bvh.nodes && bvh.triangles;
    for (uint32_t t = 0; ok && t < n; t++) {
        s.order[t] = t;
        s.triangle[t] = empty_box;
        for (int corner = 0; corner < 3; corner++) {
            const float *p = mesh->vertices[mesh->indices[3 * t + corner]].position;
            box_grow(&s.triangle[t], &(box){{p[0], p[1], p[2]}, {p[0], p[1], p[2]}});
        }
        for (int a = 0; a < 3; a++)
            s.centre[t][a] = 0.5f * (s.triangle[t].lo[a] + s.triangle[t].hi[a]);
    }
    if (ok) {
        s.nodes[0] = (binary_node){.first = 0, .count = n};
        build_binary(&s, 0, 1);
        collapse(&s, 0, &bvh);
    }
    for (uint32_t i = 0; ok && i < n; i++) {
        const uint32_t *corner = &mesh->indices[3 * s.order[i]];
        const float *a = mesh->vertices[corner[0]].position;
        const float *b = mesh->vertices[corner[1]].position;
        const float *c = mesh->vertices[corner[2]].position;
        sf_bvh_triangle *t = &bvh.triangles[i];
        for (int k = 0; k < 3; k++) {
            t->corner[k] = a[k];
            t->edge1[k] = b[k] - a[k];
            t->edge2[k] = c[k] - a[k];
        }
        t->corner[3] = t->edge1[3] = t->edge2[3] = 0;
    }
    free(s.order);
    free(s.triangle);
    free(s.centre);
    free(s.nodes);
    if (!ok) {
        sf_mesh_bvh_free(&bvh);
        return sf_error_set(err, "out of memory for the bake's hierarchy of %u triangles", n);
    }
    *out = bvh;
    return true;
}

void sf_mesh_bvh_free(sf_mesh_bvh *bvh)
{
    free(bvh->nodes);
    free(bvh->triangles);
    memset(bvh, 0, sizeof *bvh);
}
