/* Split-sum image-based specular (Karis 2013), its two tables driven
 * directly:
 *  - the prefiltered environment of a constant map is that constant at
 *    every roughness level, to 0.1% (half floats);
 *  - of a map with one tiny, very bright sun, the roughness 0.5 level has
 *    no blown-out texel: its maximum is a small fraction of the sun's
 *    radiance, no texel stands out of its neighbours, the 5x5 window about
 *    the maximum is smooth, and the integral over the sphere is the
 *    source's (filtered importance sampling, Krivanek and Colbert 2008);
 *  - the BRDF table: A + B <= 1 everywhere (the white furnace, F0 = 1),
 *    within 3% of 1 at low roughness away from grazing, and at five
 *    (n.v, roughness) points equal to a CPU quadrature of the same
 *    integral over half vectors, not importance sampled. */
#include "renderer_internal.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static const double pi = 3.14159265358979323846;

static double wall_seconds(void)
{
    struct timespec now;
    timespec_get(&now, TIME_UTC);
    return now.tv_sec + 1e-9 * now.tv_nsec;
}

/* An equirect source as the renderer makes one: RGBA16F, full mip chain,
 * repeating around the horizon. radiance: RGB floats, rows top-down. */
static GLuint make_source(sf_gpu *gpu, int width, const float *radiance)
{
    int levels = (int)log2(width) + 1;
    GLuint texture = sf_gpu_texture(gpu, GL_RGBA16F, width, width / 2, levels);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(texture, 0, 0, 0, width, width / 2, GL_RGB, GL_FLOAT, radiance);
    glGenerateTextureMipmap(texture);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    return texture;
}

/* Level `level` of a texture as RGBA floats (the caller frees). */
static float *read_level(GLuint texture, int level, int width, int height)
{
    size_t bytes = (size_t)width * height * 4 * sizeof(float);
    float *texels = malloc(bytes);
    glGetTextureImage(texture, level, GL_RGBA, GL_FLOAT, (GLsizei)bytes, texels);
    return texels;
}

/* The solid angle of a texel of row y in a width x height equirect. */
static double texel_solid_angle(int y, int width, int height)
{
    return (2 * pi / width) * (pi / height) * sin((y + 0.5) / height * pi);
}

static void check_constant(sf_gpu *gpu, const sf_pass_environment_prefilter *pass)
{
    /* The studio's size: the prefiltered base is capped at 512. */
    enum { WIDTH = 1024, BASE = 512 };
    float *radiance = malloc(sizeof(float) * 3 * WIDTH * WIDTH / 2);
    for (int i = 0; i < 3 * WIDTH * WIDTH / 2; i++)
        radiance[i] = 2.0f;
    GLuint source = make_source(gpu, WIDTH, radiance);
    glFinish();
    double start = wall_seconds();
    GLuint prefiltered = sf_pass_environment_prefilter_run(pass, gpu, source, WIDTH);
    glFinish();
    printf("prefiltering a %dx%d environment: %.1f ms\n", WIDTH, WIDTH / 2,
           1e3 * (wall_seconds() - start));
    GLint levels = 0;
    glGetTextureParameteriv(prefiltered, GL_TEXTURE_IMMUTABLE_LEVELS, &levels);
    CHECK(levels == SF_PREFILTER_LEVELS);
    double worst = 0;
    for (int k = 0; k < levels; k++) {
        int width = BASE >> k, height = BASE / 2 >> k;
        float *texels = read_level(prefiltered, k, width, height);
        for (int i = 0; i < width * height; i++)
            for (int c = 0; c < 3; c++)
                worst = fmax(worst, fabs(texels[4 * i + c] - 2.0) / 2.0);
        free(texels);
    }
    printf("constant environment: worst relative error over %d levels %.2e\n", levels, worst);
    CHECK(worst < 1e-3);
    sf_gpu_delete_texture(&prefiltered);
    sf_gpu_delete_texture(&source);
    free(radiance);
}

static void check_sun(sf_gpu *gpu, const sf_pass_environment_prefilter *pass)
{
    /* One texel at 30 degrees up, radiance 20000 (a half float holds it):
     * 1.4 degrees across, 1/4 of the sphere's 0.02%. */
    enum { WIDTH = 256, HEIGHT = WIDTH / 2, SUN_X = 96, SUN_Y = 42, LEVEL = 2 };
    const float sun = 20000.0f;
    float *radiance = calloc((size_t)3 * WIDTH * HEIGHT, sizeof(float));
    for (int c = 0; c < 3; c++)
        radiance[3 * (SUN_Y * WIDTH + SUN_X) + c] = sun;
    GLuint source = make_source(gpu, WIDTH, radiance);
    GLuint prefiltered = sf_pass_environment_prefilter_run(pass, gpu, source, WIDTH);
    /* Level 2 of 5: roughness 0.5. */
    int width = WIDTH >> LEVEL, height = HEIGHT >> LEVEL;
    float *texels = read_level(prefiltered, LEVEL, width, height);
    double source_energy = sun * texel_solid_angle(SUN_Y, WIDTH, HEIGHT), energy = 0, max = 0;
    int max_x = 0, max_y = 0;
    for (int y = 0; y < height; y++)
        for (int x = 0; x < width; x++) {
            double value = texels[4 * (y * width + x)];
            energy += value * texel_solid_angle(y, width, height);
            if (value > max)
                max = value, max_x = x, max_y = y;
        }
    /* No texel stands out of its 8 neighbours. Read through grid-aligned
     * mip boxes, a one-texel sun leaves the lobe's core lumpy (the peak
     * 1.35 times its neighbours' mean, the 5x5 window about it 1.43 times
     * its mean, on llvmpipe); plain importance sampling (every sample at
     * lod 0) leaves texels whose neighbours are all 0, a 5x5 max/mean of
     * 13.9, a maximum of 0.9% of the sun and 8.7% of the energy lost.
     * Texels under 1% of the maximum are left out of the ratio. */
    double worst_ratio = 0;
    for (int y = 1; y < height - 1; y++)
        for (int x = 0; x < width; x++) {
            double value = texels[4 * (y * width + x)], neighbours = 0;
            if (value < 0.01 * max)
                continue;
            for (int j = -1; j <= 1; j++)
                for (int i = -1; i <= 1; i++)
                    if (i || j)
                        neighbours += texels[4 * ((y + j) * width + (x + i + width) % width)];
            worst_ratio = fmax(worst_ratio, value / (neighbours / 8));
        }
    double window = 0;
    for (int j = -2; j <= 2; j++)
        for (int i = -2; i <= 2; i++)
            window += texels[4 * ((max_y + j) * width + (max_x + i + width) % width)];
    double window_ratio = max / (window / 25);
    printf("sun %g: roughness 0.5 maximum %.3g (%.2e of the sun) at %d,%d; worst texel over "
           "its neighbours' mean %.3f; 5x5 max/mean %.3f; energy %.4g, source %.4g (%.2f%%)\n",
           sun, max, max / sun, max_x, max_y, worst_ratio, window_ratio, energy, source_energy,
           100 * (energy / source_energy - 1));
    CHECK(max < 0.002 * sun);
    CHECK(worst_ratio < 1.6);
    CHECK(window_ratio < 2);
    CHECK(fabs(energy / source_energy - 1) < 0.03);
    free(texels);
    sf_gpu_delete_texture(&prefiltered);
    sf_gpu_delete_texture(&source);
    free(radiance);
}

/* Smith's height-correlated visibility G2 / (4 n.l n.v) for GGX (Heitz
 * 2014, eq. 99), as shaders/brdf_lut.glsl has it. */
static double visibility(double n_dot_v, double n_dot_l, double alpha)
{
    double a2 = alpha * alpha;
    return 0.5 / (n_dot_l * sqrt(n_dot_v * n_dot_v * (1 - a2) + a2) +
                  n_dot_v * sqrt(n_dot_l * n_dot_l * (1 - a2) + a2));
}

/* A and B by midpoint quadrature over half vectors h (dl = 4 v.h dh), on
 * a grid fine enough for GGX's peak at roughness 0.2 (alpha 0.04). */
static void cpu_brdf(double n_dot_v, double roughness, double out[2])
{
    enum { THETA_STEPS = 2048, PHI_STEPS = 512 };
    double alpha = roughness * roughness, a2 = alpha * alpha;
    double v[3] = {sqrt(1 - n_dot_v * n_dot_v), 0, n_dot_v};
    double d_theta = 0.5 * pi / THETA_STEPS, d_phi = 2 * pi / PHI_STEPS;
    out[0] = out[1] = 0;
    for (int t = 0; t < THETA_STEPS; t++) {
        double theta = (t + 0.5) * d_theta, c = cos(theta), s = sin(theta);
        double denominator = c * c * (a2 - 1) + 1;
        double distribution = a2 / (pi * denominator * denominator);
        for (int p = 0; p < PHI_STEPS; p++) {
            double phi = (p + 0.5) * d_phi;
            double h[3] = {s * cos(phi), s * sin(phi), c};
            double v_dot_h = v[0] * h[0] + v[2] * h[2];
            double n_dot_l = 2 * v_dot_h * h[2] - v[2];
            if (v_dot_h <= 0 || n_dot_l <= 0)
                continue;
            double f = distribution * visibility(n_dot_v, n_dot_l, alpha) * n_dot_l * 4 *
                       v_dot_h * s * d_theta * d_phi;
            double fc = pow(1 - v_dot_h, 5);
            out[0] += f * (1 - fc);
            out[1] += f * fc;
        }
    }
}

static void check_brdf_lut(sf_gpu *gpu)
{
    enum { SIZE = SF_BRDF_LUT_SIZE };
    sf_error err = {0};
    GLuint lut = 0;
    double start = wall_seconds();
    CHECK_MSG(sf_pass_brdf_lut_make(gpu, &lut, &err), "%s", err.message);
    glFinish();
    printf("BRDF table, %dx%d: %.1f ms (compiling included)\n", SIZE, SIZE,
           1e3 * (wall_seconds() - start));
    float *texels = read_level(lut, 0, SIZE, SIZE);
    double most = 0, least_smooth = 2;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            const float *ab = texels + 4 * (y * SIZE + x);
            most = fmax(most, ab[0] + ab[1]);
            if ((y + 0.5) / SIZE <= 0.2 && (x + 0.5) / SIZE >= 0.2)
                least_smooth = fmin(least_smooth, ab[0] + ab[1]);
        }
    printf("BRDF table: largest A + B %.4f; smallest at roughness <= 0.2, n.v >= 0.2: %.4f\n",
           most, least_smooth);
    /* 2^-11 for the half-float store. */
    CHECK(most <= 1 + 1.0 / 2048);
    CHECK(least_smooth > 0.97);
    static const int points[5][2] = {{31, 31}, {57, 13}, {12, 44}, {45, 63}, {6, 25}};
    double worst = 0;
    for (int i = 0; i < 5; i++) {
        int x = points[i][0], y = points[i][1];
        double expected[2];
        cpu_brdf((x + 0.5) / SIZE, (y + 0.5) / SIZE, expected);
        const float *ab = texels + 4 * (y * SIZE + x);
        printf("  n.v %.3f roughness %.3f: GPU A %.4f B %.4f, CPU A %.4f B %.4f\n",
               (x + 0.5) / SIZE, (y + 0.5) / SIZE, ab[0], ab[1], expected[0], expected[1]);
        worst = fmax(worst, fmax(fabs(ab[0] - expected[0]), fabs(ab[1] - expected[1])));
    }
    printf("BRDF table against the CPU: worst difference %.4f\n", worst);
    /* 4096 Hammersley samples a texel: 0.25% off the quadrature at grazing
     * n.v (1024 were 1.5% off there). */
    CHECK(worst < 0.005);
    free(texels);
    sf_gpu_delete_texture(&lut);
}

int main(void)
{
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    sf_gpu gpu = {{0}};
    sf_pass_environment_prefilter pass = {0};
    CHECK_MSG(sf_pass_environment_prefilter_create(&pass, &gpu, &err), "%s", err.message);
    if (pass.program) {
        check_constant(&gpu, &pass);
        check_sun(&gpu, &pass);
    }
    check_brdf_lut(&gpu);
    CHECK(glGetError() == GL_NO_ERROR);
    sf_pass_environment_prefilter_destroy(&pass);
    sf_gl_context_destroy(context);
    return sf_test_finish("test_environment_prefilter");
}
