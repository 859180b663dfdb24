/* Environments: the irradiance spherical harmonics against a direct
 * integration, exact cases (a uniform environment and linear ones along y
 * and z), the studio's energy, and the equirectangular mapping and rotation
 * as the background pass shows them: a map whose texels hold their own
 * (u, v), looked at along known directions. */
#include "sf_colour.h"
#include "sf_environment.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* The mapping as sf_environment.h states it, solved for d: u = 0.5 +
 * atan2(d.z, d.x) / 2pi, v = 0.5 + asin(d.y) / pi, v = 1 at the top row. */
static void texel_direction(int x, int y, int width, int height, double d[3])
{
    double u = (x + 0.5) / width, v = 1 - (y + 0.5) / height;
    double longitude = (u - 0.5) * 2 * pi, latitude = (v - 0.5) * pi;
    d[0] = cos(latitude) * cos(longitude);
    d[1] = sin(latitude);
    d[2] = cos(latitude) * sin(longitude);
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
    sf_error err = {0};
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

/* Brighter toward +Z: L = 1 + 0.5 z, E(n) = pi + (pi/3) n.z. Unlike the
 * y ramp it sees the horizontal convention: the SH projection must give
 * each texel the direction the formula does. */
static void side_ramp(const double d[3], float out[3])
{
    out[0] = out[1] = out[2] = (float)(1.0 + 0.5 * d[2]);
}

/* Each texel holds its own texture coordinates from the formula: R = u,
 * G = v (1 at the top). */
static void own_uv(const double d[3], float out[3])
{
    out[0] = (float)(0.5 + atan2(d[2], d[0]) / (2 * pi));
    out[1] = (float)(0.5 + asin(d[1]) / pi);
    out[2] = 0;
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
    /* Linear along y and along z: E(n) = pi + (pi/3) n.axis. */
    static const struct {
        const char *file;
        void (*radiance)(const double d[3], float out[3]);
        int axis;
    } ramps[2] = {{"ramp_y.exr", sky_ramp, 1}, {"ramp_z.exr", side_ramp, 2}};
    for (int r = 0; r < 2; r++) {
        snprintf(path, sizeof path, "%s/%s", folder, ramps[r].file);
        if (!make_environment(path, 64, ramps[r].radiance, &e))
            continue;
        for (int i = 0; i < 6; i++) {
            float sh[3], n[3] = {(float)normals[i][0], (float)normals[i][1], (float)normals[i][2]};
            sf_environment_irradiance(&e, n, sh);
            CHECK_NEAR(sh[1], pi + pi / 3 * n[ramps[r].axis], pi * 2e-3);
        }
        sf_environment_free(&e);
    }

    /* The studio has a sun and soft boxes: nine coefficients smooth them,
     * so the SH is within 10% of the brightest direct value (Ramamoorthi and
     * Hanrahan report about 1% average, 9% worst, for real environments). */
    sf_error err = {0};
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

/* Renders the background only (the tiny sphere is out of view) from
 * the origin looking along `forward`; returns the centre pixel. */
static void centre_colour(sf_renderer *renderer, const float forward[3], float rotation,
                          float out[3])
{
    sf_scene scene;
    sf_scene_defaults(&scene);
    bool vertical = fabsf(forward[1]) > 0.99f;
    scene.camera = (sf_camera){.position = {0, 0, 0},
                               .target = {forward[0], forward[1], forward[2]},
                               .up = {0, vertical ? 0 : 1, vertical ? 1 : 0},
                               .fov_y_degrees = 20};
    scene.width = scene.height = 33;
    scene.environment_rotation_degrees = rotation;
    sf_render_settings settings = sf_render_settings_thesis_defaults();
    sf_error err = {0};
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
    sf_error err = {0};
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
    /* Out of every view below (a mesh must be set to draw). */
    for (uint32_t i = 0; i < far_away.vertex_count; i++) {
        far_away.vertices[i].position[0] += 30;
        far_away.vertices[i].position[1] -= 40;
        far_away.vertices[i].position[2] += 20;
    }
    CHECK(sf_renderer_set_mesh(renderer, &far_away, &err));
    sf_mesh_free(&far_away);
    /* Expected (u, v) straight from the formula: +X the centre column, +Z
     * u = 0.75, -Z u = 0.25, +Y the top row, -Y the bottom; one direction
     * off every axis. -X is the seam, where bilinear filtering blends
     * u = 0 and 1. */
    static const struct { float forward[3], rotation, u, v; } looks[] = {
        {{1, 0, 0}, 0, 0.5f, 0.5f},
        {{0, 0, 1}, 0, 0.75f, 0.5f},
        {{0, 0, -1}, 0, 0.25f, 0.5f},
        {{0.57735f, 0.57735f, 0.57735f}, 0, 0.625f, 0.695913f},
        {{-0.6f, -0.64f, -0.48f}, 0, 0.10738836f, 0.27893434f},
        {{0, 1, 0}, 0, -1, 1},
        {{0, -1, 0}, 0, -1, 0},
        /* Turned 90 degrees about +Y (counter-clockwise from above): what
         * was toward -Z (u = 0.25) is toward -X, what was toward +X (the
         * centre) toward -Z. */
        {{-1, 0, 0}, 90, 0.25f, 0.5f},
        {{0, 0, -1}, 90, 0.5f, 0.5f},
    };
    enum { MAP_HEIGHT = 64 };
    char path[4096];
    snprintf(path, sizeof path, "%s/own_uv.exr", folder);
    sf_environment e;
    if (renderer && make_environment(path, MAP_HEIGHT, own_uv, &e)) {
        CHECK(sf_renderer_set_environment(renderer, &e, &err));
        sf_environment_free(&e);
        for (size_t i = 0; i < sizeof looks / sizeof looks[0]; i++) {
            float c[3];
            centre_colour(renderer, looks[i].forward, looks[i].rotation, c);
            /* Bilinear filtering of a linear ramp returns the coordinate
             * itself; half floats hold it to 2^-11. At the poles the texel
             * centres nearest lie half a texel in. */
            bool pole = looks[i].u < 0;
            double v = pole ? (looks[i].v > 0.5 ? 1 - 0.5 / MAP_HEIGHT : 0.5 / MAP_HEIGHT)
                            : looks[i].v;
            CHECK_MSG((pole || fabs(c[0] - looks[i].u) < 1e-3) && fabs(c[1] - v) < 1e-3,
                      "looking %g,%g,%g turned %g: (u, v) = %g %g, expected %g %g",
                      looks[i].forward[0], looks[i].forward[1], looks[i].forward[2],
                      looks[i].rotation, c[0], c[1], looks[i].u, v);
        }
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
