/* The seam gutter (docs/models.md, "Seam gutter"): the triangles across each
 * UV chart's seams, unfolded into that chart's UV frame, so that a blur in
 * texture space reaches across a seam instead of stopping at it.
 *
 * Three steps. Vertices that coincide in position are welded, because
 * imported meshes split vertices at seams and indices alone do not say
 * which triangles touch. Each edge between welded points then names its two
 * triangles: where they disagree on the UVs of the edge's ends the edge is a
 * seam, and the triangles joined by the other edges are the charts. Last,
 * every chart grows breadth first across its seams: a neighbour is laid
 * down by the similarity (rotation, uniform scale, translation, mirrored
 * where the two sides' UVs are) that puts its own UVs of the shared edge
 * onto where that edge already lies, and so on ring after ring. */
#include "mesh_internal.h"
#include "sf_mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The creature atlas's space between charts (8 texels of a 1024 map). */
static const float default_width_uv = 1.0f / 128;
static const int default_max_rings = 16;

/* Positions nearer than this fraction of the bounding box's longest side
 * are one surface point: a few float steps at the box's far corner. */
static const double weld_fraction = 1e-6;

/* A neighbour laid within this fraction of its shared edge's length of its
 * own UVs is where the mesh draws it already (a step back across the seam
 * just crossed), so it adds nothing. */
static const double same_place_fraction = 1e-3;

static const uint32_t none = UINT32_MAX;

typedef struct point2 {
    double u, v;
} point2;

static point2 uv_of(const sf_vertex *vertex) { return (point2){vertex->uv[0], vertex->uv[1]}; }
static point2 minus(point2 a, point2 b) { return (point2){a.u - b.u, a.v - b.v}; }
static double dot2(point2 a, point2 b) { return a.u * b.u + a.v * b.v; }
static double cross2(point2 a, point2 b) { return a.u * b.v - a.v * b.u; }
static double distance2(point2 a, point2 b) { return hypot(a.u - b.u, a.v - b.v); }

/* Which side of the line from a to b point p is on (twice the signed area). */
static double side_of(point2 a, point2 b, point2 p) { return cross2(minus(b, a), minus(p, a)); }

static double point_segment_distance(point2 p, point2 a, point2 b)
{
    point2 d = minus(b, a), w = minus(p, a);
    double length_squared = dot2(d, d);
    double t = length_squared > 0 ? fmin(fmax(dot2(w, d) / length_squared, 0), 1) : 0;
    return distance2(p, (point2){a.u + t * d.u, a.v + t * d.v});
}

static double segment_distance(point2 a, point2 b, point2 c, point2 d)
{
    if (side_of(a, b, c) * side_of(a, b, d) < 0 && side_of(c, d, a) * side_of(c, d, b) < 0)
        return 0; /* they cross */
    return fmin(fmin(point_segment_distance(a, c, d), point_segment_distance(b, c, d)),
                fmin(point_segment_distance(c, a, b), point_segment_distance(d, a, b)));
}

/* --- Welding -------------------------------------------------------------- */

/* Cells of twice the weld distance: a point's matches lie in the 2 x 2 x 2
 * cells nearest it. 21 bits an axis hold the 5 * 10^5 cells (plus one below
 * and one above) across the box. */
static uint64_t cell_key(const int64_t cell[3])
{
    return ((uint64_t)cell[0] << 42 | (uint64_t)cell[1] << 21 | (uint64_t)cell[2]) + 1;
}

static double distance_squared3(const float a[3], const float b[3])
{
    double sum = 0;
    for (int axis = 0; axis < 3; axis++)
        sum += ((double)a[axis] - b[axis]) * ((double)a[axis] - b[axis]);
    return sum;
}

/* point[v]: the first vertex at v's position (itself if none before).
 * cells: an empty map with room for every vertex. */
static bool weld_positions(const sf_mesh *mesh, sf_key_map *cells, uint32_t *point)
{
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(mesh);
    double longest = 0;
    for (int axis = 0; axis < 3; axis++)
        longest = fmax(longest, (double)bounds.max[axis] - bounds.min[axis]);
    double tolerance = longest > 0 ? weld_fraction * longest : 1;
    double cell_size = 2 * tolerance;
    uint32_t *next_in_cell = malloc(mesh->vertex_count * sizeof *next_in_cell);
    if (!next_in_cell)
        return false;
    for (uint32_t v = 0; v < mesh->vertex_count; v++) {
        const float *p = mesh->vertices[v].position;
        double scaled[3]; /* in cells, from one cell below the box */
        for (int axis = 0; axis < 3; axis++)
            scaled[axis] = ((double)p[axis] - bounds.min[axis]) / cell_size + 1;
        point[v] = v;
        for (int corner = 0; corner < 8 && point[v] == v; corner++) {
            int64_t cell[3];
            for (int axis = 0; axis < 3; axis++)
                cell[axis] = (int64_t)floor(scaled[axis] - 0.5) + (corner >> axis & 1);
            size_t slot = sf_key_map_slot(cells, cell_key(cell));
            for (uint32_t r = cells->keys[slot] ? cells->values[slot] : none; r != none;
                 r = next_in_cell[r]) {
                if (distance_squared3(p, mesh->vertices[r].position) <= tolerance * tolerance) {
                    point[v] = r;
                    break;
                }
            }
        }
        if (point[v] != v)
            continue;
        /* A new point: it joins the list of its own cell. */
        int64_t cell[3];
        for (int axis = 0; axis < 3; axis++)
            cell[axis] = (int64_t)floor(scaled[axis]);
        uint64_t key = cell_key(cell);
        size_t slot = sf_key_map_slot(cells, key);
        next_in_cell[v] = cells->keys[slot] ? cells->values[slot] : none;
        cells->keys[slot] = key;
        cells->values[slot] = v;
    }
    free(next_in_cell);
    return true;
}

/* --- Edges, seams and charts ---------------------------------------------- */

/* A side is one triangle's edge: side 3t + k runs from corner k to corner
 * k + 1 of triangle t. */
static uint32_t side_vertex(const sf_mesh *mesh, uint32_t side, uint32_t step)
{
    uint32_t triangle = side / 3;
    return mesh->indices[3 * triangle + (side % 3 + step) % 3];
}

/* neighbour[s]: the other triangle's side on the same edge, or none where
 * the edge is open (nothing across), has more than two triangles
 * (non-manifold: no one side to unfold) or joins a point to itself.
 * edges: an empty map with room for every side. */
static void pair_sides(const sf_mesh *mesh, const uint32_t *point, sf_key_map *edges,
                       uint32_t *neighbour)
{
    uint32_t sides = 3 * mesh->triangle_count;
    for (uint32_t s = 0; s < sides; s++)
        neighbour[s] = none;
    for (uint32_t s = 0; s < sides; s++) {
        uint32_t a = point[side_vertex(mesh, s, 0)], b = point[side_vertex(mesh, s, 1)];
        if (a == b)
            continue;
        uint64_t key = sf_edge_key(a, b);
        size_t slot = sf_key_map_slot(edges, key);
        if (!edges->keys[slot]) {
            edges->keys[slot] = key;
            edges->values[slot] = s;
            continue;
        }
        uint32_t first = edges->values[slot];
        if (first != none && neighbour[first] == none) {
            neighbour[first] = s;
            neighbour[s] = first;
        } else if (first != none) {
            /* A third triangle: the edge is non-manifold from now on. */
            neighbour[neighbour[first]] = none;
            neighbour[first] = none;
            edges->values[slot] = none;
        }
    }
}

/* Of the neighbour's side, which end (0 or 1) is at the welded point of
 * side s's first end: the two triangles may run along the edge either way. */
static uint32_t matching_end(const sf_mesh *mesh, const uint32_t *point, uint32_t side,
                             uint32_t other)
{
    return point[side_vertex(mesh, other, 0)] == point[side_vertex(mesh, side, 0)] ? 0 : 1;
}

/* A seam: the two triangles give the edge's ends different UVs. Exact
 * comparison, because a vertex split only for its normal copies its UV. */
static bool is_seam(const sf_mesh *mesh, const uint32_t *point, const uint32_t *neighbour,
                    uint32_t side)
{
    uint32_t other = neighbour[side];
    uint32_t match = matching_end(mesh, point, side, other);
    for (uint32_t end = 0; end < 2; end++) {
        const float *mine = mesh->vertices[side_vertex(mesh, side, end)].uv;
        const float *theirs = mesh->vertices[side_vertex(mesh, other, end ^ match)].uv;
        if (mine[0] != theirs[0] || mine[1] != theirs[1])
            return true;
    }
    return false;
}

/* chart[t]: 0 to chart_count - 1, triangles joined across edges that are no
 * seam. by_chart lists the triangles chart after chart, chart c's from
 * chart_start[c] to chart_start[c + 1]. */
typedef struct charts {
    uint32_t *chart, *by_chart, *chart_start;
    uint32_t chart_count;
} charts;

static void free_charts(charts *c)
{
    free(c->chart);
    free(c->by_chart);
    free(c->chart_start);
}

static bool find_charts(const sf_mesh *mesh, const bool *seam, const uint32_t *neighbour,
                        charts *out)
{
    uint32_t n = mesh->triangle_count;
    memset(out, 0, sizeof *out);
    out->chart = malloc(n * sizeof *out->chart);
    out->by_chart = malloc(n * sizeof *out->by_chart);
    out->chart_start = calloc((size_t)n + 1, sizeof *out->chart_start);
    uint32_t *parent = malloc(n * sizeof *parent);
    if (!out->chart || !out->by_chart || !out->chart_start || !parent) {
        free(parent);
        free_charts(out);
        return false;
    }
    for (uint32_t t = 0; t < n; t++)
        parent[t] = t;
    for (uint32_t s = 0; s < 3 * n; s++)
        if (neighbour[s] != none && !seam[s])
            sf_union_find_join(parent, s / 3, neighbour[s] / 3);
    /* Roots are the smallest triangle of their set, so numbering them in
     * triangle order meets each root before its members. */
    for (uint32_t t = 0; t < n; t++) {
        uint32_t root = sf_union_find_root(parent, t);
        out->chart[t] = root == t ? out->chart_count++ : out->chart[root];
    }
    /* Counting sort by chart. */
    for (uint32_t t = 0; t < n; t++)
        out->chart_start[out->chart[t] + 1]++;
    for (uint32_t c = 0; c < out->chart_count; c++)
        out->chart_start[c + 1] += out->chart_start[c];
    memcpy(parent, out->chart_start, out->chart_count * sizeof *parent);
    for (uint32_t t = 0; t < n; t++)
        out->by_chart[parent[out->chart[t]]++] = t;
    free(parent);
    return true;
}

/* --- Unfolding ------------------------------------------------------------ */

/* A gutter triangle: a source triangle, where its corners land in the
 * destination chart's frame, and the seam edge its first ring crossed
 * there (what the width is measured from). */
typedef struct placed {
    uint32_t triangle;
    uint32_t host;        /* a triangle of the destination chart */
    point2 uv[3];
    point2 seed[2];
} placed;

typedef struct gutter_builder {
    const sf_mesh *mesh;
    const uint32_t *point, *neighbour;
    uint32_t *placed_in;  /* per triangle: the last chart it was laid in */
    placed *items;
    size_t count, capacity;
    double width_uv;
} gutter_builder;

/* Lays the triangle across `side` of a triangle whose corners lie at `from`
 * (in the destination chart's frame), if it is new to this chart, not
 * degenerate and the shared edge is within the width of the seed edge.
 * False only when out of memory. */
static bool unfold_across(gutter_builder *b, uint32_t chart, uint32_t host,
                          const point2 from[3], uint32_t side, const point2 seed[2])
{
    uint32_t other = b->neighbour[side];
    if (other == none || b->placed_in[other / 3] == chart)
        return true;
    uint32_t k = side % 3;
    point2 to_a = from[k], to_b = from[(k + 1) % 3], beyond = from[(k + 2) % 3];
    if (segment_distance(to_a, to_b, seed[0], seed[1]) >= b->width_uv)
        return true;
    /* The neighbour's corners at this side's ends, and its third. */
    uint32_t match = matching_end(b->mesh, b->point, side, other);
    uint32_t triangle = other / 3, corner_a = (other % 3 + match) % 3,
             corner_b = (other % 3 + (match ^ 1)) % 3, corner_c = 3 - corner_a - corner_b;
    const uint32_t *corners = b->mesh->indices + 3 * triangle;
    point2 own_a = uv_of(&b->mesh->vertices[corners[corner_a]]);
    point2 own_b = uv_of(&b->mesh->vertices[corners[corner_b]]);
    point2 own_c = uv_of(&b->mesh->vertices[corners[corner_c]]);
    /* The similarity z -> to_a + (z - own_a) * ratio in complex numbers, with
     * ratio = (to_b - to_a) / (own_b - own_a). */
    point2 own_edge = minus(own_b, own_a), to_edge = minus(to_b, to_a);
    double own_length_squared = dot2(own_edge, own_edge);
    if (!(own_length_squared > 0) || !(dot2(to_edge, to_edge) > 0))
        return true;
    point2 ratio = {dot2(to_edge, own_edge) / own_length_squared,
                    cross2(own_edge, to_edge) / own_length_squared};
    point2 w = minus(own_c, own_a);
    point2 to_c = {to_a.u + ratio.u * w.u - ratio.v * w.v, to_a.v + ratio.u * w.v + ratio.v * w.u};
    /* Unfolded, the neighbour lies across the edge from the triangle it came
     * from; when it lands on the same side its chart is mirrored against
     * this one, so mirror it across the edge. */
    double side_from = side_of(to_a, to_b, beyond), side_to = side_of(to_a, to_b, to_c);
    if (!(side_from != 0 && side_to != 0 && isfinite(side_to)))
        return true; /* zero UV area on one side */
    if ((side_from > 0) == (side_to > 0)) {
        point2 offset = minus(to_c, to_a);
        double along = 2 * dot2(offset, to_edge) / dot2(to_edge, to_edge);
        to_c = (point2){to_a.u + along * to_edge.u - offset.u, to_a.v + along * to_edge.v - offset.v};
    }
    double same_place = same_place_fraction * sqrt(own_length_squared);
    if (distance2(to_a, own_a) <= same_place && distance2(to_b, own_b) <= same_place &&
        distance2(to_c, own_c) <= same_place)
        return true;
    if (b->count == b->capacity) {
        size_t capacity = b->capacity ? 2 * b->capacity : 1024;
        placed *items = realloc(b->items, capacity * sizeof *items);
        if (!items)
            return false;
        b->items = items;
        b->capacity = capacity;
    }
    placed *p = &b->items[b->count++];
    p->triangle = triangle;
    p->host = host;
    p->uv[corner_a] = to_a;
    p->uv[corner_b] = to_b;
    p->uv[corner_c] = to_c;
    p->seed[0] = seed[0];
    p->seed[1] = seed[1];
    b->placed_in[triangle] = chart;
    return true;
}

/* Ring 1: across every seam of the chart's own triangles; ring r + 1:
 * across every edge of ring r. */
static bool grow_chart(gutter_builder *b, const charts *c, const bool *seam, uint32_t chart,
                       int max_rings)
{
    size_t ring_start = b->count;
    uint32_t host = c->by_chart[c->chart_start[chart]];
    for (uint32_t i = c->chart_start[chart]; i < c->chart_start[chart + 1]; i++) {
        uint32_t t = c->by_chart[i];
        const uint32_t *corners = b->mesh->indices + 3 * t;
        point2 own[3];
        for (int k = 0; k < 3; k++)
            own[k] = uv_of(&b->mesh->vertices[corners[k]]);
        for (uint32_t k = 0; k < 3; k++) {
            point2 seed[2] = {own[k], own[(k + 1) % 3]};
            if (seam[3 * t + k] && !unfold_across(b, chart, host, own, 3 * t + k, seed))
                return false;
        }
    }
    for (int ring = 2; ring <= max_rings && ring_start < b->count; ring++) {
        size_t ring_end = b->count;
        for (size_t i = ring_start; i < ring_end; i++) {
            placed from = b->items[i]; /* a copy: unfolding may move the array */
            for (uint32_t k = 0; k < 3; k++)
                if (!unfold_across(b, chart, host, from.uv, 3 * from.triangle + k, from.seed))
                    return false;
        }
        ring_start = ring_end;
    }
    return true;
}

static bool write_gutter(const gutter_builder *b, sf_mesh *gutter, uint32_t **host_triangles,
                         sf_error *err)
{
    const sf_mesh *mesh = b->mesh;
    if (b->count > UINT32_MAX / 3)
        return sf_error_set(err, "seam gutter: %zu triangles exceed 2^32 indices", b->count);
    uint32_t vertex_count = (uint32_t)(3 * b->count);
    gutter->fit_scale = mesh->fit_scale;
    memcpy(gutter->fit_centre, mesh->fit_centre, sizeof gutter->fit_centre);
    gutter->metres_per_unit = mesh->metres_per_unit;
    if (!vertex_count)
        return true;
    gutter->vertices = malloc(vertex_count * sizeof *gutter->vertices);
    gutter->indices = malloc(vertex_count * sizeof *gutter->indices);
    uint32_t *hosts = host_triangles ? malloc(b->count * sizeof *hosts) : NULL;
    if (!gutter->vertices || !gutter->indices || (host_triangles && !hosts)) {
        sf_mesh_free(gutter);
        free(hosts);
        return sf_error_set(err, "seam gutter: out of memory for %zu triangles", b->count);
    }
    for (size_t i = 0; hosts && i < b->count; i++)
        hosts[i] = b->items[i].host;
    if (host_triangles)
        *host_triangles = hosts;
    for (size_t i = 0; i < b->count; i++) {
        const placed *p = &b->items[i];
        for (int k = 0; k < 3; k++) {
            sf_vertex *vertex = &gutter->vertices[3 * i + k];
            *vertex = mesh->vertices[mesh->indices[3 * p->triangle + k]];
            vertex->uv[0] = (float)p->uv[k].u;
            vertex->uv[1] = (float)p->uv[k].v;
            gutter->indices[3 * i + k] = (uint32_t)(3 * i + k);
        }
    }
    gutter->vertex_count = vertex_count;
    gutter->triangle_count = (uint32_t)b->count;
    return true;
}

bool sf_mesh_make_seam_gutter(const sf_mesh *mesh, const sf_seam_gutter_desc *desc,
                              sf_mesh *gutter, uint32_t **host_triangles, sf_error *err)
{
    memset(gutter, 0, sizeof *gutter);
    if (host_triangles)
        *host_triangles = NULL;
    double width_uv = desc->width_uv != 0 ? desc->width_uv : default_width_uv;
    int max_rings = desc->max_rings ? desc->max_rings : default_max_rings;
    if (!(width_uv > 0) || !isfinite(width_uv) || max_rings < 0)
        return sf_error_set(err, "seam gutter: width %g UV and %d rings: expected a positive "
                            "width and a ring count of 0 (the default) or more",
                            width_uv, max_rings);
    uint32_t sides = 3 * mesh->triangle_count;
    uint32_t *point = malloc(mesh->vertex_count * sizeof *point);
    uint32_t *neighbour = malloc(sides * sizeof *neighbour);
    bool *seam = malloc(sides * sizeof *seam);
    gutter_builder b = {.mesh = mesh, .point = point, .neighbour = neighbour,
                        .width_uv = width_uv};
    b.placed_in = malloc(mesh->triangle_count * sizeof *b.placed_in);
    /* One map serves the weld and then the edges: clearing pages already
     * touched costs less than faulting in fresh ones, which took most of
     * the time on a virtual machine. */
    sf_key_map map = {0};
    bool have_map = sf_key_map_init(&map, sides > mesh->vertex_count ? sides : mesh->vertex_count);
    charts c = {0};
    bool made = point && neighbour && seam && b.placed_in && have_map &&
                weld_positions(mesh, &map, point);
    if (made) {
        memset(map.keys, 0, map.capacity * sizeof *map.keys);
        pair_sides(mesh, point, &map, neighbour);
        for (uint32_t s = 0; s < sides; s++)
            seam[s] = neighbour[s] != none && is_seam(mesh, point, neighbour, s);
        for (uint32_t t = 0; t < mesh->triangle_count; t++)
            b.placed_in[t] = none;
        made = find_charts(mesh, seam, neighbour, &c);
    }
    sf_key_map_free(&map);
    for (uint32_t chart = 0; made && chart < c.chart_count; chart++)
        made = grow_chart(&b, &c, seam, chart, max_rings);
    free(point);
    free(neighbour);
    free(seam);
    free(b.placed_in);
    free_charts(&c);
    made = made ? write_gutter(&b, gutter, host_triangles, err)
                : sf_error_set(err, "seam gutter: out of memory for %u triangles",
                               mesh->triangle_count);
    free(b.items);
    return made;
}
