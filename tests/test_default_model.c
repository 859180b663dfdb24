/* The built-in models: the creature bust (the default model), the UV sphere
 * and the plane. Checks what the renderer and the texture-space passes rely
 * on: determinism, sound indices and triangles, unit normals and tangents
 * that agree with the winding, closed outward parts, UVs in [0,1] and UV
 * charts that do not overlap. Writes the creature's UV layout as a PGM into
 * the test's temporary directory. */
#include "sf_mesh.h"
#include "test_util.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* The creature's parts: the head, the neck and shoulders, 16 tentacles. */
static const uint32_t creature_parts = 2 + 16;

/* --- Per-mesh checks ------------------------------------------------------ */

static void face_normal(const sf_mesh *mesh, uint32_t triangle, double out[3])
{
    const float *a = mesh->vertices[mesh->indices[3 * triangle]].position;
    const float *b = mesh->vertices[mesh->indices[3 * triangle + 1]].position;
    const float *c = mesh->vertices[mesh->indices[3 * triangle + 2]].position;
    double e1[3], e2[3];
    for (int i = 0; i < 3; i++) {
        e1[i] = (double)b[i] - a[i];
        e2[i] = (double)c[i] - a[i];
    }
    out[0] = e1[1] * e2[2] - e1[2] * e2[1];
    out[1] = e1[2] * e2[0] - e1[0] * e2[2];
    out[2] = e1[0] * e2[1] - e1[1] * e2[0];
}

static double length3(const double v[3]) { return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

/* Indices, triangle areas, UV range, unit normals, tangent frames and
 * winding: what every built-in must satisfy. */
static void check_mesh(const char *name, const sf_mesh *mesh)
{
    CHECK_MSG(mesh->vertex_count > 0 && mesh->triangle_count > 0, "%s is empty", name);
    uint32_t bad_indices = 0, degenerate = 0, wrong_winding = 0;
    double smallest_area = INFINITY;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        bool indices_ok = true;
        for (int k = 0; k < 3; k++)
            indices_ok = indices_ok && mesh->indices[3 * t + k] < mesh->vertex_count;
        if (!indices_ok) {
            bad_indices++;
            continue;
        }
        double normal[3];
        face_normal(mesh, t, normal);
        double area = 0.5 * length3(normal);
        smallest_area = fmin(smallest_area, area);
        /* 1e-10 square units: a triangle 10 micrometres across at head
         * scale, far below any the generators mean to make. */
        degenerate += !(area > 1e-10);
        double along = 0;
        for (int k = 0; k < 3; k++) {
            const float *n = mesh->vertices[mesh->indices[3 * t + k]].normal;
            along += normal[0] * n[0] + normal[1] * n[1] + normal[2] * n[2];
        }
        wrong_winding += !(along > 0);
    }
    CHECK_MSG(bad_indices == 0, "%s: %u triangles index past %u vertices", name, bad_indices,
              mesh->vertex_count);
    CHECK_MSG(degenerate == 0, "%s: %u degenerate triangles (smallest area %g)", name,
              degenerate, smallest_area);
    CHECK_MSG(wrong_winding <= mesh->triangle_count / 1000,
              "%s: %u of %u triangles wound against their vertex normals", name,
              wrong_winding, mesh->triangle_count);

    uint32_t uv_outside = 0, normal_not_unit = 0, tangent_not_unit = 0;
    uint32_t tangent_not_orthogonal = 0, bad_handedness = 0;
    for (uint32_t i = 0; i < mesh->vertex_count; i++) {
        const sf_vertex *v = &mesh->vertices[i];
        uv_outside += !(v->uv[0] >= 0 && v->uv[0] <= 1 && v->uv[1] >= 0 && v->uv[1] <= 1);
        double n[3] = {v->normal[0], v->normal[1], v->normal[2]};
        double t[3] = {v->tangent[0], v->tangent[1], v->tangent[2]};
        normal_not_unit += !(fabs(length3(n) - 1) <= 1e-4);
        tangent_not_unit += !(fabs(length3(t) - 1) <= 1e-3);
        tangent_not_orthogonal += !(fabs(n[0] * t[0] + n[1] * t[1] + n[2] * t[2]) <= 1e-3);
        bad_handedness += !(v->tangent[3] == 1.0f || v->tangent[3] == -1.0f);
    }
    CHECK_MSG(uv_outside == 0, "%s: %u vertices with UVs outside [0,1]", name, uv_outside);
    CHECK_MSG(normal_not_unit == 0, "%s: %u normals not unit length", name, normal_not_unit);
    CHECK_MSG(tangent_not_unit == 0, "%s: %u tangents not unit length", name, tangent_not_unit);
    CHECK_MSG(tangent_not_orthogonal == 0, "%s: %u tangents not orthogonal to the normal",
              name, tangent_not_orthogonal);
    CHECK_MSG(bad_handedness == 0, "%s: %u tangents with w not +-1", name, bad_handedness);
}

/* --- Parts: connected components of triangles through shared vertices ---- */

static uint32_t find_root(uint32_t *parent, uint32_t i)
{
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

/* Writes each triangle's part (numbered in order of first appearance) and
 * returns how many parts there are. */
static uint32_t find_parts(const sf_mesh *mesh, uint32_t *triangle_part)
{
    uint32_t *parent = malloc(mesh->vertex_count * sizeof *parent);
    uint32_t *number = malloc(mesh->vertex_count * sizeof *number);
    for (uint32_t i = 0; i < mesh->vertex_count; i++) {
        parent[i] = i;
        number[i] = UINT32_MAX;
    }
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        uint32_t a = find_root(parent, mesh->indices[3 * t]);
        for (int k = 1; k < 3; k++) {
            uint32_t b = find_root(parent, mesh->indices[3 * t + k]);
            if (a != b)
                parent[b] = a;
        }
    }
    uint32_t parts = 0;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        uint32_t root = find_root(parent, mesh->indices[3 * t]);
        if (number[root] == UINT32_MAX)
            number[root] = parts++;
        triangle_part[t] = number[root];
    }
    free(parent);
    free(number);
    return parts;
}

/* Every part is closed, so its signed volume (sum over triangles of
 * a . (b x c) / 6) is positive exactly when its faces point outward. */
static void check_parts_outward(const char *name, const sf_mesh *mesh,
                                const uint32_t *triangle_part, uint32_t parts)
{
    double *volume = calloc(parts, sizeof *volume);
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        const float *a = mesh->vertices[mesh->indices[3 * t]].position;
        const float *b = mesh->vertices[mesh->indices[3 * t + 1]].position;
        const float *c = mesh->vertices[mesh->indices[3 * t + 2]].position;
        volume[triangle_part[t]] +=
            (a[0] * ((double)b[1] * c[2] - (double)b[2] * c[1]) +
             a[1] * ((double)b[2] * c[0] - (double)b[0] * c[2]) +
             a[2] * ((double)b[0] * c[1] - (double)b[1] * c[0])) / 6;
    }
    for (uint32_t p = 0; p < parts; p++)
        CHECK_MSG(volume[p] > 0, "%s: part %u has volume %g: faces point inward", name, p,
                  volume[p]);
    free(volume);
}

/* --- UV coverage ---------------------------------------------------------- */

typedef struct coverage {
    int size;                /* texels per side */
    uint8_t *count;          /* triangles covering each texel (saturating) */
    int32_t *part;           /* the first part covering it, -1 none */
    uint64_t covered, multiple, mixed;
} coverage;

/* Rasterises every UV triangle at texel centres. Positions are snapped to
 * 1/256 texel and edge functions are exact integers with a top-left rule,
 * so a texel centre on an edge shared by two triangles belongs to exactly
 * one of them: a chart without folds or overlaps covers no texel twice. */
static coverage rasterise_uvs(const sf_mesh *mesh, const uint32_t *triangle_part, int size)
{
    coverage c = {size, calloc((size_t)size * size, 1),
                  malloc((size_t)size * size * sizeof(int32_t)), 0, 0, 0};
    for (size_t i = 0; i < (size_t)size * size; i++)
        c.part[i] = -1;
    const int64_t subtexels = 256;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        int64_t x[3], y[3];
        for (int k = 0; k < 3; k++) {
            const float *uv = mesh->vertices[mesh->indices[3 * t + k]].uv;
            x[k] = llround((double)uv[0] * size * subtexels);
            y[k] = llround((double)uv[1] * size * subtexels);
        }
        int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
        if (area == 0)
            continue;
        if (area < 0) { /* mirrored chart: make it counter-clockwise */
            int64_t swap_x = x[1], swap_y = y[1];
            x[1] = x[2], y[1] = y[2], x[2] = swap_x, y[2] = swap_y;
        }
        int64_t low_x = x[0], high_x = x[0], low_y = y[0], high_y = y[0];
        for (int k = 1; k < 3; k++) {
            low_x = x[k] < low_x ? x[k] : low_x, high_x = x[k] > high_x ? x[k] : high_x;
            low_y = y[k] < low_y ? y[k] : low_y, high_y = y[k] > high_y ? y[k] : high_y;
        }
        int first_column = (int)(low_x / subtexels), last_column = (int)(high_x / subtexels);
        int first_row = (int)(low_y / subtexels), last_row = (int)(high_y / subtexels);
        last_column = last_column < size ? last_column : size - 1;
        last_row = last_row < size ? last_row : size - 1;
        for (int row = first_row; row <= last_row; row++) {
            for (int column = first_column; column <= last_column; column++) {
                int64_t px = column * subtexels + subtexels / 2;
                int64_t py = row * subtexels + subtexels / 2;
                bool inside = true;
                for (int e = 0; e < 3 && inside; e++) {
                    int64_t ax = x[e], ay = y[e], bx = x[(e + 1) % 3], by = y[(e + 1) % 3];
                    int64_t edge = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
                    /* Counter-clockwise with v up: a left edge runs down, a
                     * top edge runs toward -u. */
                    bool top_left = by < ay || (by == ay && bx < ax);
                    inside = edge > 0 || (edge == 0 && top_left);
                }
                if (!inside)
                    continue;
                size_t texel = (size_t)row * size + column;
                int32_t part = (int32_t)triangle_part[t];
                c.covered += c.count[texel] == 0;
                c.multiple += c.count[texel] == 1;
                if (c.count[texel] < 255)
                    c.count[texel]++;
                if (c.part[texel] < 0)
                    c.part[texel] = part;
                else if (c.part[texel] != part && c.part[texel] < INT32_MAX) {
                    c.mixed++;
                    c.part[texel] = INT32_MAX; /* counted once */
                }
            }
        }
    }
    return c;
}

static void free_coverage(coverage *c)
{
    free(c->count);
    free(c->part);
}

/* Grey per part, white where texels are covered twice, black where empty;
 * top row = v = 1. */
static void write_uv_layout(const coverage *c, const char *path)
{
    FILE *file = fopen(path, "wb");
    if (!file)
        return;
    fprintf(file, "P5\n%d %d\n255\n", c->size, c->size);
    for (int row = c->size - 1; row >= 0; row--) {
        for (int column = 0; column < c->size; column++) {
            size_t texel = (size_t)row * c->size + column;
            int grey = c->count[texel] == 0 ? 0 : c->count[texel] > 1 ? 255
                                                 : 60 + (c->part[texel] * 37) % 160;
            fputc(grey, file);
        }
    }
    fclose(file);
}

/* --- The creature --------------------------------------------------------- */

static double seconds_to_build(const sf_creature_desc *desc, sf_mesh *out, sf_error *err,
                               bool *made)
{
    clock_t start = clock();
    *made = sf_mesh_make_creature(desc, out, err);
    return (double)(clock() - start) / CLOCKS_PER_SEC;
}

/* Leaves garbage in freed heap memory and in the stack below this frame,
 * so a build that reads memory it did not write gives different bytes the
 * second time. */
static void dirty_memory(size_t heap_size)
{
    for (int round = 0; round < 4; round++) {
        unsigned char *block = malloc(heap_size);
        if (!block)
            return;
        memset(block, 0xA5 + round, heap_size);
        free(block);
        heap_size /= 2;
    }
    volatile unsigned char stack[256 * 1024];
    for (size_t i = 0; i < sizeof stack; i++)
        stack[i] = (unsigned char)(0x5A ^ i);
}

static void test_creature_determinism(const sf_mesh *first)
{
    dirty_memory((size_t)first->vertex_count * sizeof(sf_vertex) * 2);
    sf_mesh second;
    sf_error err = {0};
    bool made;
    seconds_to_build(&(sf_creature_desc){0}, &second, &err, &made);
    CHECK_MSG(made, "second build: %s", err.message);
    if (!made)
        return;
    CHECK(second.vertex_count == first->vertex_count);
    CHECK(second.triangle_count == first->triangle_count);
    if (second.vertex_count == first->vertex_count &&
        second.triangle_count == first->triangle_count) {
        CHECK(memcmp(second.vertices, first->vertices,
                     first->vertex_count * sizeof *first->vertices) == 0);
        CHECK(memcmp(second.indices, first->indices,
                     first->triangle_count * 3 * sizeof *first->indices) == 0);
    }
    CHECK(sf_mesh_hash(&second) == sf_mesh_hash(first));
    sf_mesh_free(&second);

    /* Detail 2 is the default spelled out. */
    sf_mesh explicit_default;
    CHECK(sf_mesh_make_creature(&(sf_creature_desc){2}, &explicit_default, &err));
    CHECK(sf_mesh_hash(&explicit_default) == sf_mesh_hash(first));
    sf_mesh_free(&explicit_default);
}

/* The head is the part holding the highest vertex: 1.2 units, 0.25 m. */
static void check_creature_scale(const sf_mesh *mesh, const uint32_t *triangle_part)
{
    uint32_t top = 0;
    for (uint32_t i = 1; i < mesh->vertex_count; i++)
        if (mesh->vertices[i].position[1] > mesh->vertices[top].position[1])
            top = i;
    uint32_t head = UINT32_MAX;
    for (uint32_t t = 0; t < mesh->triangle_count && head == UINT32_MAX; t++)
        for (int k = 0; k < 3; k++)
            if (mesh->indices[3 * t + k] == top)
                head = triangle_part[t];
    float low = INFINITY, high = -INFINITY;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        if (triangle_part[t] != head)
            continue;
        for (int k = 0; k < 3; k++) {
            float y = mesh->vertices[mesh->indices[3 * t + k]].position[1];
            low = fminf(low, y), high = fmaxf(high, y);
        }
    }
    printf("creature: head %.3f units tall (%.3f m)\n", high - low,
           (high - low) * mesh->metres_per_unit);
    CHECK_NEAR(high - low, 1.2, 0.1);
    CHECK_NEAR((high - low) * mesh->metres_per_unit, 0.25, 0.02);
    double farthest = 0;
    for (uint32_t i = 0; i < mesh->vertex_count; i++) {
        const float *p = mesh->vertices[i].position;
        double d[3] = {p[0], p[1], p[2]};
        farthest = fmax(farthest, length3(d));
    }
    printf("creature: farthest vertex %.3f units from the origin\n", farthest);
    CHECK(farthest < 1.2);
    CHECK(mesh->fit_scale == 1.0f);
    CHECK(mesh->fit_centre[0] == 0 && mesh->fit_centre[1] == 0 && mesh->fit_centre[2] == 0);
}

static void test_creature(void)
{
    sf_mesh mesh;
    sf_error err = {0};
    bool made;
    double seconds = seconds_to_build(&(sf_creature_desc){0}, &mesh, &err, &made);
    CHECK_MSG(made, "%s", err.message);
    if (!made)
        return;
    printf("creature: %u vertices, %u triangles, built in %.1f ms\n", mesh.vertex_count,
           mesh.triangle_count, seconds * 1e3);
    CHECK(mesh.triangle_count >= 60000);
    check_mesh("creature", &mesh);

    uint32_t *triangle_part = malloc(mesh.triangle_count * sizeof *triangle_part);
    uint32_t parts = find_parts(&mesh, triangle_part);
    uint32_t charts = sf_mesh_count_uv_charts(&mesh);
    printf("creature: %u parts, %u UV charts\n", parts, charts);
    CHECK(parts == creature_parts);
    CHECK(charts == creature_parts);
    check_parts_outward("creature", &mesh, triangle_part, parts);
    check_creature_scale(&mesh, triangle_part);

    coverage c = rasterise_uvs(&mesh, triangle_part, 2048);
    printf("creature: UVs cover %.1f%% of a 2048^2 atlas; %llu texels twice, %llu by two "
           "parts\n", 100.0 * c.covered / (2048.0 * 2048.0), (unsigned long long)c.multiple,
           (unsigned long long)c.mixed);
    /* Only a fold or overlap inside a chart covers a texel twice (see
     * rasterise_uvs); the tolerance leaves room for slivers whose orientation
     * the 1/256-texel snapping flips. Charts of two parts never meet. */
    CHECK(c.multiple * 2000 < c.covered);
    CHECK(c.mixed == 0);
    CHECK(c.covered > 2048u * 2048u / 2); /* the packing wastes under half */
    char path[4200];
    snprintf(path, sizeof path, "%s/uv_layout.pgm", sf_test_tmpdir("test_default_model"));
    write_uv_layout(&c, path);
    free_coverage(&c);
    free(triangle_part);

    test_creature_determinism(&mesh);
    sf_mesh_free(&mesh);
}

static void test_creature_detail(void)
{
    sf_mesh mesh;
    sf_error err = {0};
    CHECK(sf_mesh_make_creature(&(sf_creature_desc){1}, &mesh, &err));
    printf("creature detail 1: %u triangles\n", mesh.triangle_count);
    CHECK(mesh.triangle_count > 15000 && mesh.triangle_count < 40000);
    check_mesh("creature detail 1", &mesh);
    CHECK(sf_mesh_count_uv_charts(&mesh) == creature_parts);
    sf_mesh_free(&mesh);
    CHECK(!sf_mesh_make_creature(&(sf_creature_desc){-1}, &mesh, &err));
    CHECK(strstr(err.message, "detail") != NULL);
    CHECK(mesh.vertices == NULL && mesh.indices == NULL);
    CHECK(!sf_mesh_make_creature(&(sf_creature_desc){9}, &mesh, &err));
}

/* --- The sphere and the plane --------------------------------------------- */

/* A single chart filling the fraction `filled` of [0,1]^2, covered once. */
static void check_square_chart(const char *name, const sf_mesh *mesh, double filled)
{
    uint32_t *triangle_part = calloc(mesh->triangle_count, sizeof *triangle_part);
    coverage c = rasterise_uvs(mesh, triangle_part, 256);
    CHECK_MSG(fabs(c.covered / (256.0 * 256.0) - filled) < 0.005,
              "%s: UVs cover %llu of %d texels, expected %.1f%%", name,
              (unsigned long long)c.covered, 256 * 256, 100 * filled);
    CHECK_MSG(c.multiple == 0, "%s: %llu texels covered twice", name,
              (unsigned long long)c.multiple);
    CHECK(sf_mesh_count_uv_charts(mesh) == 1);
    free_coverage(&c);
    free(triangle_part);
}

static void check_sphere(const sf_sphere_desc *desc, float radius, int segments, int rings)
{
    sf_mesh mesh;
    sf_error err = {0};
    bool made = sf_mesh_make_sphere(desc, &mesh, &err);
    CHECK_MSG(made, "%s", err.message);
    if (!made)
        return;
    CHECK(mesh.vertex_count == (uint32_t)(2 * segments + (rings - 1) * (segments + 1)));
    CHECK(mesh.triangle_count == (uint32_t)(2 * segments * (rings - 1)));
    check_mesh("sphere", &mesh);
    /* The pole bands are saw-toothed: a pole vertex per segment, at its
     * middle, covers half of each band (a full band would need triangles
     * with two corners at the pole, of zero area). */
    check_square_chart("sphere", &mesh, 1 - 1.0 / rings);
    uint32_t off_radius = 0, not_outward = 0, tangent_not_east = 0;
    for (uint32_t i = 0; i < mesh.vertex_count; i++) {
        const sf_vertex *v = &mesh.vertices[i];
        double p[3] = {v->position[0], v->position[1], v->position[2]};
        off_radius += !(fabs(length3(p) - radius) <= 1e-5 * radius);
        double along = 0;
        for (int k = 0; k < 3; k++)
            along += v->normal[k] * p[k] / radius;
        not_outward += !(along > 1 - 1e-5);
        /* Off the poles the tangent points along increasing longitude (u),
         * within half a segment's turn (a seam vertex sees one side only). */
        double east[3] = {p[2], 0, -p[0]};
        double east_length = length3(east);
        if (east_length > 0.05 * radius) {
            double dot = (v->tangent[0] * east[0] + v->tangent[2] * east[2]) / east_length;
            tangent_not_east += !(dot > cos(3.14159265 / segments) - 1e-3 &&
                                  v->tangent[3] == 1.0f);
        }
    }
    CHECK_MSG(off_radius == 0, "sphere: %u vertices off the radius", off_radius);
    CHECK_MSG(not_outward == 0, "sphere: %u normals not radial", not_outward);
    CHECK_MSG(tangent_not_east == 0, "sphere: %u tangents not along u", tangent_not_east);
    sf_mesh_free(&mesh);
}

static void test_sphere(void)
{
    check_sphere(&(sf_sphere_desc){0}, 1, 64, 32);
    check_sphere(&(sf_sphere_desc){2.5f, 7, 3}, 2.5f, 7, 3);
    sf_mesh mesh;
    sf_error err = {0};
    CHECK(!sf_mesh_make_sphere(&(sf_sphere_desc){1, 2, 8}, &mesh, &err));
    CHECK(strstr(err.message, "segments") != NULL);
    CHECK(!sf_mesh_make_sphere(&(sf_sphere_desc){-1, 0, 0}, &mesh, &err));
}

static void test_plane(void)
{
    sf_mesh mesh;
    sf_error err = {0};
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){3, 4}, &mesh, &err));
    CHECK(mesh.vertex_count == 25 && mesh.triangle_count == 32);
    check_mesh("plane", &mesh);
    check_square_chart("plane", &mesh, 1);
    sf_mesh_bounds bounds = sf_mesh_compute_bounds(&mesh);
    CHECK_NEAR(bounds.min[0], -1.5, 1e-6);
    CHECK_NEAR(bounds.max[2], 1.5, 1e-6);
    for (uint32_t i = 0; i < mesh.vertex_count; i++) {
        const sf_vertex *v = &mesh.vertices[i];
        CHECK(v->position[1] == 0);
        CHECK(v->normal[0] == 0 && v->normal[1] == 1 && v->normal[2] == 0);
        CHECK_NEAR(v->tangent[0], 1, 1e-6);
        CHECK(v->tangent[3] == 1.0f);
    }
    sf_mesh_free(&mesh);
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){0}, &mesh, &err));
    CHECK(mesh.triangle_count == 2);
    check_mesh("default plane", &mesh);
    sf_mesh_free(&mesh);
    CHECK(!sf_mesh_make_plane(&(sf_plane_desc){1, -3}, &mesh, &err));
}

static void test_builtin_names(void)
{
    CHECK(sf_mesh_is_builtin_name("creature"));
    CHECK(sf_mesh_is_builtin_name("sphere"));
    CHECK(sf_mesh_is_builtin_name("plane"));
    CHECK(!sf_mesh_is_builtin_name("Creature"));
    CHECK(!sf_mesh_is_builtin_name("sphere.obj"));
    CHECK(!sf_mesh_is_builtin_name(""));
    CHECK(!sf_mesh_is_builtin_name(NULL));
}

int main(void)
{
    test_creature();
    test_creature_detail();
    test_sphere();
    test_plane();
    test_builtin_names();
    return sf_test_finish("test_default_model");
}
