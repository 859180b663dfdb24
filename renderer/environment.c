#include "sf_environment.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

/* Direction of the texel centre (x, y) of a width x height equirect map,
 * row 0 at the top (sf_environment.h: u = 0.5 + atan2(d.z, d.x) / 2 pi,
 * v = 0.5 + asin(d.y) / pi with v = 1 at the top row). */
static void texel_direction(int x, int y, int width, int height, double d[3])
{
    double phi = ((x + 0.5) / width - 0.5) * 2.0 * pi; /* atan2(d.z, d.x) */
    double theta = (y + 0.5) / height * pi;            /* acos(d.y), from the top */
    d[0] = sin(theta) * cos(phi);
    d[1] = cos(theta);
    d[2] = sin(theta) * sin(phi);
}

/* The real SH basis up to band 2 (Ramamoorthi and Hanrahan 2001, eq. 3),
 * written for any right-handed frame: the constants do not care which axis
 * is called z as long as projection and evaluation agree. */
static void sh_basis(const double d[3], double y[9])
{
    double x = d[0], yy = d[1], z = d[2];
    y[0] = 0.282095;
    y[1] = 0.488603 * yy;
    y[2] = 0.488603 * z;
    y[3] = 0.488603 * x;
    y[4] = 1.092548 * x * yy;
    y[5] = 1.092548 * yy * z;
    y[6] = 0.315392 * (3.0 * z * z - 1.0);
    y[7] = 1.092548 * x * z;
    y[8] = 0.546274 * (x * x - yy * yy);
}

/* Projects radiance onto the basis, then convolves with the clamped cosine:
 * E_lm = A_l L_lm with A_0 = pi, A_1 = 2 pi / 3, A_2 = pi / 4 (eq. 8). */
static void compute_irradiance_sh(sf_environment *environment)
{
    const sf_image *image = &environment->radiance;
    const float *pixels = image->pixels;
    double sums[9][3] = {{0}};
    for (int y = 0; y < image->height; y++) {
        double theta = (y + 0.5) / image->height * pi;
        double solid_angle = (2.0 * pi / image->width) * (pi / image->height) * sin(theta);
        for (int x = 0; x < image->width; x++) {
            double d[3], basis[9];
            texel_direction(x, y, image->width, image->height, d);
            sh_basis(d, basis);
            const float *texel = pixels + 3 * ((size_t)y * image->width + x);
            for (int k = 0; k < 9; k++)
                for (int c = 0; c < 3; c++)
                    sums[k][c] += basis[k] * texel[c] * solid_angle;
        }
    }
    static const double band_factor[9] = {
        3.14159265358979, 2.09439510239320, 2.09439510239320, 2.09439510239320,
        0.78539816339745, 0.78539816339745, 0.78539816339745, 0.78539816339745,
        0.78539816339745,
    };
    for (int k = 0; k < 9; k++)
        for (int c = 0; c < 3; c++)
            environment->irradiance_sh[k][c] = (float)(band_factor[k] * sums[k][c]);
}

void sf_environment_irradiance(const sf_environment *environment,
                               const float direction[3], float out[3])
{
    double d[3] = {direction[0], direction[1], direction[2]}, basis[9];
    sh_basis(d, basis);
    for (int c = 0; c < 3; c++) {
        double sum = 0;
        for (int k = 0; k < 9; k++)
            sum += basis[k] * environment->irradiance_sh[k][c];
        out[c] = (float)sum;
    }
}

bool sf_environment_load(const char *path, sf_environment *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    sf_image file = {0};
    if (!sf_image_read(path, &file, err))
        return false;
    if (file.width != 2 * file.height || file.channels < 3) {
        int width = file.width, height = file.height, channels = file.channels;
        sf_image_free(&file);
        return sf_error_set(err, "%s: expected an equirectangular RGB map (width = 2 x "
                            "height), got %dx%d with %d channel(s)",
                            path, width, height, channels);
    }
    sf_image as_float = {0};
    bool converted = sf_image_convert(&file, SF_PIXEL_FLOAT, &as_float, err);
    sf_image_free(&file);
    if (!converted)
        return sf_error_prefix(err, "%s", path);
    /* Keep RGB only. */
    if (!sf_image_alloc(&out->radiance, as_float.width, as_float.height, 3,
                        SF_PIXEL_FLOAT, err)) {
        sf_image_free(&as_float);
        return false;
    }
    const float *source = as_float.pixels;
    float *target = out->radiance.pixels;
    size_t count = (size_t)as_float.width * as_float.height;
    for (size_t i = 0; i < count; i++)
        for (int c = 0; c < 3; c++) {
            float value = source[i * as_float.channels + c];
            target[3 * i + c] = isfinite(value) && value > 0 ? value : 0.0f;
        }
    sf_image_free(&as_float);
    compute_irradiance_sh(out);
    return true;
}

/* --- The studio ----------------------------------------------------------- */

typedef struct soft_box {
    double direction[3];  /* toward the box's centre */
    double half_width;    /* angular half-sizes, radians */
    double half_height;
    double radiance;
} soft_box;

static void normalise(double d[3])
{
    double length = sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    for (int i = 0; i < 3; i++)
        d[i] /= length;
}

/* How much of a rectangular soft box covers direction d: 1 inside, a soft
 * falloff over 20% of its size at the edges (a diffuser's glow). */
static double soft_box_coverage(const soft_box *box, const double d[3])
{
    double forward[3] = {box->direction[0], box->direction[1], box->direction[2]};
    double along = d[0] * forward[0] + d[1] * forward[1] + d[2] * forward[2];
    if (along <= 0)
        return 0;
    /* right = up x forward with up = +Y; then box_up = forward x right */
    double right[3] = {forward[2], 0, -forward[0]};
    normalise(right);
    double up[3] = {forward[1] * right[2] - forward[2] * right[1],
                    forward[2] * right[0] - forward[0] * right[2],
                    forward[0] * right[1] - forward[1] * right[0]};
    double horizontal = atan2(d[0] * right[0] + d[1] * right[1] + d[2] * right[2], along);
    double vertical = atan2(d[0] * up[0] + d[1] * up[1] + d[2] * up[2], along);
    double edge_x = (fabs(horizontal) - box->half_width) / (0.2 * box->half_width);
    double edge_y = (fabs(vertical) - box->half_height) / (0.2 * box->half_height);
    double outside = fmax(edge_x, edge_y);
    return outside <= 0 ? 1.0 : exp(-4.0 * outside * outside);
}

bool sf_environment_make_studio(int height, sf_environment *out, sf_error *err)
{
    memset(out, 0, sizeof *out);
    if (height <= 0)
        height = 512;
    if (!sf_image_alloc(&out->radiance, 2 * height, height, 3, SF_PIXEL_FLOAT, err))
        return false;
    /* Where things are, seen from the default camera at +Z: the sun high to
     * the upper right in front, a large box to the front left (fill) and a
     * tall one behind to the right (rim). They are placed as world
     * directions and each texel asks texel_direction where it looks, so
     * they stay where they are whatever the equirect convention. */
    double sun[3] = {0.45, 0.62, 0.64};
    normalise(sun);
    const double sun_radius = 2.0 * pi / 180.0, sun_radiance = 60.0;
    soft_box boxes[2] = {
        {{-0.85, 0.25, 0.55}, 0.30, 0.40, 1.5},
        {{0.75, 0.20, -0.65}, 0.15, 0.45, 3.0},
    };
    for (int b = 0; b < 2; b++)
        normalise(boxes[b].direction);
    const double zenith[3] = {0.10, 0.13, 0.19}, horizon[3] = {0.32, 0.32, 0.31},
                 floor_colour[3] = {0.06, 0.055, 0.05};
    float *pixels = out->radiance.pixels;
    for (int y = 0; y < height; y++) {
        for (int x = 0; x < 2 * height; x++) {
            double d[3];
            texel_direction(x, y, 2 * height, height, d);
            double colour[3];
            /* Sky: horizon to zenith; below, a floor that fades in over a
             * few degrees so the horizon is soft. */
            double sky_blend = pow(fmax(d[1], 0.0), 0.6);
            double floor_blend = 1.0 - exp(-fmax(-d[1], 0.0) * 25.0);
            for (int c = 0; c < 3; c++) {
                double sky = horizon[c] + (zenith[c] - horizon[c]) * sky_blend;
                colour[c] = sky + (floor_colour[c] - sky) * floor_blend;
            }
            double sun_angle = acos(fmin(1.0, d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2]));
            if (sun_angle < sun_radius)
                for (int c = 0; c < 3; c++)
                    colour[c] += sun_radiance * (c == 2 ? 0.92 : 1.0);
            for (int b = 0; b < 2; b++) {
                double coverage = soft_box_coverage(&boxes[b], d);
                for (int c = 0; c < 3; c++)
                    colour[c] += coverage * boxes[b].radiance;
            }
            for (int c = 0; c < 3; c++)
                pixels[3 * ((size_t)y * 2 * height + x) + c] = (float)colour[c];
        }
    }
    compute_irradiance_sh(out);
    return true;
}

void sf_environment_free(sf_environment *environment)
{
    sf_image_free(&environment->radiance);
    memset(environment, 0, sizeof *environment);
}
