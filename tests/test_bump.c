/* Bump mapping in the texture-space pass (thesis 2.3.1 and 5.1): a
 * greyscale height map in tangent space tilts the normal by its slope times
 * the bumpiness.
 *  - bumpiness 0 leaves the geometric normal, whatever the height map;
 *  - a constant height map leaves it too, at any bumpiness;
 *  - a linear ramp h = u (or v) on a plane tilts it by
 *    atan(bumpiness / 128) away from the uphill tangent (or bitangent), as
 *    bump.glsl promises: heights are in units of 1/128 of the UV square, so
 *    slope = bumpiness * dh/du / 128 per UV unit.
 * Normals come from the texture-normal view (n * 0.5 + 0.5 of the bumped
 * normal target). The geometric normal is the same view with bump mapping
 * switched off: texture_space_lighting.glsl then writes the rasterised
 * normal target as it is; it is itself checked against the sphere's
 * analytic normals. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* bump.glsl: a height of 1 is 1/128 of the UV square (BUMP_UV_SCALE). */
static const double height_unit_uv = 1.0 / 128;

typedef struct fixture {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_scene scene;
    sf_render_settings settings;
    const char *folder;
} fixture;

/* The texture-space normals of one frame, unit vectors per texel (rows
 * top-down as read back), with coverage: 0 where the view is masked. */
typedef struct normal_map {
    int size;
    float *n;        /* 3 per texel */
    bool *covered;
} normal_map;

static void normal_map_free(normal_map *map)
{
    free(map->n);
    free(map->covered);
    memset(map, 0, sizeof *map);
}

static bool draw_normals(fixture *f, const sf_texture_set *set, bool bump, float bumpiness,
                         normal_map *out)
{
    sf_error err = {0};
    sf_image image = {0};
    sf_renderer_set_texture_set(f->renderer, set);
    f->settings.view = SF_VIEW_TEXTURE_NORMAL;
    f->settings.effects.bump = bump;
    f->settings.skin.bumpiness = bumpiness;
    bool ok = sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err) &&
              sf_renderer_read_linear(f->renderer, &image, &err);
    sf_renderer_set_texture_set(f->renderer, NULL); /* the set may not outlive the call */
    CHECK_MSG(ok, "%s", err.message);
    if (!ok)
        return false;
    size_t count = (size_t)image.width * image.height;
    out->size = image.width;
    out->n = malloc(count * 3 * sizeof *out->n);
    out->covered = malloc(count * sizeof *out->covered);
    const float *p = image.pixels;
    for (size_t i = 0; i < count; i++) {
        /* Masked texels read 0; n * 0.5 + 0.5 of a unit n never is. */
        out->covered[i] = p[4 * i] != 0 || p[4 * i + 1] != 0 || p[4 * i + 2] != 0;
        for (int c = 0; c < 3; c++)
            out->n[3 * i + c] = 2.0f * p[4 * i + c] - 1.0f;
    }
    sf_image_free(&image);
    return true;
}

/* The UV of a texel of a view read back top-down. */
static void texel_uv(int size, int x, int row, double *u, double *v)
{
    *u = (x + 0.5) / size;
    *v = (size - 1 - row + 0.5) / size;
}

/* Largest per-component difference between two normal maps over the
 * texels both cover; counts those texels. */
static double largest_difference(const normal_map *a, const normal_map *b, long *compared)
{
    double worst = 0;
    *compared = 0;
    for (int i = 0; i < a->size * a->size; i++) {
        if (!a->covered[i] || !b->covered[i])
            continue;
        (*compared)++;
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(a->n[3 * i + c] - b->n[3 * i + c]));
    }
    return worst;
}

/* A 16-bit greyscale PNG of height(u, v) sampled at texel centres, loaded
 * as the set's height channel. Rows go top-down in the file and v = 0 is
 * the bottom row (sf_texture_set_load_image flips to GL's order). */
static bool load_height_map(fixture *f, const char *name, int size,
                            double (*height)(double u, double v), sf_texture_set *set)
{
    sf_error err = {0};
    sf_image image = {0};
    if (!sf_image_alloc(&image, size, size, 1, SF_PIXEL_U16, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return false;
    }
    for (int row = 0; row < size; row++)
        for (int x = 0; x < size; x++) {
            double u, v;
            texel_uv(size, x, row, &u, &v);
            ((uint16_t *)image.pixels)[row * size + x] =
                (uint16_t)lrint(fmin(fmax(height(u, v), 0.0), 1.0) * 65535.0);
        }
    char path[4096];
    snprintf(path, sizeof path, "%s/%s.png", f->folder, name);
    bool ok = sf_image_write(path, &image, NULL, &err);
    sf_image_free(&image);
    sf_texture_set_defaults(set);
    ok = ok && sf_texture_set_load_image(set, SF_CHANNEL_HEIGHT, path, f->colour, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

static double bumps(double u, double v)
{
    return 0.5 + 0.5 * sin(2 * pi * 8 * u) * sin(2 * pi * 4 * v);
}
static double flat(double u, double v) { (void)u, (void)v; return 0.7; }
static double ramp_u(double u, double v) { (void)v; return u; }
static double ramp_v(double u, double v) { (void)u; return v; }

/* The reference: the sphere's geometric normals, with bump mapping off,
 * against the analytic normal at each texel's UV (the sphere's mapping,
 * mesh_procedural.c: longitude 2 pi u - pi from -Z, colatitude pi (1 - v)). */
static bool sphere_geometric_normals(fixture *f, const sf_texture_set *plain,
                                     normal_map *geometric)
{
    if (!draw_normals(f, plain, false, 1, geometric))
        return false;
    double worst = 0;
    long covered = 0;
    for (int row = 0; row < geometric->size; row++)
        for (int x = 0; x < geometric->size; x++) {
            int i = row * geometric->size + x;
            if (!geometric->covered[i])
                continue;
            covered++;
            double u, v;
            texel_uv(geometric->size, x, row, &u, &v);
            double longitude = 2 * pi * u - pi, colatitude = pi * (1 - v);
            double analytic[3] = {sin(colatitude) * sin(longitude), cos(colatitude),
                                  sin(colatitude) * cos(longitude)};
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(geometric->n[3 * i + c] - analytic[c]));
        }
    printf("sphere, bump off: %ld covered texels, worst component difference from the "
           "analytic normal %.2e\n", covered, worst);
    CHECK(covered > geometric->size * geometric->size * 9 / 10);
    CHECK(worst <= 1e-3);
    return true;
}

/* Bumpiness 0 with a bumpy map, and a constant map at any bumpiness: the
 * geometric normal within 1e-3. The bumpy map at bumpiness 1 must move
 * the normals, or neither check means anything. */
static void check_no_tilt(fixture *f, const normal_map *geometric)
{
    sf_texture_set bumpy, constant;
    if (!load_height_map(f, "bumps", 64, bumps, &bumpy))
        return;
    normal_map got = {0};
    long compared;
    if (draw_normals(f, &bumpy, true, 0, &got)) {
        double worst = largest_difference(&got, geometric, &compared);
        printf("bumpy map, bumpiness 0: %ld texels, worst component difference %.2e\n",
               compared, worst);
        CHECK(compared > 0);
        CHECK(worst <= 1e-3);
        normal_map_free(&got);
    }
    if (draw_normals(f, &bumpy, true, 1, &got)) {
        double worst = largest_difference(&got, geometric, &compared);
        printf("bumpy map, bumpiness 1: worst component difference %.3f (must move)\n", worst);
        CHECK(worst > 0.02);
        normal_map_free(&got);
    }
    sf_texture_set_release(&bumpy);

    if (!load_height_map(f, "constant", 64, flat, &constant))
        return;
    const float bumpiness[2] = {1, 3};
    for (int k = 0; k < 2; k++)
        if (draw_normals(f, &constant, true, bumpiness[k], &got)) {
            double worst = largest_difference(&got, geometric, &compared);
            printf("constant map, bumpiness %g: %ld texels, worst component difference "
                   "%.2e\n", bumpiness[k], compared, worst);
            CHECK(compared > 0);
            CHECK(worst <= 1e-3);
            normal_map_free(&got);
        }
    sf_texture_set_release(&constant);
}

/* The plane's frame, from the mesh: normal +Y, tangent +X where u grows,
 * bitangent w cross(n, t) = -Z where v grows (mesh_procedural.c). The
 * ramp's expected tilt is only meaningful if this holds. */
static void check_plane_frame(const sf_mesh *plane)
{
    for (uint32_t i = 0; i < plane->vertex_count; i++) {
        const sf_vertex *vertex = &plane->vertices[i];
        const float *t = vertex->tangent;
        CHECK_NEAR(vertex->normal[1], 1, 1e-6);
        CHECK_NEAR(t[0], 1, 1e-6);
        CHECK_NEAR(t[3], 1, 0); /* bitangent = cross(+Y, +X) = -Z */
        /* u = x / size + 0.5 and v = 0.5 - z / size (size 2). */
        CHECK_NEAR(vertex->uv[0], vertex->position[0] / 2 + 0.5, 1e-6);
        CHECK_NEAR(vertex->uv[1], 0.5 - vertex->position[2] / 2, 1e-6);
    }
}

/* A ramp rising along u (or v) by 1 over the UV square: slope
 * bumpiness * 1 / 128, so the normal n - slope * t (or b), normalised,
 * leans by atan(bumpiness / 128) away from +X (or toward +Z, away from the
 * bitangent -Z). The map is 16 texels wide, so its texel centres (k + 0.5)
 * / 16 are exact in the GPU's half floats and bilinear filtering is exact
 * along the ramp; texels whose central difference would reach past the
 * first or last texel centre (where the map repeats) are left out. The
 * tolerance, 0.1 degree, covers the bumped normal's half-float store (a
 * spacing of 2^-11 per component, under 0.06 degree). */
static void check_ramp(fixture *f)
{
    const double tolerance_degrees = 0.1;
    for (int axis = 0; axis < 2; axis++) {
        sf_texture_set set;
        if (!load_height_map(f, axis ? "ramp_v" : "ramp_u", 16, axis ? ramp_v : ramp_u, &set))
            return;
        /* Tilts of 14, 45 and 63 degrees. */
        const float bumpiness[3] = {32, 128, 256};
        for (int k = 0; k < 3; k++) {
            normal_map got = {0};
            if (!draw_normals(f, &set, true, bumpiness[k], &got))
                continue;
            double expected = atan(bumpiness[k] * height_unit_uv) * 180 / pi;
            double worst = 0, worst_across = 0, sum = 0;
            long count = 0;
            for (int row = 0; row < got.size; row++)
                for (int x = 0; x < got.size; x++) {
                    double u, v;
                    texel_uv(got.size, x, row, &u, &v);
                    double along = axis ? v : u;
                    if (along < 0.125 || along > 0.875 || !got.covered[row * got.size + x])
                        continue;
                    const float *n = &got.n[3 * (row * got.size + x)];
                    /* Leaning away from +X (u) or toward +Z (v). */
                    double lean = axis ? n[2] : -n[0], across = axis ? n[0] : n[2];
                    double tilt = atan2(lean, n[1]) * 180 / pi;
                    worst = fmax(worst, fabs(tilt - expected));
                    worst_across = fmax(worst_across, fabs(across));
                    sum += tilt;
                    count++;
                }
            printf("ramp h = %s, bumpiness %g: mean tilt %.4f degrees over %ld texels, "
                   "expected atan(%g / 128) = %.4f, worst difference %.1e degrees, worst "
                   "sideways component %.1e\n", axis ? "v" : "u", bumpiness[k],
                   count ? sum / count : 0.0, count, bumpiness[k], expected, worst,
                   worst_across);
            CHECK(count > got.size * got.size / 2);
            CHECK(worst <= tolerance_degrees);
            CHECK(worst_across <= 1e-3);
            normal_map_free(&got);
        }
        sf_texture_set_release(&set);
    }
}

int main(void)
{
    fixture f = {0};
    sf_error err = {0};
    if (!sf_test_open_renderer(&f.context, &f.colour, &f.renderer))
        return sf_test_finish("test_bump");
    f.folder = sf_test_tmpdir("bump");

    CHECK(sf_test_set_studio(f.renderer, 32));
    sf_scene_defaults(&f.scene);
    f.scene.camera = (sf_camera){.position = {0, 0, 4}, .target = {0, 0, 0},
                                 .up = {0, 1, 0}, .fov_y_degrees = 35};
    f.scene.width = f.scene.height = 32; /* only the texture-space view matters */
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.lightmap_size = 256;

    sf_texture_set plain;
    sf_texture_set_defaults(&plain);
    sf_mesh sphere;
    CHECK(sf_mesh_make_sphere(&(sf_sphere_desc){.segments = 256, .rings = 128}, &sphere, &err));
    CHECK(sf_renderer_set_mesh(f.renderer, &sphere, &err));
    sf_mesh_free(&sphere);
    normal_map geometric = {0};
    if (sphere_geometric_normals(&f, &plain, &geometric)) {
        check_no_tilt(&f, &geometric);
        normal_map_free(&geometric);
    }

    sf_mesh plane;
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){.size = 2}, &plane, &err));
    check_plane_frame(&plane);
    CHECK(sf_renderer_set_mesh(f.renderer, &plane, &err));
    sf_mesh_free(&plane);
    f.scene.camera = (sf_camera){.position = {0, 3, 0}, .target = {0, 0, 0},
                                 .up = {0, 0, -1}, .fov_y_degrees = 30};
    f.settings.lightmap_size = 64;
    check_ramp(&f);

    sf_test_close_renderer(f.context, f.colour, f.renderer);
    return sf_test_finish("test_bump");
}
