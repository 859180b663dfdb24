/* Environments: the irradiance spherical harmonics against a direct
 * integration, exact cases (a uniform and a linear environment), the
 * studio's energy, and the equirectangular mapping and rotation as the
 * background pass shows them. */
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* Same mapping as sf_environment.h states: u = 0.5 + atan(x, -z) / 2pi,
 * v = acos(y) / pi. */
static void texel_direction(int x, int y, int width, int height, double d[3])
{
    double phi = ((x + 0.5) / width - 0.5) * 2.0 * pi;
    double theta = (y + 0.5) / height * pi;
    d[0] = sin(theta) * sin(phi);
    d[1] = cos(theta);
    d[2] = -sin(theta) * cos(phi);
}

/* E(n) = integral of L(w) max(0, n.w) dw, summed over texels. */
static double direct_irradiance(const sf_environment *e, const double n[3], int channel)
{
    const sf_image *image = &e->radiance;
    double sum = 0;
    for (int y = 0; y < image->height; y++) {
        double theta = (y + 0.5) / image->height * pi;
        double solid_angle = (2 * pi / image->width) * (pi / image->height) * sin(theta);
        for (int x = 0; x < image->width; x++) {
            double d[3];
            texel_direction(x, y, image->width, image->height, d);
            double cosine = n[0] * d[0] + n[1] * d[1] + n[2] * d[2];
            if (cosine > 0)
                sum += ((const float *)image->pixels)[3 * ((size_t)y * image->width + x) + channel] *
                       cosine * solid_angle;
        }
    }
    return sum;
}

/* Writes an equirect made by `radiance` to an EXR and loads it back. */
static bool make_environment(const char *path, int height,
                             void (*radiance)(const double d[3], float out[3]),
                             sf_environment *out)
{
    sf_image image = {0};
    sf_error err = {{0}};
    if (!sf_image_alloc(&image, 2 * height, height, 3, SF_PIXEL_FLOAT, &err))
        return false;
    for (int y = 0; y < height; y++)
        for (int x = 0; x < 2 * height; x++) {
            double d[3];
            texel_direction(x, y, 2 * height, height, d);
            radiance(d, (float *)image.pixels + 3 * ((size_t)y * 2 * height + x));
        }
    bool ok = sf_image_write(path, &image, &(sf_image_write_desc){.file_type = SF_PIXEL_FLOAT},
                             &err) &&
              sf_environment_load(path, out, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_image_free(&image);
    return ok;
}

static void uniform(const double d[3], float out[3])
{
    (void)d;
    out[0] = out[1] = out[2] = 1.0f;
}

/* Brighter above: L = 1 + 0.5 y, within SH band 1, so its irradiance is
 * exact: E(n) = pi (1 + 0.5 * (2/3) n.y) = pi + (pi/3) n.y. */
static void sky_ramp(const double d[3], float out[3])
{
    out[0] = out[1] = out[2] = (float)(1.0 + 0.5 * d[1]);
}

/* Red in the map's middle (u in [0.45, 0.55]: toward -Z), green around
 * u = 0.75 (+X), blue elsewhere. */
static void markers(const double d[3], float out[3])
{
    double u = 0.5 + atan2(d[0], -d[2]) / (2 * pi);
    out[0] = fabs(u - 0.5) < 0.05;
    out[1] = fabs(u - 0.75) < 0.05;
    out[2] = !out[0] && !out[1];
}

static const double normals[6][3] = {
    {0, 1, 0}, {0, -1, 0}, {1, 0, 0}, {0, 0, 1}, {0.6, 0.0, -0.8}, {0.48, 0.6, 0.64}};

static void check_sh(const char *folder)
{
    char path[4096];
    sf_environment e;
    snprintf(path, sizeof path, "%s/uniform.exr", folder);
    if (make_environment(path, 32, uniform, &e)) {
        for (int i = 0; i < 6; i++) {
            float sh[3];
            sf_environment_irradiance(&e, (const float[3]){(float)normals[i][0],
                                                          (float)normals[i][1],
                                                          (float)normals[i][2]}, sh);
            CHECK_NEAR(sh[0], pi, pi * 2e-3);
        }
        sf_environment_free(&e);
    }
    snprintf(path, sizeof path, "%s/ramp.exr", folder);
    if (make_environment(path, 64, sky_ramp, &e)) {
        for (int i = 0; i < 6; i++) {
            float sh[3], n[3] = {(float)normals[i][0], (float)normals[i][1], (float)normals[i][2]};
            sf_environment_irradiance(&e, n, sh);
            CHECK_NEAR(sh[1], pi + pi / 3 * n[1], pi * 2e-3);
        }
        sf_environment_free(&e);
    }

    /* The studio has a sun and soft boxes: nine coefficients smooth them,
     * so the SH is within 10% of the brightest direct value (Ramamoorthi and
     * Hanrahan report about 1% average, 9% worst, for real environments). */
    sf_error err = {{0}};
    CHECK(sf_environment_make_studio(128, &e, &err));
    double brightest = 0, worst = 0;
    for (int i = 0; i < 6; i++)
        brightest = fmax(brightest, direct_irradiance(&e, normals[i], 0));
    for (int i = 0; i < 6; i++) {
        float sh[3], n[3] = {(float)normals[i][0], (float)normals[i][1], (float)normals[i][2]};
        sf_environment_irradiance(&e, n, sh);
        worst = fmax(worst, fabs(sh[0] - direct_irradiance(&e, normals[i], 0)) / brightest);
    }
    printf("studio: brightest irradiance %.3f, worst SH error %.2f%% of it\n", brightest,
           100 * worst);
    CHECK(worst < 0.10);
    /* A studio, not a void: irradiance from above exceeds that from the
     * floor, and every value is positive. */
    CHECK(direct_irradiance(&e, normals[0], 1) > 2 * direct_irradiance(&e, normals[1], 1));
    CHECK(direct_irradiance(&e, normals[1], 1) > 0);
    sf_environment_free(&e);
}

/* Renders the background only (the sphere is far behind the camera) from
 * the origin looking along `forward`; returns the centre pixel. */
static void centre_colour(sf_renderer *renderer, const float forward[3], float rotation,
                          float out[3])
{
    sf_scene scene;
    sf_scene_defaults(&scene);
    scene.camera = (sf_camera){.position = {0, 0, 0},
                               .target = {forward[0], forward[1], forward[2]},
                               .up = {0, 1, 0}, .fov_y_degrees = 20};
    scene.width = scene.height = 33;
    scene.environment_rotation_degrees = rotation;
    sf_render_settings settings = sf_render_settings_thesis_defaults();
    sf_error err = {{0}};
    sf_image image = {0};
    CHECK_MSG(sf_renderer_draw(renderer, &scene, &settings, &err) &&
                  sf_renderer_read_linear(renderer, &image, &err),
              "%s", err.message);
    const float *p = (const float *)image.pixels + 4 * (16 * 33 + 16);
    memcpy(out, p, 3 * sizeof(float));
    sf_image_free(&image);
}

static void check_mapping(const char *folder)
{
    sf_error err = {{0}};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context) {
        printf("SKIP: mapping checks: no GL context: %s\n", err.message);
        return;
    }
    sf_colour_config *colour = sf_colour_config_load(&err);
    sf_renderer *renderer = sf_renderer_create(&(sf_renderer_desc){.colour = colour}, &err);
    CHECK_MSG(renderer, "%s", err.message);
    sf_mesh far_away;
    CHECK(sf_mesh_make_sphere(&(sf_sphere_desc){.radius = 0.01f}, &far_away, &err));
    for (uint32_t i = 0; i < far_away.vertex_count; i++)
        far_away.vertices[i].position[2] += 50; /* behind the camera */
    CHECK(sf_renderer_set_mesh(renderer, &far_away, &err));
    sf_mesh_free(&far_away);
    char path[4096];
    snprintf(path, sizeof path, "%s/markers.exr", folder);
    sf_environment e;
    if (renderer && make_environment(path, 128, markers, &e)) {
        CHECK(sf_renderer_set_environment(renderer, &e, &err));
        sf_environment_free(&e);
        float c[3];
        centre_colour(renderer, (const float[3]){0, 0, -1}, 0, c);
        CHECK_MSG(c[0] > 0.99f && c[1] < 0.01f, "looking -Z: %g %g %g", c[0], c[1], c[2]);
        centre_colour(renderer, (const float[3]){1, 0, 0}, 0, c);
        CHECK_MSG(c[1] > 0.99f && c[0] < 0.01f, "looking +X: %g %g %g", c[0], c[1], c[2]);
        /* Turned 90 degrees about +Y (counter-clockwise from above), what
         * was toward -Z is toward -X. */
        centre_colour(renderer, (const float[3]){-1, 0, 0}, 90, c);
        CHECK_MSG(c[0] > 0.99f && c[1] < 0.01f, "rotated, looking -X: %g %g %g", c[0], c[1],
                  c[2]);
    }
    sf_renderer_destroy(renderer);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
}

int main(void)
{
    const char *folder = sf_test_tmpdir("environment");
    check_sh(folder);
    check_mapping(folder);
    return sf_test_finish("test_environment");
}
