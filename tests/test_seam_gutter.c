/* The seam gutter (sf_mesh_make_seam_gutter): on the UV sphere it continues
 * the sphere's own parameterisation across the u = 0 / u = 1 meridian; the
 * plane has none; a mirrored chart is unfolded mirrored back, and nothing
 * crosses a non-manifold edge; on the creature and the head scan it exists, is finite
 * and stays next to the charts. A CPU rasterisation checks what the
 * renderer relies on: texels just outside a seam are empty without the
 * gutter and covered with it. Prints the build time of each gutter. */
#include "sf_mesh.h"
#include "test_util.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const double pi = 3.14159265358979323846;

static double seconds_now(void)
{
    struct timespec now;
    clock_gettime(CLOCK_MONOTONIC, &now);
    return (double)now.tv_sec + 1e-9 * (double)now.tv_nsec;
}

/* Makes the gutter, checks it succeeded and prints how long it took. */
static sf_mesh make_gutter(const char *name, const sf_mesh *mesh, sf_seam_gutter_desc desc)
{
    sf_mesh gutter;
    sf_error err = {0};
    double start = seconds_now();
    bool made = sf_mesh_make_seam_gutter(mesh, &desc, &gutter, NULL, &err);
    double elapsed = seconds_now() - start;
    CHECK_MSG(made, "%s: %s", name, err.message);
    printf("%s: %u triangles, gutter of %u triangles in %.1f ms\n", name, mesh->triangle_count,
           gutter.triangle_count, 1e3 * elapsed);
    return gutter;
}

/* Every value of every gutter vertex is finite; 3 vertices a triangle. */
static void check_finite(const char *name, const sf_mesh *gutter)
{
    uint32_t not_finite = 0;
    for (uint32_t i = 0; i < gutter->vertex_count; i++) {
        const sf_vertex *v = &gutter->vertices[i];
        const float *values = &v->position[0];
        for (size_t k = 0; k < sizeof *v / sizeof(float); k++)
            not_finite += !isfinite(values[k]);
    }
    CHECK_MSG(not_finite == 0, "%s: %u gutter values not finite", name, not_finite);
    CHECK(gutter->vertex_count == 3 * gutter->triangle_count);
}

/* --- Pieces: triangles joined through shared vertices ------------------- */

static uint32_t find_root(uint32_t *parent, uint32_t i)
{
    while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
    return i;
}

typedef struct box {
    double min[2], max[2];
} box;

/* The UV bounding box of every piece of triangles joined through shared
 * vertex indices, numbered in the order of their first triangles; returns
 * how many, boxes allocated here. Vertices are split at seams, so a piece
 * is a UV chart (every built-in part) or a part of one (where a file also
 * splits vertices for their normals). */
static uint32_t piece_boxes(const sf_mesh *mesh, box **boxes)
{
    uint32_t n = mesh->vertex_count;
    uint32_t *parent = malloc(n * sizeof *parent), *number = malloc(n * sizeof *number);
    for (uint32_t i = 0; i < n; i++) {
        parent[i] = i;
        number[i] = UINT32_MAX;
    }
    for (uint32_t t = 0; t < mesh->triangle_count; t++)
        for (int k = 1; k < 3; k++)
            parent[find_root(parent, mesh->indices[3 * t + k])] =
                find_root(parent, mesh->indices[3 * t]);
    uint32_t pieces = 0;
    *boxes = malloc(mesh->triangle_count * sizeof **boxes);
    for (uint32_t i = 0; i < 3 * mesh->triangle_count; i++) {
        uint32_t root = find_root(parent, mesh->indices[i]);
        const float *uv = mesh->vertices[mesh->indices[i]].uv;
        if (number[root] == UINT32_MAX) {
            number[root] = pieces++;
            (*boxes)[number[root]] = (box){{uv[0], uv[1]}, {uv[0], uv[1]}};
        }
        box *b = &(*boxes)[number[root]];
        for (int axis = 0; axis < 2; axis++) {
            b->min[axis] = fmin(b->min[axis], uv[axis]);
            b->max[axis] = fmax(b->max[axis], uv[axis]);
        }
    }
    free(parent);
    free(number);
    return pieces;
}

static double longest_uv_edge(const sf_mesh *mesh)
{
    double longest = 0;
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        for (int k = 0; k < 3; k++) {
            const float *a = mesh->vertices[mesh->indices[3 * t + k]].uv;
            const float *b = mesh->vertices[mesh->indices[3 * t + (k + 1) % 3]].uv;
            longest = fmax(longest, hypot((double)a[0] - b[0], (double)a[1] - b[1]));
        }
    }
    return longest;
}

/* Each gutter triangle lies within margin of some piece's UV box. The gutter
 * does not say which chart it extends, so any piece will do. */
static void check_near_charts(const char *name, const sf_mesh *mesh, const sf_mesh *gutter,
                              double margin)
{
    box *boxes;
    uint32_t pieces = piece_boxes(mesh, &boxes);
    uint32_t far = 0;
    for (uint32_t t = 0; t < gutter->triangle_count; t++) {
        bool near = false;
        for (uint32_t c = 0; c < pieces && !near; c++) {
            near = true;
            for (int k = 0; k < 3; k++) {
                const float *uv = gutter->vertices[3 * t + k].uv;
                for (int axis = 0; axis < 2; axis++)
                    near = near && uv[axis] >= boxes[c].min[axis] - margin &&
                           uv[axis] <= boxes[c].max[axis] + margin;
            }
        }
        far += !near;
    }
    CHECK_MSG(far == 0, "%s: %u of %u gutter triangles farther than %g UV from every piece",
              name, far, gutter->triangle_count, margin);
    free(boxes);
}

/* --- A CPU rasteriser over a UV window ------------------------------------ */

typedef struct raster {
    box window;
    int size;            /* texels per side */
    uint8_t *covered;
} raster;

static raster new_raster(box window, int size)
{
    return (raster){window, size, calloc((size_t)size * size, 1)};
}

static void texel_centre(const raster *r, int column, int row, double uv[2])
{
    uv[0] = r->window.min[0] + (column + 0.5) * (r->window.max[0] - r->window.min[0]) / r->size;
    uv[1] = r->window.min[1] + (row + 0.5) * (r->window.max[1] - r->window.min[1]) / r->size;
}

static double edge_function(const float a[2], const float b[2], const double p[2])
{
    return ((double)b[0] - a[0]) * (p[1] - a[1]) - ((double)b[1] - a[1]) * (p[0] - a[0]);
}

/* Marks the texels whose centres lie in some triangle (either winding). */
static void rasterise(raster *r, const sf_mesh *mesh)
{
    double texel[2] = {(r->window.max[0] - r->window.min[0]) / r->size,
                       (r->window.max[1] - r->window.min[1]) / r->size};
    for (uint32_t t = 0; t < mesh->triangle_count; t++) {
        const float *uv[3];
        double low[2] = {INFINITY, INFINITY}, high[2] = {-INFINITY, -INFINITY};
        for (int k = 0; k < 3; k++) {
            uv[k] = mesh->vertices[mesh->indices[3 * t + k]].uv;
            for (int axis = 0; axis < 2; axis++) {
                low[axis] = fmin(low[axis], uv[k][axis]);
                high[axis] = fmax(high[axis], uv[k][axis]);
            }
        }
        int first[2], last[2];
        for (int axis = 0; axis < 2; axis++) {
            first[axis] = (int)fmax(0, floor((low[axis] - r->window.min[axis]) / texel[axis]));
            last[axis] = (int)fmin(r->size - 1,
                                   floor((high[axis] - r->window.min[axis]) / texel[axis]));
        }
        for (int row = first[1]; row <= last[1]; row++) {
            for (int column = first[0]; column <= last[0]; column++) {
                double p[2];
                texel_centre(r, column, row, p);
                double e0 = edge_function(uv[0], uv[1], p), e1 = edge_function(uv[1], uv[2], p),
                       e2 = edge_function(uv[2], uv[0], p);
                if ((e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0))
                    r->covered[(size_t)row * r->size + column] = 1;
            }
        }
    }
}

/* Of the texels in `strip` (a box just outside a seam), how many the mesh
 * alone covers and how many mesh and gutter together cover; checks none and
 * all. */
static void check_strip_covered(const char *name, const sf_mesh *mesh, const sf_mesh *gutter,
                                box window, box strip)
{
    raster alone = new_raster(window, 256), together = new_raster(window, 256);
    rasterise(&alone, mesh);
    rasterise(&together, gutter);
    rasterise(&together, mesh);
    uint32_t texels = 0, by_mesh = 0, by_both = 0;
    for (int row = 0; row < alone.size; row++) {
        for (int column = 0; column < alone.size; column++) {
            double p[2];
            texel_centre(&alone, column, row, p);
            if (!(p[0] > strip.min[0] && p[0] < strip.max[0] && p[1] > strip.min[1] &&
                  p[1] < strip.max[1]))
                continue;
            size_t i = (size_t)row * alone.size + column;
            texels++;
            by_mesh += alone.covered[i];
            by_both += together.covered[i];
        }
    }
    printf("%s: %u texels outside the seam: %u covered by the mesh, %u with the gutter\n",
           name, texels, by_mesh, by_both);
    CHECK_MSG(texels > 0, "%s: no texels in the strip", name);
    CHECK_MSG(by_mesh == 0, "%s: the mesh alone covers %u texels past its seam", name, by_mesh);
    CHECK_MSG(by_both == texels, "%s: mesh and gutter cover %u of the %u texels past the seam",
              name, by_both, texels);
    free(alone.covered);
    free(together.covered);
}

/* --- The meshes ----------------------------------------------------------- */

/* Where the sphere's own parameterisation puts (u, v) (mesh_procedural.c:
 * the seam at -Z, v = 1 at the north pole, +Y). */
static void sphere_point(double radius, double u, double v, double out[3])
{
    double latitude = pi * (1 - v), longitude = 2 * pi * u - pi;
    out[0] = radius * sin(latitude) * sin(longitude);
    out[1] = radius * cos(latitude);
    out[2] = radius * sin(latitude) * cos(longitude);
}

static void test_sphere(void)
{
    sf_mesh sphere;
    sf_error err = {0};
    const int segments = 64;
    if (!sf_mesh_make_sphere(&(sf_sphere_desc){0}, &sphere, &err)) {
        CHECK_MSG(false, "sphere: %s", err.message);
        return;
    }
    /* Two columns wide: the gutter's width, not its rings, ends it. */
    const double width = 2.0 / segments;
    sf_mesh gutter = make_gutter("sphere", &sphere, (sf_seam_gutter_desc){.width_uv = (float)width});
    CHECK(gutter.triangle_count > 0);
    check_finite("sphere", &gutter);

    uint32_t off_sphere = 0, across_high = 0, across_low = 0, inside = 0, mismatched = 0;
    double worst = 0;
    for (uint32_t i = 0; i < gutter.vertex_count; i++) {
        const float *p = gutter.vertices[i].position;
        double length = sqrt((double)p[0] * p[0] + (double)p[1] * p[1] + (double)p[2] * p[2]);
        off_sphere += !(fabs(length - 1) <= 1e-4);
    }
    /* Away from the poles (whose triangles fan around the pole point in UV,
     * so their unfolding rotates) every gutter triangle lies across the
     * meridian and its points are the sphere's at (u mod 1, v). */
    for (uint32_t t = 0; t < gutter.triangle_count; t++) {
        const sf_vertex *corner = &gutter.vertices[3 * t];
        bool band = true, high = true, low = true;
        for (int k = 0; k < 3; k++) {
            band = band && corner[k].uv[1] > 0.25f && corner[k].uv[1] < 0.75f;
            high = high && corner[k].uv[0] >= 1;
            low = low && corner[k].uv[0] <= 0;
        }
        if (!band)
            continue;
        across_high += high;
        across_low += low;
        inside += !high && !low;
        for (int k = 0; k < 3; k++) {
            double expected[3];
            double u = corner[k].uv[0] - floor(corner[k].uv[0]);
            sphere_point(1, u, corner[k].uv[1], expected);
            for (int axis = 0; axis < 3; axis++)
                worst = fmax(worst, fabs(expected[axis] - corner[k].position[axis]));
        }
    }
    /* 1e-4: the float UVs (1 + u rounds to 2^-23) and positions, far below
     * the 0.1 between neighbouring rows. */
    mismatched = worst > 1e-4;
    printf("sphere: middle band: %u gutter triangles past u = 1, %u before u = 0; largest "
           "distance to the parameterisation %.2g\n", across_high, across_low, worst);
    CHECK_MSG(off_sphere == 0, "sphere: %u gutter vertices off the sphere", off_sphere);
    CHECK(across_high > 0 && across_low > 0);
    CHECK_MSG(inside == 0, "sphere: %u gutter triangles over the chart's middle band", inside);
    CHECK_MSG(!mismatched, "sphere: gutter points %g from the parameterisation", worst);
    /* Each side gets as many triangles: two columns of 2 per row in the band. */
    CHECK(across_high == across_low);

    /* The texels within the width past either end of the chart. */
    box window = {{-0.125, 0}, {1.125, 1}};
    check_strip_covered("sphere, past u = 1", &sphere, &gutter, window,
                        (box){{1, 0.25}, {1 + 0.9 * width, 0.75}});
    check_strip_covered("sphere, before u = 0", &sphere, &gutter, window,
                        (box){{-0.9 * width, 0.25}, {0, 0.75}});
    check_near_charts("sphere", &sphere, &gutter, width + 2 * longest_uv_edge(&sphere));
    sf_mesh_free(&gutter);
    sf_mesh_free(&sphere);
}

static void test_plane(void)
{
    sf_mesh plane;
    sf_error err = {0};
    if (!sf_mesh_make_plane(&(sf_plane_desc){.divisions = 4}, &plane, &err)) {
        CHECK_MSG(false, "plane: %s", err.message);
        return;
    }
    sf_mesh gutter = make_gutter("plane", &plane, (sf_seam_gutter_desc){0});
    CHECK_MSG(gutter.triangle_count == 0, "plane: %u gutter triangles across no seam",
              gutter.triangle_count);
    sf_mesh_free(&gutter);
    sf_mesh_free(&plane);
}

/* A unit square in z = 0 cut along its diagonal into two charts, each with
 * its own vertices: chart A at uv = 0.4 (x, y), chart B mirrored, at uv =
 * (1 - 0.4 x, 0.4 y), one of its copies a float step off A's position. With
 * `fin`, a third triangle stands on the diagonal, making it non-manifold. */
static sf_mesh two_charts(bool fin)
{
    static const float corners[7][3] = {
        {0, 0, 0}, {1, 0, 0}, {0, 1, 0},          /* A: P0, P1, P2 */
        {1, 0, 0}, {1, 1, 0}, {0, 0.9999999f, 0}, /* B: P1, P3, P2 */
        {0.5f, 0.5f, 1},                          /* the fin's apex */
    };
    static const uint32_t indices[9] = {0, 1, 2, 3, 4, 5, 2, 1, 6};
    sf_mesh mesh = {0};
    mesh.vertex_count = 7;
    mesh.triangle_count = fin ? 3 : 2;
    mesh.vertices = calloc(mesh.vertex_count, sizeof *mesh.vertices);
    mesh.indices = malloc(sizeof indices);
    memcpy(mesh.indices, indices, sizeof indices);
    for (uint32_t i = 0; i < mesh.vertex_count; i++) {
        sf_vertex *v = &mesh.vertices[i];
        memcpy(v->position, corners[i], sizeof v->position);
        v->normal[2] = 1;
        v->tangent[0] = v->tangent[3] = 1;
        v->uv[0] = i < 3 ? 0.4f * corners[i][0] : 1 - 0.4f * corners[i][0];
        v->uv[1] = 0.4f * corners[i][1];
    }
    mesh.vertices[6].uv[0] = 0.5f, mesh.vertices[6].uv[1] = 0.9f;
    return mesh;
}

/* Each chart gets the other, unfolded as its own parameterisation continues
 * (so B's, mirrored, is mirrored back); with the fin, nothing. */
static void test_mirrored_and_non_manifold(void)
{
    sf_mesh mesh = two_charts(false);
    sf_mesh gutter = make_gutter("two charts", &mesh, (sf_seam_gutter_desc){.width_uv = 0.5f});
    CHECK_MSG(gutter.triangle_count == 2, "two charts: %u gutter triangles, expected 2",
              gutter.triangle_count);
    for (uint32_t t = 0; t < gutter.triangle_count; t++) {
        /* B's triangle (the one with P3) lands in A's frame, A's in B's. */
        const sf_vertex *corner = &gutter.vertices[3 * t];
        bool from_b = false;
        for (int k = 0; k < 3; k++)
            from_b = from_b || (corner[k].position[0] == 1 && corner[k].position[1] == 1);
        for (int k = 0; k < 3; k++) {
            const float *p = corner[k].position;
            CHECK_NEAR(corner[k].uv[0], from_b ? 0.4 * p[0] : 1 - 0.4 * p[0], 1e-6);
            CHECK_NEAR(corner[k].uv[1], 0.4 * p[1], 1e-6);
        }
    }
    sf_mesh_free(&gutter);
    sf_mesh_free(&mesh);

    mesh = two_charts(true);
    gutter = make_gutter("two charts and a fin", &mesh, (sf_seam_gutter_desc){.width_uv = 0.5f});
    CHECK_MSG(gutter.triangle_count == 0, "fin: %u gutter triangles across a non-manifold edge",
              gutter.triangle_count);
    sf_mesh_free(&gutter);
    sf_mesh_free(&mesh);
}

/* What every model's gutter must satisfy; returns the gutter. */
static sf_mesh check_model(const char *name, const sf_mesh *mesh, double width)
{
    sf_mesh gutter = make_gutter(name, mesh, (sf_seam_gutter_desc){.width_uv = (float)width});
    CHECK_MSG(gutter.triangle_count > 0, "%s: no gutter", name);
    check_finite(name, &gutter);
    check_near_charts(name, mesh, &gutter, width + 2 * longest_uv_edge(mesh));
    return gutter;
}

static void test_creature(void)
{
    sf_mesh creature;
    sf_error err = {0};
    if (!sf_mesh_make_creature(&(sf_creature_desc){0}, &creature, &err)) {
        CHECK_MSG(false, "creature: %s", err.message);
        return;
    }
    const double width = 1.0 / 128;
    sf_mesh gutter = check_model("creature", &creature, width);
    /* The head is the first part, so the first piece, and like the sphere
     * it has its seam at its chart's left and right edges: the strip past
     * the right edge, away from the poles, is empty but for the gutter. */
    box *boxes;
    piece_boxes(&creature, &boxes);
    box head = boxes[0];
    free(boxes);
    double height = head.max[1] - head.min[1];
    box window = {{head.min[0] - 2 * width, head.min[1]}, {head.max[0] + 2 * width, head.max[1]}};
    check_strip_covered("creature head, past its seam", &creature, &gutter, window,
                        (box){{head.max[0], head.min[1] + 0.25 * height},
                              {head.max[0] + 0.9 * width, head.max[1] - 0.25 * height}});
    sf_mesh_free(&gutter);
    sf_mesh_free(&creature);
}

static void test_head_scan(void)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/head/LeePerrySmith.glb", SKINFORGE_SHARED_ASSETS);
    if (!sf_test_file_exists(path)) {
        printf("SKIP: head scan: %s is absent\n", path);
        return;
    }
    for (int subdivide = 0; subdivide <= 2; subdivide += 2) {
        sf_mesh head;
        sf_error err = {0};
        if (!sf_mesh_open(&(sf_mesh_load_desc){.path = path, .subdivide = subdivide}, &head,
                          &err)) {
            CHECK_MSG(false, "%s", err.message);
            return;
        }
        char name[64];
        snprintf(name, sizeof name, "head scan, subdivided %d", subdivide);
        sf_mesh gutter = check_model(name, &head, 1.0 / 128);
        sf_mesh_free(&gutter);
        sf_mesh_free(&head);
    }
}

int main(void)
{
    test_sphere();
    test_plane();
    test_mirrored_and_non_manifold();
    test_creature();
    test_head_scan();
    return sf_test_finish("test_seam_gutter");
}
