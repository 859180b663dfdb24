/* The renderer with its screen-space effects off, against values known in
 * closed form, on a finely tessellated unit sphere seen through a known
 * camera. The light goes through the texture-space lightmap and back
 * through the G-buffer's UV, so these also check that round trip:
 *  - one directional light, albedo 1, no environment, no highlight: every
 *    sphere pixel is max(0, n.l) (Lambert; the light's intensity carries the
 *    1/pi, sf_scene.h), within 1%;
 *  - a point light: I cos / d^2 at the sphere's front;
 *  - the furnace test: a uniform environment of radiance 1 and albedo 1 give
 *    radiance 1 everywhere on the sphere (E = pi L, times albedo / pi);
 *  - the background shows the environment times its intensity;
 *  - a tangent-space normal map on a plane tilts the normal exactly as the
 *    mesh's tangent frame says (bitangent = w cross(n, t), pointing where
 *    v grows), so Lambert sees the tilted normal;
 *  - coverage: the visibility buffer (rasterised in compute for small
 *    triangles, the sphere's 65,536 among them) covers every pixel whose
 *    ray meets the sphere a little inside its silhouette, and none whose
 *    ray passes a little outside it: no crack between triangles, nothing
 *    drawn beside them. */
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl_context.h"
#include "sf_gl.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SIZE = 192 };

typedef struct fixture {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_texture_set white;
    sf_scene scene;
    sf_render_settings settings;
} fixture;

/* Where the camera ray of pixel (x, y) meets the unit sphere at the origin;
 * false if it misses or grazes (n.v < 0.25: the silhouette's pixels mix
 * sphere and background). */
static bool hit_sphere(const sf_camera *camera, int x, int y, float hit[3])
{
    float eye[3] = {camera->position[0], camera->position[1], camera->position[2]};
    /* The test camera looks down -z from +z with +y up. */
    float tan_half = tanf(0.5f * camera->fov_y_degrees * 3.14159265f / 180.0f);
    float ndc_x = 2.0f * (x + 0.5f) / SIZE - 1.0f, ndc_y = 1.0f - 2.0f * (y + 0.5f) / SIZE;
    float d[3] = {ndc_x * tan_half, ndc_y * tan_half, -1.0f};
    float length = sqrtf(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++)
        d[i] /= length;
    float b = eye[0] * d[0] + eye[1] * d[1] + eye[2] * d[2];
    float c = eye[0] * eye[0] + eye[1] * eye[1] + eye[2] * eye[2] - 1.0f;
    float discriminant = b * b - c;
    if (discriminant <= 0)
        return false;
    float t = -b - sqrtf(discriminant);
    for (int i = 0; i < 3; i++)
        hit[i] = eye[i] + t * d[i];
    float facing = -(hit[0] * d[0] + hit[1] * d[1] + hit[2] * d[2]);
    return facing > 0.25f;
}

static bool render(fixture *f, sf_image *out)
{
    sf_error err = {0};
    bool ok = sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err) &&
              sf_renderer_read_linear(f->renderer, out, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

static const float *pixel(const sf_image *image, int x, int y)
{
    return (const float *)image->pixels + 4 * ((size_t)y * image->width + x);
}

static void check_directional(fixture *f)
{
    const float toward[3] = {0.48f, 0.6f, 0.64f}; /* unit: 0.2304+0.36+0.4096 */
    f->scene.light_count = 1;
    f->scene.lights[0] = (sf_light){.type = SF_LIGHT_DIRECTIONAL,
                                    .direction = {-toward[0], -toward[1], -toward[2]},
                                    .colour = {1, 1, 1}, .intensity = 1};
    f->scene.environment_intensity = 0;
    sf_image image = {0};
    if (!render(f, &image))
        return;
    double worst = 0;
    int samples = 0;
    for (int y = 0; y < SIZE; y += 3)
        for (int x = 0; x < SIZE; x += 3) {
            float n[3];
            if (!hit_sphere(&f->scene.camera, x, y, n))
                continue;
            double expected = fmax(0.0, n[0] * toward[0] + n[1] * toward[1] + n[2] * toward[2]);
            const float *got = pixel(&image, x, y);
            /* 1% of the value, or of the brightest value near the
             * terminator where the value itself goes to 0. */
            double error = fabs(got[0] - expected) / fmax(expected, 0.1);
            for (int c = 1; c < 3; c++)
                CHECK(got[c] == got[0]);
            if (error > worst)
                worst = error;
            samples++;
        }
    printf("directional: %d samples, worst relative error %.4f%%\n", samples, 100 * worst);
    CHECK(samples > 500);
    CHECK(worst < 0.01);
    /* Background: the environment at intensity 0 is black. */
    CHECK(pixel(&image, 0, 0)[0] == 0.0f);
    sf_image_free(&image);
}

static void check_point(fixture *f)
{
    /* At (0, 0, 3), 2 units in front of the sphere's front point (0, 0, 1). */
    f->scene.light_count = 1;
    f->scene.lights[0] = (sf_light){.type = SF_LIGHT_POINT, .position = {0, 0, 3},
                                    .colour = {1, 1, 1}, .intensity = 8};
    f->scene.environment_intensity = 0;
    sf_image image = {0};
    if (!render(f, &image))
        return;
    CHECK_NEAR(pixel(&image, SIZE / 2, SIZE / 2)[0], 8.0 / 4.0, 0.02);
    sf_image_free(&image);
}

static void check_furnace(fixture *f, const char *folder)
{
    /* A uniform environment, written as an EXR and read back the way users
     * load theirs. */
    sf_image uniform = {0};
    sf_error err = {0};
    CHECK(sf_image_alloc(&uniform, 64, 32, 3, SF_PIXEL_FLOAT, &err));
    for (int i = 0; i < 64 * 32 * 3; i++)
        ((float *)uniform.pixels)[i] = 1.0f;
    char path[4096];
    snprintf(path, sizeof path, "%s/uniform.exr", folder);
    CHECK_MSG(sf_image_write(path, &uniform, NULL, &err), "%s", err.message);
    sf_image_free(&uniform);
    sf_environment environment = {0};
    CHECK_MSG(sf_environment_load(path, &environment, &err), "%s", err.message);
    CHECK(sf_renderer_set_environment(f->renderer, &environment, &err));
    sf_environment_free(&environment);

    f->scene.light_count = 0;
    f->scene.environment_intensity = 0.5f;
    sf_image image = {0};
    if (!render(f, &image))
        return;
    double worst = 0;
    for (int y = 0; y < SIZE; y += 4)
        for (int x = 0; x < SIZE; x += 4) {
            float n[3];
            if (hit_sphere(&f->scene.camera, x, y, n))
                worst = fmax(worst, fabs(pixel(&image, x, y)[1] - 0.5) / 0.5);
        }
    printf("furnace: worst relative error %.4f%%\n", 100 * worst);
    CHECK(worst < 0.01);
    CHECK_NEAR(pixel(&image, 0, 0)[0], 0.5, 0.5 * 0.002); /* background, half float */
    sf_image_free(&image);
}

/* The depth view: 1 on the background, less on the sphere. */
static void check_coverage(fixture *f)
{
    f->settings.view = SF_VIEW_DEPTH;
    sf_image image = {0};
    bool ok = render(f, &image);
    f->settings.view = SF_VIEW_FINAL;
    if (!ok)
        return;
    const sf_camera *camera = &f->scene.camera;
    float tan_half = tanf(0.5f * camera->fov_y_degrees * 3.14159265f / 180.0f);
    /* The sphere's silhouette, as an angle from the view axis, and a pixel's. */
    float eye = camera->position[2], edge = asinf(1.0f / eye);
    float pixel_angle = 2.0f * atanf(tan_half) / SIZE;
    int inside = 0, outside = 0, cracks = 0, spills = 0;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            float dx = (2.0f * (x + 0.5f) / SIZE - 1.0f) * tan_half;
            float dy = (1.0f - 2.0f * (y + 0.5f) / SIZE) * tan_half;
            float angle = atanf(sqrtf(dx * dx + dy * dy));
            float shown = pixel(&image, x, y)[0];
            /* Two pixels of margin: the tessellated sphere's silhouette lies
             * inside the round one by its facets' sag (under 0.1 pixel). */
            if (angle < edge - 2 * pixel_angle) {
                inside++;
                cracks += shown >= 1.0f;
            } else if (angle > edge + 2 * pixel_angle) {
                outside++;
                spills += shown < 1.0f;
            }
        }
    printf("coverage: %d pixels inside the silhouette, %d outside; %d uncovered, %d covered "
           "outside\n", inside, outside, cracks, spills);
    CHECK(inside > 5000 && outside > 5000);
    CHECK(cracks == 0);
    CHECK(spills == 0);
    sf_image_free(&image);
}

/* A plane seen from above with a 16-bit normal map that tilts every normal
 * by 40 degrees toward the tangent or the bitangent. */
static void check_normal_map(fixture *f, const char *folder)
{
    sf_error err = {0};
    sf_mesh plane;
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){.size = 2}, &plane, &err));
    const sf_vertex *v0 = &plane.vertices[0];
    float n[3] = {v0->normal[0], v0->normal[1], v0->normal[2]};
    float t[3] = {v0->tangent[0], v0->tangent[1], v0->tangent[2]};
    float b[3] = {v0->tangent[3] * (n[1] * t[2] - n[2] * t[1]),
                  v0->tangent[3] * (n[2] * t[0] - n[0] * t[2]),
                  v0->tangent[3] * (n[0] * t[1] - n[1] * t[0])};
    /* The bitangent points where v grows: compare with the UV gradient
     * along the first triangle's edges. */
    const sf_vertex *corner[3];
    for (int k = 0; k < 3; k++)
        corner[k] = &plane.vertices[plane.indices[k]];
    float best = 0;
    for (int k = 1; k < 3; k++) {
        float dv = corner[k]->uv[1] - corner[0]->uv[1];
        float along = 0;
        for (int c = 0; c < 3; c++)
            along += (corner[k]->position[c] - corner[0]->position[c]) * b[c];
        if (dv != 0)
            best = along * dv > 0 ? 1.0f : -1.0f;
    }
    CHECK_MSG(best > 0, "the plane's bitangent does not point where v grows");
    CHECK(sf_renderer_set_mesh(f->renderer, &plane, &err));
    sf_mesh_free(&plane);

    const float tilt = 40.0f * 3.14159265f / 180.0f;
    const float toward[3] = {0.3f, 0.8f, -0.52f}; /* not unit: normalised below */
    float length = sqrtf(toward[0] * toward[0] + toward[1] * toward[1] + toward[2] * toward[2]);
    sf_scene scene = f->scene;
    scene.camera = (sf_camera){.position = {0, 3, 0}, .target = {0, 0, 0},
                               .up = {0, 0, -1}, .fov_y_degrees = 30};
    scene.light_count = 1;
    scene.lights[0] = (sf_light){.type = SF_LIGHT_DIRECTIONAL,
                                 .direction = {-toward[0], -toward[1], -toward[2]},
                                 .colour = {1, 1, 1}, .intensity = 1};
    scene.environment_intensity = 0;
    for (int axis = 0; axis < 2; axis++) {
        /* Tangent-space normal (sin, 0, cos) or (0, sin, cos), stored as
         * n * 0.5 + 0.5 in a 16-bit PNG. */
        float tangent_space[3] = {axis == 0 ? sinf(tilt) : 0, axis == 1 ? sinf(tilt) : 0,
                                  cosf(tilt)};
        sf_image map = {0};
        CHECK(sf_image_alloc(&map, 4, 4, 3, SF_PIXEL_U16, &err));
        for (int i = 0; i < 16 * 3; i++)
            ((uint16_t *)map.pixels)[i] =
                (uint16_t)lrintf((tangent_space[i % 3] * 0.5f + 0.5f) * 65535.0f);
        char path[4096];
        snprintf(path, sizeof path, "%s/normal_%d.png", folder, axis);
        CHECK_MSG(sf_image_write(path, &map, NULL, &err), "%s", err.message);
        sf_image_free(&map);
        sf_texture_set set = f->white;
        CHECK_MSG(sf_texture_set_load_image(&set, SF_CHANNEL_NORMAL, path, f->colour, &err),
                  "%s", err.message);
        sf_renderer_set_texture_set(f->renderer, &set);
        double expected = 0;
        for (int c = 0; c < 3; c++) {
            float world = (axis == 0 ? t[c] : b[c]) * sinf(tilt) + n[c] * cosf(tilt);
            expected += world * toward[c] / length;
        }
        f->scene = scene;
        sf_image image = {0};
        if (render(f, &image)) {
            float got = pixel(&image, SIZE / 2, SIZE / 2)[0];
            printf("normal map, tilt toward %s: %.5f, expected %.5f\n",
                   axis ? "bitangent" : "tangent", got, expected);
            CHECK_NEAR(got, expected, 0.01 * expected);
            sf_image_free(&image);
        }
        sf_renderer_set_texture_set(f->renderer, &f->white);
        glDeleteTextures(1, &set.textures[SF_CHANNEL_NORMAL]);
    }
}

int main(void)
{
    fixture f = {0};
    sf_error err = {0};
    if (!sf_test_open_renderer(&f.context, &f.colour, &f.renderer))
        return sf_test_finish("test_render_analytic");

    sf_mesh sphere;
    CHECK(sf_mesh_make_sphere(&(sf_sphere_desc){.segments = 256, .rings = 128}, &sphere, &err));
    CHECK(sf_renderer_set_mesh(f.renderer, &sphere, &err));
    sf_mesh_free(&sphere);
    CHECK(sf_test_set_studio(f.renderer, 64));

    sf_texture_set_defaults(&f.white);
    for (int c = 0; c < 3; c++)
        f.white.constants[SF_CHANNEL_ALBEDO][c] = 1.0f;
    sf_renderer_set_texture_set(f.renderer, &f.white);
    sf_scene_defaults(&f.scene);
    f.scene.camera = (sf_camera){.position = {0, 0, 4}, .target = {0, 0, 0},
                                 .up = {0, 1, 0}, .fov_y_degrees = 35};
    f.scene.width = f.scene.height = SIZE;
    /* Lambert alone: no diffusion, occlusion, highlight or reflection, so
     * the lightmap's ambient + diffuse reaches the pixel as it is. A 1024
     * lightmap keeps the texture-space sampling error well under 1%. */
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.effects = (sf_effects){.bump = true};
    f.settings.lightmap_size = 1024;

    check_directional(&f);
    check_coverage(&f);
    check_point(&f);
    const char *folder = sf_test_tmpdir("render_analytic");
    check_normal_map(&f, folder);
    check_furnace(&f, folder);

    sf_test_close_renderer(f.context, f.colour, f.renderer);
    return sf_test_finish("test_render_analytic");
}
