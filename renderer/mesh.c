/* Mesh operations shared by every source: subdivision, fitting, bounds, UV
 * charts and hashing; and sf_mesh_open, which picks a built-in or a file. */
#include "mesh_internal.h"
#include "sf_mesh.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void sf_mesh_free(sf_mesh *mesh)
{
    free(mesh->vertices);
    free(mesh->indices);
    memset(mesh, 0, sizeof *mesh);
}

bool sf_mesh_open(const sf_mesh_load_desc *desc, sf_mesh *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    const char *name = desc->path ? desc->path : "creature";
    bool made;
    if (strcmp(name, "creature") == 0)
        made = sf_mesh_make_creature(&(sf_creature_desc){0}, out, err);
    else if (strcmp(name, "sphere") == 0)
        made = sf_mesh_make_sphere(&(sf_sphere_desc){0}, out, err);
    else if (strcmp(name, "plane") == 0)
        made = sf_mesh_make_plane(&(sf_plane_desc){0}, out, err);
    else
        made = sf_mesh_load(desc, out, err);
    if (!made)
        return false;
    if (!sf_mesh_check(out, err)) {
        sf_mesh_free(out);
        return sf_error_prefix(err, "%s", name);
    }
    if (desc->unit_mm > 0)
        out->metres_per_unit = desc->unit_mm / 1000.0f;
    if (desc->subdivide && !sf_mesh_subdivide(out, desc->subdivide, err)) {
        sf_mesh_free(out);
        return sf_error_prefix(err, "%s", name);
    }
    if (!desc->no_fit)
        sf_mesh_fit_unit_sphere(out);
    return true;
}

static bool all_finite(const float *values, int count)
{
    for (int i = 0; i < count; i++)
        if (!isfinite(values[i]))
            return false;
    return true;
}

bool sf_mesh_check(const sf_mesh *mesh, sf_error *err)
{
    if (!mesh->triangle_count)
        return sf_error_set(err, "no triangles");
    for (uint32_t i = 0; i < 3 * mesh->triangle_count; i++)
        if (mesh->indices[i] >= mesh->vertex_count)
            return sf_error_set(err, "triangle %u indexes vertex %u of %u", i / 3,
                                mesh->indices[i], mesh->vertex_count);
    uint32_t bad = 0;
    for (uint32_t i = 0; i < mesh->vertex_count; i++) {
        const sf_vertex *v = &mesh->vertices[i];
        bad += !all_finite(v->position, 3) || !all_finite(v->normal, 3) ||
               !all_finite(v->tangent, 4) || !all_finite(v->uv, 2);
    }
    if (bad)
        return sf_error_set(err, "%u of %u vertices have NaN or infinite values", bad,
                            mesh->vertex_count);
    return true;
}

sf_mesh_bounds sf_mesh_compute_bounds(const sf_mesh *mesh)
{
    sf_mesh_bounds bounds;
    memset(&bounds, 0, sizeof bounds);
    if (!mesh->vertex_count)
        return bounds;
    for (int axis = 0; axis < 3; axis++)
        bounds.min[axis] = bounds.max[axis] = mesh->vertices[0].position[axis];
    for (uint32_t i = 1; i < mesh->vertex_count; i++) {
        for (int axis = 0; axis < 3; axis++) {
            float value = mesh->vertices[i].position[axis];
            bounds.min[axis] = fminf(bounds.min[axis], value);
            bounds.max[axis] = fmaxf(bounds.max[axis], value);
        }
    }
    for (int axis = 0; axis < 3; axis++)
        bounds.centre[axis] = 0.5f * (bounds.min[axis] + bounds.max[axis]);
    double radius_squared = 0;
    for (uint32_t i = 0; i < mesh->vertex_count; i++) {
        double distance_squared = 0;
        for (int axis = 0; axis < 3; axis++) {
            double d = mesh->vertices[i].position[axis] - bounds.centre[axis];
            distance_squared += d * d;
        }
        if (distance_squared > radius_squared)
            radius_squared = distance_squared;
    }
    bounds.radius = (float)sqrt(radius_squared);
    return bounds;
}

float sf_mesh_mm_per_unit(const sf_mesh *mesh)
{
    return 1000.0f * mesh->metres_per_unit / mesh->fit_scale;
}

void sf_mesh_fit_unit_sphere(sf_mesh *mesh)
{
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(mesh);
    if (bounds.radius <= 0)
        return;
    float scale = 1.0f / bounds.radius;
    for (uint32_t i = 0; i < mesh->vertex_count; i++)
        for (int axis = 0; axis < 3; axis++)
            mesh->vertices[i].position[axis] =
                (mesh->vertices[i].position[axis] - bounds.centre[axis]) * scale;
    /* Compose with an earlier fit so the record always maps file units. */
    for (int axis = 0; axis < 3; axis++)
        mesh->fit_centre[axis] += bounds.centre[axis] / mesh->fit_scale;
    mesh->fit_scale *= scale;
}

/* --- Key map (mesh_internal.h) and subdivision ---------------------------- */

bool sf_key_map_init(sf_key_map *map, uint64_t count)
{
    map->capacity = 16;
    while (map->capacity < 2 * count)
        map->capacity <<= 1;
    map->keys = calloc(map->capacity, sizeof *map->keys);
    map->values = malloc(map->capacity * sizeof *map->values);
    if (map->keys && map->values)
        return true;
    sf_key_map_free(map);
    return false;
}

size_t sf_key_map_slot(const sf_key_map *map, uint64_t key)
{
    /* splitmix64's finaliser: every bit of the key reaches the low bits the
     * mask keeps (a bare multiply leaves the low bits blind to a key's high
     * half, where edge and cell keys keep one of their coordinates). */
    uint64_t hash = (key ^ key >> 30) * 0xbf58476d1ce4e5b9ull;
    hash = (hash ^ hash >> 27) * 0x94d049bb133111ebull;
    size_t slot = (size_t)(hash ^ hash >> 31) & (map->capacity - 1);
    while (map->keys[slot] && map->keys[slot] != key)
        slot = (slot + 1) & (map->capacity - 1);
    return slot;
}

void sf_key_map_free(sf_key_map *map)
{
    free(map->keys);
    free(map->values);
    memset(map, 0, sizeof *map);
}

uint64_t sf_edge_key(uint32_t a, uint32_t b)
{
    uint32_t low = a < b ? a : b, high = a < b ? b : a;
    return ((uint64_t)low << 32 | high) + 1;
}

static void normalise3(float v[3])
{
    float length = sqrtf(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (length > 0)
        for (int i = 0; i < 3; i++)
            v[i] /= length;
}

static sf_vertex midpoint(const sf_vertex *a, const sf_vertex *b)
{
    sf_vertex m;
    for (int i = 0; i < 3; i++) {
        m.position[i] = 0.5f * (a->position[i] + b->position[i]);
        m.normal[i] = 0.5f * (a->normal[i] + b->normal[i]);
        m.tangent[i] = 0.5f * (a->tangent[i] + b->tangent[i]);
    }
    m.tangent[3] = a->tangent[3];
    m.uv[0] = 0.5f * (a->uv[0] + b->uv[0]);
    m.uv[1] = 0.5f * (a->uv[1] + b->uv[1]);
    normalise3(m.normal);
    /* Keep the tangent orthogonal to the new normal (Gram-Schmidt). */
    float along = m.tangent[0] * m.normal[0] + m.tangent[1] * m.normal[1] +
                  m.tangent[2] * m.normal[2];
    for (int i = 0; i < 3; i++)
        m.tangent[i] -= along * m.normal[i];
    normalise3(m.tangent);
    return m;
}

static bool subdivide_once(sf_mesh *mesh, sf_error *err)
{
    uint64_t triangles = mesh->triangle_count;
    uint64_t max_vertices = mesh->vertex_count + 3 * triangles;
    if (triangles * 4 > UINT32_MAX / 3 || max_vertices > UINT32_MAX)
        return sf_error_set(err, "subdivision would exceed 2^32 indices");
    sf_key_map map = {0};
    bool have_map = sf_key_map_init(&map, 3 * triangles);
    sf_vertex *vertices = malloc(max_vertices * sizeof *vertices);
    uint32_t *indices = malloc(triangles * 12 * sizeof *indices);
    if (!have_map || !vertices || !indices) {
        sf_key_map_free(&map), free(vertices), free(indices);
        return sf_error_set(err, "out of memory subdividing %llu triangles",
                            (unsigned long long)triangles);
    }
    memcpy(vertices, mesh->vertices, mesh->vertex_count * sizeof *vertices);
    uint32_t vertex_count = mesh->vertex_count;
    for (uint64_t t = 0; t < triangles; t++) {
        const uint32_t *corner = mesh->indices + 3 * t;
        uint32_t middle[3];
        for (int e = 0; e < 3; e++) {
            uint32_t a = corner[e], b = corner[(e + 1) % 3];
            uint64_t key = sf_edge_key(a, b);
            size_t slot = sf_key_map_slot(&map, key);
            if (!map.keys[slot]) {
                map.keys[slot] = key;
                map.values[slot] = vertex_count;
                vertices[vertex_count++] = midpoint(&vertices[a], &vertices[b]);
            }
            middle[e] = map.values[slot];
        }
        /* Three corner triangles and the middle one, all keeping the
         * original winding. */
        uint32_t *out = indices + 12 * t;
        const uint32_t split[12] = {
            corner[0], middle[0], middle[2], middle[0], corner[1], middle[1],
            middle[2], middle[1], corner[2], middle[0], middle[1], middle[2],
        };
        memcpy(out, split, sizeof split);
    }
    sf_key_map_free(&map);
    free(mesh->vertices);
    free(mesh->indices);
    sf_vertex *shrunk = realloc(vertices, vertex_count * sizeof *vertices);
    mesh->vertices = shrunk ? shrunk : vertices;
    mesh->vertex_count = vertex_count;
    mesh->indices = indices;
    mesh->triangle_count *= 4;
    return true;
}

bool sf_mesh_subdivide(sf_mesh *mesh, int rounds, sf_error *err)
{
    for (int i = 0; i < rounds; i++)
        if (!subdivide_once(mesh, err))
            return false;
    return true;
}

/* --- Union-find (mesh_internal.h) and UV charts -------------------------- */

uint32_t sf_union_find_root(uint32_t *parent, uint32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]]; /* path halving */
        i = parent[i];
    }
    return i;
}

void sf_union_find_join(uint32_t *parent, uint32_t a, uint32_t b)
{
    a = sf_union_find_root(parent, a);
    b = sf_union_find_root(parent, b);
    if (a != b)
        parent[a < b ? b : a] = a < b ? a : b;
}

static const sf_mesh *sort_mesh; /* qsort has no context argument */

/* Orders vertices by position and UV, so coincident ones sit together. */
static int compare_position_uv(const void *left, const void *right)
{
    const sf_vertex *a = &sort_mesh->vertices[*(const uint32_t *)left];
    const sf_vertex *b = &sort_mesh->vertices[*(const uint32_t *)right];
    int order = memcmp(a->position, b->position, sizeof a->position);
    return order ? order : memcmp(a->uv, b->uv, sizeof a->uv);
}

uint32_t sf_mesh_uv_chart_ids(const sf_mesh *mesh, uint32_t *chart_of_triangle)
{
    uint32_t n = mesh->vertex_count;
    uint32_t *parent = malloc(n * sizeof *parent);
    uint32_t *order = malloc(n * sizeof *order);
    if (!parent || !order) {
        free(parent);
        free(order);
        return 0;
    }
    for (uint32_t i = 0; i < n; i++)
        parent[i] = order[i] = i;
    /* Vertices split only for their normals (same position and UV) belong to
     * the same chart. */
    sort_mesh = mesh;
    qsort(order, n, sizeof *order, compare_position_uv);
    for (uint32_t i = 1; i < n; i++)
        if (compare_position_uv(&order[i - 1], &order[i]) == 0)
            sf_union_find_join(parent, order[i - 1], order[i]);
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        sf_union_find_join(parent, mesh->indices[3 * t], mesh->indices[3 * t + 1]);
        sf_union_find_join(parent, mesh->indices[3 * t], mesh->indices[3 * t + 2]);
    }
    /* Number the roots that some triangle uses (stray vertices are no
     * chart), in the order of the triangles; order[root] = id + 1. */
    uint32_t charts = 0;
    memset(order, 0, n * sizeof *order);
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        uint32_t root = sf_union_find_root(parent, mesh->indices[3 * t]);
        if (!order[root])
            order[root] = ++charts;
        if (chart_of_triangle)
            chart_of_triangle[t] = order[root] - 1;
    }
    free(parent);
    free(order);
    return charts;
}

uint32_t sf_mesh_count_uv_charts(const sf_mesh *mesh)
{
    return sf_mesh_uv_chart_ids(mesh, NULL);
}

uint64_t sf_mesh_hash(const sf_mesh *mesh)
{
    uint64_t hash = 0xcbf29ce484222325ull;
    const unsigned char *bytes = (const unsigned char *)mesh->vertices;
    size_t size = (size_t)mesh->vertex_count * sizeof *mesh->vertices;
    for (size_t i = 0; i < size; i++)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    bytes = (const unsigned char *)mesh->indices;
    size = (size_t)mesh->triangle_count * 3 * sizeof *mesh->indices;
    for (size_t i = 0; i < size; i++)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}
