/* Mesh bakes (include/skinforge/sf_mesh_bake.h) against analytic values, on meshes
 * built here in mm (metres_per_unit 0.001, not fitted):
 *  - ambient occlusion: a plane reads 1; the bottom of a hemispherical bowl
 *    of radius R reads the cosine-weighted open fraction: rays within 45
 *    degrees of the axis leave through the rim, a ray at angle t beyond it
 *    meets the bowl after 2 R cos t, so with a distance D the open fraction
 *    is sin^2 of the angle where 2 R cos t = D: 1 - D^2 / 4R^2 for D below
 *    sqrt(2) R, and 1/2 beyond; the inside of a closed box reads 0;
 *  - thickness: a 10 mm slab reads 10 mm on its faces, a sphere 2r
 *    everywhere (the inward normal passes through the centre);
 *  - curvature: a sphere's is 1/r everywhere and positive (convex), an
 *    open cylinder's 1/2r, half the sphere's of the same radius; the bowl's
 *    (seen from inside) is negative;
 *  - padding: texels between charts take their values;
 *  - the cache: a second bake of the same model reads the first's file and
 *    gives the same maps; a cut file is baked again; old files go;
 *  - in skin mode the environment's light entering the skin at the bowl's
 *    bottom is scaled by the baked occlusion there (before the diffusion),
 *    and unchanged without bakes; the frame's `ao` view reads it there. */
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_mesh_bake.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <dirent.h>
#include <sys/stat.h>
#include <unistd.h>
#include <utime.h>

#define PI 3.14159265358979f

/* A surface patch over (s, t) in [0, 1]^2: fills position and normal. */
typedef void (*patch_fn)(float s, float t, const float *param, float *position,
                         float *normal);

typedef struct patch {
    patch_fn at;
    float param[6];
    float uv_rect[4];   /* u0, v0, u1, v1 the patch's (s, t) maps to */
    bool planar_uv;     /* uv from x, z over param[4] (the bowl) instead */
} patch;

/* Appends an n x n grid of the patch to the mesh. */
static bool add_patch(sf_mesh *mesh, const patch *p, int n)
{
    uint32_t base = mesh->vertex_count, grid = (uint32_t)(n + 1);
    sf_vertex *vertices =
        realloc(mesh->vertices, sizeof(sf_vertex) * (mesh->vertex_count + grid * grid));
    uint32_t *indices = realloc(mesh->indices, sizeof(uint32_t) * 3 *
                                                   (mesh->triangle_count + 2u * n * n));
    if (!vertices || !indices) {
        free(vertices ? vertices : mesh->vertices);
        free(indices ? indices : mesh->indices);
        return false;
    }
    mesh->vertices = vertices;
    mesh->indices = indices;
    for (uint32_t j = 0; j < grid; j++)
        for (uint32_t i = 0; i < grid; i++) {
            float s = (float)i / n, t = (float)j / n;
            sf_vertex *v = &vertices[base + j * grid + i];
            memset(v, 0, sizeof *v);
            p->at(s, t, p->param, v->position, v->normal);
            v->tangent[0] = 1, v->tangent[3] = 1;
            if (p->planar_uv) {
                v->uv[0] = 0.5f + v->position[0] / (2.2f * p->param[4]);
                v->uv[1] = 0.5f + v->position[2] / (2.2f * p->param[4]);
            } else {
                v->uv[0] = p->uv_rect[0] + s * (p->uv_rect[2] - p->uv_rect[0]);
                v->uv[1] = p->uv_rect[1] + t * (p->uv_rect[3] - p->uv_rect[1]);
            }
        }
    for (uint32_t j = 0; j < (uint32_t)n; j++)
        for (uint32_t i = 0; i < (uint32_t)n; i++) {
            uint32_t a = base + j * grid + i, b = a + 1, c = a + grid, d = c + 1;
            uint32_t *tri = &indices[3 * mesh->triangle_count];
            uint32_t quad[6] = {a, b, d, a, d, c};
            memcpy(tri, quad, sizeof quad);
            mesh->triangle_count += 2;
        }
    mesh->vertex_count += grid * grid;
    return true;
}

static void start_mesh(sf_mesh *mesh)
{
    memset(mesh, 0, sizeof *mesh);
    mesh->fit_scale = 1;
    mesh->metres_per_unit = 0.001f; /* one unit = 1 mm */
}

/* A face of the box [-hx, hx] x [-hy, hy] x [-hz, hz]: param = hx, hy, hz,
 * axis, sign, inward (normals into the box). */
static void box_face_at(float s, float t, const float *param, float *position, float *normal)
{
    int axis = (int)param[3];
    int a = (axis + 1) % 3, b = (axis + 2) % 3;
    float sign = param[4];
    position[axis] = sign * param[axis];
    /* Winding does not matter to the bake (both sides hit); the normal
     * does. */
    position[a] = (2 * s - 1) * param[a];
    position[b] = (2 * t - 1) * param[b];
    normal[0] = normal[1] = normal[2] = 0;
    normal[axis] = param[5] > 0 ? -sign : sign;
}

static bool make_box(float hx, float hy, float hz, bool inward, sf_mesh *mesh)
{
    start_mesh(mesh);
    for (int face = 0; face < 6; face++) {
        float u0 = (face % 3) / 3.0f, v0 = (face / 3) / 2.0f;
        patch p = {box_face_at, {hx, hy, hz, (float)(face % 3), face < 3 ? 1.0f : -1.0f,
                                 inward ? 1.0f : 0.0f},
                   {u0 + 0.01f, v0 + 0.01f, u0 + 1 / 3.0f - 0.01f, v0 + 0.5f - 0.01f}, false};
        if (!add_patch(mesh, &p, 8))
            return false;
    }
    return true;
}

/* The plane y = 0, param[0] mm a side, normal +y. */
static void plane_at(float s, float t, const float *param, float *position, float *normal)
{
    position[0] = (s - 0.5f) * param[0];
    position[1] = 0;
    position[2] = (0.5f - t) * param[0];
    normal[0] = normal[2] = 0, normal[1] = 1;
}

/* The inside of a bowl: the lower half of the sphere of radius param[4]
 * about (0, R, 0); s from the bottom (0) to the rim (1), t around. Normals
 * point inward (toward the centre), where the bowl's open side is. */
static void bowl_at(float s, float t, const float *param, float *position, float *normal)
{
    float radius = param[4], polar = s * PI / 2, around = t * 2 * PI;
    float d[3] = {sinf(polar) * cosf(around), -cosf(polar), sinf(polar) * sinf(around)};
    for (int k = 0; k < 3; k++) {
        position[k] = radius * d[k] + (k == 1 ? radius : 0);
        normal[k] = -d[k];
    }
}

/* An open cylinder about y, radius param[0], length param[1]. */
static void cylinder_at(float s, float t, const float *param, float *position, float *normal)
{
    float around = s * 2 * PI;
    normal[0] = cosf(around), normal[1] = 0, normal[2] = sinf(around);
    position[0] = param[0] * normal[0];
    position[1] = (t - 0.5f) * param[1];
    position[2] = param[0] * normal[2];
}

/* Level 0 of a map, RGBA float, bottom row first. */
static float *read_map(unsigned texture, int size)
{
    float *pixels = malloc(sizeof(float) * 4 * size * size);
    if (pixels)
        glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)(sizeof(float) * 4 * size * size),
                          pixels);
    return pixels;
}

typedef struct baked {
    int size;
    float *occlusion, *surface;
} baked;

/* Bakes the mesh (and frees it), reading both maps back; stats may be
 * NULL. */
static bool bake_stats(sf_mesh_baker *baker, sf_mesh *mesh, const sf_mesh_bake_desc *desc,
                       baked *out, sf_mesh_bake_stats *stats)
{
    sf_mesh_maps maps;
    sf_error err = {0};
    bool ok = sf_mesh_bake(baker, mesh, desc, &maps, stats, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_mesh_free(mesh);
    if (!ok)
        return false;
    out->size = maps.size;
    out->occlusion = read_map(maps.occlusion, maps.size);
    out->surface = read_map(maps.surface, maps.size);
    sf_mesh_maps_release(&maps);
    return out->occlusion && out->surface;
}

static bool bake(sf_mesh_baker *baker, sf_mesh *mesh, const sf_mesh_bake_desc *desc, baked *out)
{
    return bake_stats(baker, mesh, desc, out, NULL);
}

static void free_baked(baked *b)
{
    free(b->occlusion);
    free(b->surface);
}

/* Mean and extremes of one channel over covered texels (surface.b = 1)
 * within the UV rectangle. */
typedef struct stats {
    double mean, min, max;
    int count;
} stats;

static stats measure(const baked *b, const float *map, int channel, const float rect[4])
{
    stats s = {0, 1e30, -1e30, 0};
    for (int y = 0; y < b->size; y++)
        for (int x = 0; x < b->size; x++) {
            float u = (x + 0.5f) / b->size, v = (y + 0.5f) / b->size;
            size_t i = (size_t)y * b->size + x;
            if (u < rect[0] || v < rect[1] || u > rect[2] || v > rect[3] ||
                b->surface[4 * i + 2] < 0.5f)
                continue;
            double value = map[4 * i + channel];
            s.mean += value;
            s.min = value < s.min ? value : s.min;
            s.max = value > s.max ? value : s.max;
            s.count++;
        }
    if (s.count)
        s.mean /= s.count;
    return s;
}

static const float everywhere[4] = {0, 0, 1, 1};

static void test_plane_is_open(sf_mesh_baker *baker, int size, int rays)
{
    sf_mesh mesh;
    start_mesh(&mesh);
    baked b;
    if (!add_patch(&mesh, &(patch){plane_at, {100}, {0, 0, 1, 1}, false}, 4) ||
        !bake(baker, &mesh, &(sf_mesh_bake_desc){.size = size, .ao_rays = rays}, &b))
        return;
    stats ao = measure(&b, b.occlusion, 3, everywhere);
    CHECK(ao.count > size * size * 9 / 10);
    CHECK_NEAR(ao.min, 1.0, 1e-6);
    /* The bent normal of an open plane is its normal (the rays' mean). */
    stats bent_y = measure(&b, b.occlusion, 1, everywhere);
    CHECK(bent_y.min > 0.97);
    free_baked(&b);
}

static void test_bowl_at(sf_mesh_baker *baker, int size, int rays, float distance_mm,
                         double expected)
{
    const float radius = 50;
    sf_mesh mesh;
    start_mesh(&mesh);
    baked b;
    patch bowl = {bowl_at, {0, 0, 0, 0, radius}, {0}, true};
    if (!add_patch(&mesh, &bowl, 48) ||
        !bake(baker, &mesh,
              &(sf_mesh_bake_desc){.size = size, .ao_rays = rays, .ao_distance_mm = distance_mm},
              &b))
        return;
    /* The bottom: UV (0.5, 0.5), within 2.5 mm of it (a 2.9 degree cap). */
    float reach = 2.5f / (2.2f * radius);
    const float centre[4] = {0.5f - reach, 0.5f - reach, 0.5f + reach, 0.5f + reach};
    stats ao = measure(&b, b.occlusion, 3, centre);
    CHECK(ao.count >= 4);
    /* Tolerance 0.03: 1024 rays give a binomial error of 0.016 per texel
     * (at 512, 128 rays from each of about 100 traced texels); the 48 x 48
     * facets move the rim by under a degree. */
    CHECK_NEAR(ao.mean, expected, 0.03);
    /* Concave as seen from inside: the bowl's curvature is -1/R. */
    stats curvature = measure(&b, b.surface, 1, centre);
    CHECK_NEAR(curvature.mean, -1.0 / radius, 0.05 / radius);
    free_baked(&b);
}

static void test_bowl(sf_mesh_baker *baker, float distance_mm, double expected)
{
    test_bowl_at(baker, 64, 1024, distance_mm, expected);
}

/* Where texels are a fraction of a millimetre, one in four is traced and
 * the rest upsampled from them (shaders/bake_upsample.glsl): the bowl at
 * 512 (0.21 mm texels), and a plane at 256, which still reads exactly 1. */
static void test_upsampled(sf_mesh_baker *baker)
{
    test_bowl_at(baker, 512, 128, 60, 1 - 0.6 * 0.6);
    test_plane_is_open(baker, 256, 16);
}

static void test_closed_box(sf_mesh_baker *baker)
{
    sf_mesh mesh;
    baked b;
    if (!make_box(50, 50, 50, true, &mesh) ||
        !bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 96, .ao_rays = 64,
                                                 .ao_distance_mm = 1000}, &b))
        return;
    stats ao = measure(&b, b.occlusion, 3, everywhere);
    CHECK(ao.count > 1000);
    CHECK_NEAR(ao.max, 0.0, 1e-6);
    free_baked(&b);
}

static void test_slab_thickness(sf_mesh_baker *baker)
{
    sf_mesh mesh;
    baked b;
    if (!make_box(50, 5, 50, false, &mesh) ||
        !bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 96, .ao_rays = 16}, &b))
        return;
    /* The +y face (face 1 of make_box: atlas cell 1 of the bottom row),
     * away from its edges. */
    const float top[4] = {1 / 3.0f + 0.05f, 0.05f, 2 / 3.0f - 0.05f, 0.45f};
    stats thickness = measure(&b, b.surface, 0, top);
    CHECK(thickness.count > 100);
    /* Within one bake texel: 100 mm over a third of 96 texels. */
    double texel_mm = 100.0 / (96 / 3.0);
    CHECK_NEAR(thickness.min, 10.0, texel_mm);
    CHECK_NEAR(thickness.max, 10.0, texel_mm);
    /* The gaps between the atlas cells are padding: a value (a = 1), no
     * coverage (b = 0), and it came from a face (a thickness of 10 mm or
     * the 100 mm across, never the empty background's 0). */
    int padded = 0, empty_valued = 0;
    for (int i = 0; i < b.size * b.size; i++)
        if (b.surface[4 * i + 2] < 0.5f && b.surface[4 * i + 3] > 0.5f) {
            padded++;
            empty_valued += b.surface[4 * i] < 5.0f;
        }
    CHECK(padded > 200);
    CHECK(empty_valued == 0);
    free_baked(&b);
}

static void test_sphere(sf_mesh_baker *baker)
{
    const float radius = 50;
    sf_mesh mesh;
    sf_error err = {0};
    baked b;
    bool made = sf_mesh_make_sphere(&(sf_sphere_desc){.radius = radius, .segments = 96,
                                                      .rings = 48},
                                    &mesh, &err);
    CHECK_MSG(made, "%s", err.message);
    if (!made)
        return;
    mesh.metres_per_unit = 0.001f;
    if (!bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 128, .ao_rays = 16}, &b))
        return;
    /* Away from the poles, whose rows of UV hold sliver triangles. */
    const float band[4] = {0, 0.15f, 1, 0.85f};
    stats thickness = measure(&b, b.surface, 0, band);
    CHECK(thickness.count > 1000);
    CHECK_NEAR(thickness.mean, 2 * radius, 0.01 * 2 * radius);
    CHECK_NEAR(thickness.min, 2 * radius, 0.02 * 2 * radius);
    stats curvature = measure(&b, b.surface, 1, band);
    CHECK_NEAR(curvature.mean, 1.0 / radius, 0.01 / radius);
    CHECK(curvature.min > 0.97 / radius && curvature.max < 1.03 / radius);
    /* Nothing outside a sphere occludes it. */
    stats ao = measure(&b, b.occlusion, 3, band);
    CHECK(ao.min > 0.999);
    free_baked(&b);

    /* A cylinder of the same radius: half the sphere's. */
    start_mesh(&mesh);
    patch tube = {cylinder_at, {radius, 200}, {0, 0, 1, 1}, false};
    if (!add_patch(&mesh, &tube, 64) ||
        !bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 64, .ao_rays = 16}, &b))
        return;
    const float middle[4] = {0, 0.1f, 1, 0.9f};
    stats tube_curvature = measure(&b, b.surface, 1, middle);
    CHECK_NEAR(tube_curvature.mean, 0.5 / radius, 0.01 / radius);
    free_baked(&b);
}

/* The bowl lit by the studio alone: the lightmap (the light entering the
 * skin, before the profile) at its bottom, with and without its bakes. */
static void test_occlusion_before_diffusion(sf_test_skin *f, sf_mesh_baker *baker)
{
    const float radius = 50;
    sf_mesh mesh;
    start_mesh(&mesh);
    patch bowl = {bowl_at, {0, 0, 0, 0, radius}, {0}, true};
    if (!add_patch(&mesh, &bowl, 48))
        return;
    sf_mesh_maps maps;
    sf_error err = {0};
    bool baked_ok = sf_mesh_bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 64, .ao_rays = 256},
                                 &maps, NULL, &err);
    CHECK_MSG(baked_ok, "%s", err.message);
    if (!baked_ok || !sf_test_set_mesh(f->renderer, &mesh))
        return;
    float *occlusion = read_map(maps.occlusion, maps.size);
    f->scene.camera = (sf_camera){.position = {0, 200, 1}, .up = {0, 1, 0}, .fov_y_degrees = 40};
    f->scene.width = f->scene.height = 32;
    f->scene.environment_intensity = 1;
    f->settings.lightmap_size = 64;
    f->settings.view = SF_VIEW_LIGHTMAP;
    f->settings.effects.ssao = true; /* ambient occlusion on: the bake's alone */
    f->settings.ao = SF_AO_BAKED;
    sf_image open = {0}, occluded = {0};
    bool drawn = sf_test_draw(f->renderer, &f->scene, &f->settings, &open);
    sf_renderer_set_mesh_maps(f->renderer, &maps);
    drawn = drawn && sf_test_draw(f->renderer, &f->scene, &f->settings, &occluded);
    /* The frame's ambient occlusion (--view ao) at the bowl's bottom, seen
     * from straight above: the bake's, looked up through the G-buffer. */
    sf_image applied = {0};
    f->settings.view = SF_VIEW_AO;
    drawn = drawn && sf_test_draw(f->renderer, &f->scene, &f->settings, &applied);
    sf_renderer_set_mesh_maps(f->renderer, NULL);
    if (drawn && occlusion) {
        double centre = ((const float *)applied.pixels)[4 * (16 * 32 + 16)];
        CHECK_NEAR(centre, occlusion[4 * (32 * 64 + 32) + 3], 0.05);
    }
    sf_image_free(&applied);
    if (drawn && occlusion) {
        /* Rows of the read image are top-down; the maps' bottom-up. */
        for (int y = 31; y <= 32; y++)
            for (int x = 31; x <= 32; x++) {
                const float *a = (const float *)open.pixels + 4 * ((63 - y) * 64 + x);
                const float *b = (const float *)occluded.pixels + 4 * ((63 - y) * 64 + x);
                double ao = occlusion[4 * (y * 64 + x) + 3];
                CHECK(ao > 0.4 && ao < 0.6);
                for (int c = 0; c < 3; c++)
                    CHECK_NEAR(b[c] / a[c], ao, 0.02);
            }
    }
    free(occlusion);
    sf_image_free(&open);
    sf_image_free(&occluded);
    sf_mesh_maps_release(&maps);
}

static int count_bakes(const char *folder, char *one, size_t one_size)
{
    int count = 0;
    DIR *dir = opendir(folder);
    for (struct dirent *e; dir && (e = readdir(dir));)
        if (strncmp(e->d_name, "bake-", 5) == 0) {
            count++;
            snprintf(one, one_size, "%s/%s", folder, e->d_name);
        }
    if (dir)
        closedir(dir);
    return count;
}

static bool bake_sphere(sf_mesh_baker *baker, const char *cache, baked *out,
                        sf_mesh_bake_stats *stats)
{
    sf_mesh mesh;
    sf_error err = {0};
    if (!sf_mesh_make_sphere(&(sf_sphere_desc){.radius = 50}, &mesh, &err))
        return false;
    mesh.metres_per_unit = 0.001f;
    return bake_stats(baker, &mesh,
                      &(sf_mesh_bake_desc){.size = 32, .ao_rays = 4, .cache_folder = cache}, out,
                      stats);
}

static void test_cache(sf_mesh_baker *baker)
{
    char cache[4096], file[4096] = "";
    snprintf(cache, sizeof cache, "%s/bakes", sf_test_tmpdir("mesh_bake_cache"));
    baked first, second, third;
    sf_mesh_bake_stats stats;
    if (!bake_sphere(baker, cache, &first, &stats))
        return;
    CHECK(!stats.from_cache && stats.cache_note[0] == '\0');
    /* The steps are spans between timestamps: each non-negative, the
     * occlusion and thickness rays making up the rays, and the steps the
     * whole (to the nanosecond counter's rounding, here 1e-5 ms). */
    CHECK(stats.raster_ms >= 0 && stats.occlusion_ms >= 0 && stats.thickness_ms >= 0 &&
          stats.padding_ms >= 0 && stats.curvature_ms >= 0);
    CHECK_NEAR(stats.occlusion_ms + stats.thickness_ms, stats.rays_ms, 1e-5);
    CHECK_NEAR(stats.raster_ms + stats.rays_ms + stats.padding_ms, stats.gpu_ms, 1e-5);
    /* The upload, before the GPU steps, is the CPU's: within the wall time,
     * beside the hierarchy and the curvature. */
    CHECK(stats.upload_ms > 0 &&
          stats.bvh_ms + stats.curvature_ms + stats.upload_ms <= stats.wall_ms);
    CHECK(count_bakes(cache, file, sizeof file) == 1);
    if (bake_sphere(baker, cache, &second, &stats)) {
        CHECK(stats.from_cache);
        size_t n = sizeof(float) * 4 * 32 * 32;
        CHECK(memcmp(first.occlusion, second.occlusion, n) == 0);
        CHECK(memcmp(first.surface, second.surface, n) == 0);
        free_baked(&second);
    }
    /* A file cut short (a full disk, another program) is baked again. */
    CHECK(truncate(file, 100) == 0);
    if (bake_sphere(baker, cache, &third, &stats)) {
        CHECK(!stats.from_cache);
        struct stat info;
        CHECK(stat(file, &info) == 0 && info.st_size > 100);
        free_baked(&third);
    }
    /* Twenty older bakes beside it: the oldest go when a bake is saved. */
    for (int i = 0; i < 20; i++) {
        char old[4200];
        snprintf(old, sizeof old, "%s/bake-old%02d.bin", cache, i);
        CHECK(sf_test_write_file(old, "x"));
        struct utimbuf when = {1000 + i, 1000 + i};
        utime(old, &when);
    }
    char sphere[4096], oldest[4200], any[4096];
    snprintf(sphere, sizeof sphere, "%s", file);
    remove(sphere);
    if (bake_sphere(baker, cache, &third, &stats))
        free_baked(&third);
    CHECK(count_bakes(cache, any, sizeof any) == SF_BAKE_CACHE_FILES);
    snprintf(oldest, sizeof oldest, "%s/bake-old00.bin", cache);
    CHECK(sf_test_file_exists(sphere) && !sf_test_file_exists(oldest));
    free_baked(&first);
}

static void test_bad_settings(sf_mesh_baker *baker)
{
    sf_mesh mesh;
    start_mesh(&mesh);
    if (!add_patch(&mesh, &(patch){plane_at, {100}, {0, 0, 1, 1}, false}, 1))
        return;
    sf_error err = {0};
    sf_mesh_maps maps = {0};
    CHECK(!sf_mesh_bake(baker, &mesh, &(sf_mesh_bake_desc){.size = 8}, &maps, NULL, &err));
    CHECK(strstr(err.message, "bake size 8") != NULL);
    CHECK(!sf_mesh_bake(baker, &mesh, &(sf_mesh_bake_desc){.ao_distance_mm = -1}, &maps, NULL,
                        &err));
    CHECK(strstr(err.message, "AO distance -1 mm") != NULL);
    CHECK(!sf_mesh_bake(baker, &mesh, &(sf_mesh_bake_desc){.ao_rays = 100000}, &maps, NULL,
                        &err));
    CHECK(strstr(err.message, "AO rays 100000") != NULL);
    CHECK(maps.occlusion == 0);
    sf_mesh_free(&mesh);
}

int main(void)
{
    sf_error err = {0};
    sf_test_skin f;
    if (!sf_test_open_skin(&f))
        return sf_test_finish("test_mesh_bake");
    sf_mesh_baker *baker = sf_mesh_baker_create(&err);
    CHECK_MSG(baker, "%s", err.message);
    if (baker) {
        test_plane_is_open(baker, 64, 64);
        test_bowl(baker, 60, 1 - 0.6 * 0.6); /* D / 2R = 0.6 */
        test_bowl(baker, 200, 0.5);          /* past sqrt(2) R: only the rim's cone */
        test_upsampled(baker);
        test_closed_box(baker);
        test_slab_thickness(baker);
        test_sphere(baker);
        test_bad_settings(baker);
        test_occlusion_before_diffusion(&f, baker);
        test_cache(baker);
    }
    sf_mesh_baker_destroy(baker);
    sf_test_close_skin(&f);
    return sf_test_finish("test_mesh_bake");
}
