/* The generator's source nodes (generator/nodes/: solid, gradient, fbm,
 * worley, voronoi, wrinkles, discs, image), each run on its own through
 * sf_generator_evaluate_node and read back, against a CPU reference where
 * one is short (the noise hash, noise.glsl's PCG3D, is rewritten here bit
 * for bit) and against invariants elsewhere:
 *  - solid: its colour, decoded to linear, everywhere;
 *  - gradient: the endpoints and midpoint of the ramp, along u and along v;
 *  - fbm: in [0, 1]; the same seed gives the same bits, another seed other
 *    values; it tiles (the seam differences are like neighbour differences);
 *    256 texels box-filtered to 64 match 64 texels;
 *  - worley: F1 matches a CPU F1 everywhere, is ~0 at the CPU's feature
 *    points and at most the half cell diagonal on a regular grid;
 *  - voronoi: each texel is its cell's colour (CPU nearest cell);
 *  - wrinkles: in [0, 1], tiles, varies far more across creases than along;
 *  - discs: covers exactly the CPU's discs; area and count match
 *    density * probability;
 *  - image: identity, offset, rotation and the three tilings move texels
 *    where they should.
 * Rows as read back: the first row is v = 0, texel (x, y) at uv
 * ((x + 0.5) / N, (y + 0.5) / N). */
#include "sf_colour.h"
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

static const double pi = 3.14159265358979323846;

static sf_generator *generator;
static const sf_colour_config *colour_config;

/* --- The parameters of a node: defaults, then named overrides. ----------- */

typedef struct node_params {
    const sf_node_type *type;
    float values[SF_NODE_MAX_PARAMS][4];
} node_params;

static node_params params_for(const char *type_name)
{
    node_params p = {sf_node_type_find(type_name), {{0}}};
    CHECK_MSG(p.type != NULL, "node type %s is not registered", type_name);
    for (int i = 0; p.type && i < SF_NODE_MAX_PARAMS && p.type->params[i].name; i++)
        memcpy(p.values[i], p.type->params[i].default_value, sizeof p.values[i]);
    return p;
}

static void set3(node_params *p, const char *name, float x, float y, float z)
{
    for (int i = 0; p->type && i < SF_NODE_MAX_PARAMS && p->type->params[i].name; i++)
        if (strcmp(p->type->params[i].name, name) == 0) {
            p->values[i][0] = x, p->values[i][1] = y, p->values[i][2] = z;
            return;
        }
    CHECK_MSG(0, "%s has no parameter %s", p->type ? p->type->name : "?", name);
}

static void set(node_params *p, const char *name, float value)
{
    set3(p, name, value, 0.0f, 0.0f);
}

/* RGBA floats, size*size*4, row 0 = v = 0; NULL (a failed check) on error. */
static float *evaluate(const node_params *p, int size, uint32_t seed)
{
    if (!p->type)
        return NULL;
    sf_error err = {0};
    unsigned texture = sf_generator_evaluate_node(generator, p->type,
                                                  p->values, NULL, size,
                                                  seed, &err);
    CHECK_MSG(texture != 0, "%s: %s", p->type->name, err.message);
    if (!texture)
        return NULL;
    size_t bytes = (size_t)size * (size_t)size * 4 * sizeof(float);
    float *pixels = malloc(bytes);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)bytes, pixels);
    glDeleteTextures(1, &texture);
    return pixels;
}

static float at(const float *pixels, int size, int x, int y, int channel)
{
    return pixels[((size_t)y * (size_t)size + (size_t)x) * 4 + (size_t)channel];
}

static void linear_colour(float r, float g, float b, float out[3])
{
    sf_error err = {0};
    out[0] = r, out[1] = g, out[2] = b;
    sf_image pixel = {1, 1, 3, SF_PIXEL_FLOAT, out};
    CHECK_MSG(sf_colour_to_scene_linear(colour_config, NULL, &pixel, &err), "%s", err.message);
}

/* --- noise.glsl's hash, bit for bit. -------------------------------------- */

static void pcg3d(uint32_t v[3])
{
    for (int i = 0; i < 3; i++)
        v[i] = v[i] * 1664525u + 1013904223u;
    for (int round = 0; round < 2; round++) {
        v[0] += v[1] * v[2];
        v[1] += v[2] * v[0];
        v[2] += v[0] * v[1];
        if (round == 0)
            for (int i = 0; i < 3; i++)
                v[i] ^= v[i] >> 16;
    }
}

/* noise_random3 of an already wrapped cell. */
static void random3(int cx, int cy, uint32_t seed, double out[3])
{
    uint32_t v[3] = {(uint32_t)cx, (uint32_t)cy, seed};
    pcg3d(v);
    for (int i = 0; i < 3; i++)
        out[i] = (double)(v[i] >> 8) / 16777216.0;
}

static int wrap(int c, int period)
{
    return ((c % period) + period) % period;
}

/* noise_worley on the CPU: F1, F2 (cells) and the nearest cell at p (cell
 * units). */
static void worley(double px, double py, int cells, double jitter, uint32_t seed,
                   double *f1, double *f2, int *cell_x, int *cell_y)
{
    *f1 = *f2 = 1e9;
    int bx = (int)floor(px), by = (int)floor(py);
    for (int y = -2; y <= 2; y++)
        for (int x = -2; x <= 2; x++) {
            int cx = bx + x, cy = by + y;
            double r[3];
            random3(wrap(cx, cells), wrap(cy, cells), seed, r);
            double dx = px - (cx + 0.5 + jitter * (r[0] - 0.5));
            double dy = py - (cy + 0.5 + jitter * (r[1] - 0.5));
            double d = sqrt(dx * dx + dy * dy);
            if (d < *f1) {
                *f2 = *f1, *f1 = d;
                *cell_x = wrap(cx, cells), *cell_y = wrap(cy, cells);
            } else if (d < *f2) {
                *f2 = d;
            }
        }
}

/* --- Statistics over a grey (channel 0) image. ---------------------------- */

static void range_of(const float *pixels, int size, float *lo, float *hi)
{
    *lo = 1e30f, *hi = -1e30f;
    for (int i = 0; i < size * size; i++) {
        *lo = fminf(*lo, pixels[i * 4]);
        *hi = fmaxf(*hi, pixels[i * 4]);
    }
}

/* Mean |difference| between neighbours one texel apart along x (dx = 1) or
 * y, inside the image, and across its seam (last column/row to the first). */
static void neighbour_differences(const float *pixels, int size, int dx, double *inside,
                                  double *seam)
{
    double sum = 0.0, seam_sum = 0.0;
    for (int a = 0; a < size; a++) {
        for (int b = 0; b + 1 < size; b++)
            sum += dx ? fabs(at(pixels, size, b + 1, a, 0) - at(pixels, size, b, a, 0))
                      : fabs(at(pixels, size, a, b + 1, 0) - at(pixels, size, a, b, 0));
        seam_sum += dx ? fabs(at(pixels, size, 0, a, 0) - at(pixels, size, size - 1, a, 0))
                       : fabs(at(pixels, size, a, 0, 0) - at(pixels, size, a, size - 1, 0));
    }
    *inside = sum / ((double)size * (size - 1));
    *seam = seam_sum / size;
}

/* Tiles: going from the last column to the first (past u = 1 onto u = 0)
 * changes values no more than a typical step inside (1.5x for noise). */
static void check_tiles(const char *what, const float *pixels, int size)
{
    for (int dx = 0; dx <= 1; dx++) {
        double inside, seam;
        neighbour_differences(pixels, size, dx, &inside, &seam);
        printf("%s: mean neighbour difference along %c %.4f, across the seam %.4f\n", what,
               dx ? 'u' : 'v', inside, seam);
        CHECK_MSG(seam <= 1.5 * inside, "%s does not tile along %c", what, dx ? 'u' : 'v');
    }
}

/* --- The nodes. ----------------------------------------------------------- */

static void test_solid(void)
{
    node_params p = params_for("solid");
    set3(&p, "colour", 0.8f, 0.35f, 0.1f);
    float expected[3];
    linear_colour(0.8f, 0.35f, 0.1f, expected);
    float *pixels = evaluate(&p, 16, 1);
    if (!pixels)
        return;
    double worst = 0.0;
    for (int i = 0; i < 16 * 16; i++) {
        /* Relative: one conversion to RGBA16F, 2^-10 (GL lets it truncate). */
        for (int c = 0; c < 3; c++)
            worst = fmax(worst, fabs(pixels[i * 4 + c] - expected[c]) / expected[c]);
        CHECK(pixels[i * 4 + 3] == 1.0f);
    }
    printf("solid: linear (%.4f %.4f %.4f), worst relative error %.2e\n", expected[0],
           expected[1], expected[2], worst);
    CHECK(worst <= 1.0 / 1024);
    free(pixels);
}

static void test_gradient(void)
{
    enum { N = 64 };
    float a[3], b[3];
    linear_colour(0.9f, 0.2f, 0.3f, a);
    linear_colour(0.1f, 0.6f, 0.8f, b);
    for (int vertical = 0; vertical <= 1; vertical++) {
        node_params p = params_for("gradient");
        set3(&p, "colour_a", 0.9f, 0.2f, 0.3f);
        set3(&p, "colour_b", 0.1f, 0.6f, 0.8f);
        set(&p, "angle", vertical ? 90.0f : 0.0f);
        float *pixels = evaluate(&p, N, 1);
        if (!pixels)
            return;
        double worst = 0.0;
        for (int i = 0; i < N; i++)
            for (int c = 0; c < 3; c++) {
                double t = (i + 0.5) / N; /* the ramp spans the square: t = u (or v) */
                double expected = a[c] + (b[c] - a[c]) * t;
                int x = vertical ? 7 : i, y = vertical ? i : 7;
                worst = fmax(worst, fabs(at(pixels, N, x, y, c) - expected));
            }
        /* Endpoints and midpoint, named, then every texel along the ramp. */
        int last = N - 1;
        for (int c = 0; c < 3; c++) {
            float first = vertical ? at(pixels, N, 3, 0, c) : at(pixels, N, 0, 3, c);
            float end = vertical ? at(pixels, N, 3, last, c) : at(pixels, N, last, 3, c);
            float mid = vertical ? 0.5f * (at(pixels, N, 3, N / 2 - 1, c) + at(pixels, N, 3, N / 2, c))
                                 : 0.5f * (at(pixels, N, N / 2 - 1, 3, c) + at(pixels, N, N / 2, 3, c));
            CHECK_NEAR(first, a[c] + (b[c] - a[c]) * (0.5 / N), 2e-3);
            CHECK_NEAR(end, b[c] + (a[c] - b[c]) * (0.5 / N), 2e-3);
            CHECK_NEAR(mid, 0.5 * (a[c] + b[c]), 2e-3);
        }
        printf("gradient (%s): worst error along the ramp %.2e\n", vertical ? "v" : "u", worst);
        CHECK(worst <= 2e-3);
        free(pixels);
    }
}

static void test_fbm(void)
{
    for (int basis = 0; basis <= 1; basis++) {
        const char *name = basis ? "fbm perlin" : "fbm value";
        node_params p = params_for("fbm");
        set(&p, "basis", (float)basis);
        set(&p, "scale", 8.0f);
        set(&p, "octaves", 5.0f);
        float *first = evaluate(&p, 256, 11), *again = evaluate(&p, 256, 11);
        float *other = evaluate(&p, 256, 12);
        if (!first || !again || !other)
            return;
        float lo, hi;
        range_of(first, 256, &lo, &hi);
        printf("%s: range [%.3f, %.3f]\n", name, lo, hi);
        CHECK(lo >= 0.0f && hi <= 1.0f);
        CHECK_MSG(hi - lo >= 0.3f, "%s is nearly flat", name);
        CHECK_MSG(memcmp(first, again, 256 * 256 * 4 * sizeof(float)) == 0,
                  "%s: the same seed gave different bits", name);
        double seed_difference = 0.0;
        for (int i = 0; i < 256 * 256; i++)
            seed_difference += fabs(first[i * 4] - other[i * 4]);
        seed_difference /= 256 * 256;
        printf("%s: mean difference between seeds 11 and 12 %.4f\n", name, seed_difference);
        CHECK(seed_difference >= 0.02);
        check_tiles(name, first, 256);
        free(first), free(again), free(other);

        /* Resolution independence: the same pattern at 64 and at 256 texels.
         * Few octaves (finest: 4 * 2^2 = 16 cycles per UV, 4 texels a cycle
         * at 64), so box filtering 4x4 blurs little: mean error <= 0.01,
         * worst <= 0.05. */
        set(&p, "scale", 4.0f);
        set(&p, "octaves", 3.0f);
        float *fine = evaluate(&p, 256, 5), *coarse = evaluate(&p, 64, 5);
        if (!fine || !coarse)
            return;
        double mean = 0.0, worst = 0.0;
        for (int y = 0; y < 64; y++)
            for (int x = 0; x < 64; x++) {
                double box = 0.0;
                for (int j = 0; j < 4; j++)
                    for (int i = 0; i < 4; i++)
                        box += at(fine, 256, 4 * x + i, 4 * y + j, 0) / 16.0;
                double d = fabs(box - at(coarse, 64, x, y, 0));
                mean += d / (64 * 64), worst = fmax(worst, d);
            }
        printf("%s: 256 box-filtered to 64 vs 64: mean error %.4f, worst %.4f\n", name, mean,
               worst);
        CHECK(mean <= 0.01 && worst <= 0.05);
        free(fine), free(coarse);
    }
}

static void test_worley(void)
{
    enum { N = 256, CELLS = 8 };
    const uint32_t seed = 7;
    node_params p = params_for("worley");
    set(&p, "cells", CELLS);
    set(&p, "jitter", 1.0f);
    set(&p, "mode", 0.0f);
    float *f1 = evaluate(&p, N, seed);
    set(&p, "mode", 1.0f);
    float *f2 = evaluate(&p, N, seed);
    set(&p, "mode", 2.0f);
    float *border = evaluate(&p, N, seed);
    if (!f1 || !f2 || !border)
        return;

    /* F1 against the CPU everywhere (half floats: 2^-11 relative). */
    double worst = 0.0, worst_modes = 0.0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            double d1, d2;
            int cx = 0, cy = 0;
            worley((x + 0.5) * CELLS / N, (y + 0.5) * CELLS / N, CELLS, 1.0, seed, &d1, &d2,
                   &cx, &cy);
            worst = fmax(worst, fabs(at(f1, N, x, y, 0) - d1));
            worst = fmax(worst, fabs(at(f2, N, x, y, 0) - d2));
            worst_modes = fmax(worst_modes, fabs(at(border, N, x, y, 0) -
                                                 (at(f2, N, x, y, 0) - at(f1, N, x, y, 0))));
        }
    printf("worley: worst |F1 - CPU|, |F2 - CPU| %.2e, |f2_minus_f1 - (F2 - F1)| %.2e\n", worst,
           worst_modes);
    CHECK(worst <= 2e-3);
    CHECK(worst_modes <= 2e-3);

    /* At each CPU feature point, the texel holding it is within half a texel
     * diagonal of the point: F1 <= sqrt(2) / 2 * CELLS / N = 0.022 cells. */
    double worst_at_points = 0.0;
    for (int cy = 0; cy < CELLS; cy++)
        for (int cx = 0; cx < CELLS; cx++) {
            double r[3];
            random3(cx, cy, seed, r);
            int x = (int)floor((cx + r[0]) / CELLS * N), y = (int)floor((cy + r[1]) / CELLS * N);
            worst_at_points = fmax(worst_at_points, at(f1, N, x, y, 0));
        }
    printf("worley: largest F1 at the %d feature points %.4f (bound %.4f)\n", CELLS * CELLS,
           worst_at_points, sqrt(0.5) * CELLS / N);
    CHECK(worst_at_points <= sqrt(0.5) * CELLS / N + 1e-3);
    free(f1), free(f2), free(border);

    /* Bounded by the cell size: with jitter 0 the points are the cell
     * centres and F1 peaks at the cell corners, sqrt(2) / 2 cells. */
    set(&p, "mode", 0.0f);
    set(&p, "jitter", 0.0f);
    float *grid = evaluate(&p, N, seed);
    if (!grid)
        return;
    float lo, hi;
    range_of(grid, N, &lo, &hi);
    /* Texel centres come no closer than half a texel diagonal (0.0221
     * cells here) to a cell's centre or corner. */
    double half_diagonal = sqrt(0.5) * CELLS / N;
    printf("worley: jitter 0: F1 in [%.4f, %.4f]; expected [%.4f, sqrt(2)/2 - %.4f = %.4f]\n",
           lo, hi, half_diagonal, half_diagonal, sqrt(0.5) - half_diagonal);
    CHECK_NEAR(lo, half_diagonal, 1e-3);
    CHECK_NEAR(hi, sqrt(0.5) - half_diagonal, 1e-3);
    free(grid);
}

static void test_voronoi(void)
{
    enum { N = 200, CELLS = 10 };
    const uint32_t seed = 3;
    float a[3], b[3];
    linear_colour(0.2f, 0.4f, 0.1f, a);
    linear_colour(0.9f, 0.5f, 0.7f, b);
    node_params p = params_for("voronoi");
    set(&p, "cells", CELLS);
    set(&p, "jitter", 0.8f);
    set(&p, "mode", 0.0f);
    set3(&p, "colour_a", 0.2f, 0.4f, 0.1f);
    set3(&p, "colour_b", 0.9f, 0.5f, 0.7f);
    set(&p, "edge_width", 0.0f);
    float *colours = evaluate(&p, N, seed);
    set(&p, "mode", 1.0f);
    set(&p, "height_min", 0.25f);
    set(&p, "height_max", 0.75f);
    float *heights = evaluate(&p, N, seed);
    set(&p, "edge_width", 0.1f);
    float *edged = evaluate(&p, N, seed);
    if (!colours || !heights || !edged)
        return;
    int wrong = 0, checked = 0, wrong_edges = 0;
    double worst = 0.0;
    float lo = 1.0f;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            double d1, d2, r[3];
            int cx = 0, cy = 0;
            worley((x + 0.5) * CELLS / N, (y + 0.5) * CELLS / N, CELLS, 0.8, seed, &d1, &d2,
                   &cx, &cy);
            lo = fminf(lo, at(edged, N, x, y, 0));
            if (d2 - d1 < 1e-3)
                continue; /* on a border: float rounding may pick either cell */
            random3(cx, cy, seed ^ 0x68E31DA4u, r);
            double error = fabs(at(heights, N, x, y, 0) - (0.25 + 0.5 * r[0]));
            for (int c = 0; c < 3; c++)
                error = fmax(error, fabs(at(colours, N, x, y, c) - (a[c] + (b[c] - a[c]) * r[0])));
            worst = fmax(worst, error);
            wrong += error > 2e-3;
            checked++;
            /* Away from the borders the edge darkening changes nothing. */
            if (0.5 * (d2 - d1) > 0.11)
                wrong_edges += fabs(at(edged, N, x, y, 0) - at(heights, N, x, y, 0)) > 1e-3;
        }
    printf("voronoi: %d of %d texels off their cell's colour or height (worst %.2e); "
           "edge_width 0.1: %d changed inside cells, darkest %.3f\n",
           wrong, checked, worst, wrong_edges, lo);
    CHECK(checked > N * N * 9 / 10);
    CHECK(wrong == 0);
    CHECK(wrong_edges == 0);
    CHECK(lo <= 0.02f);
    free(colours), free(heights), free(edged);
}

static void test_wrinkles(void)
{
    enum { N = 256 };
    for (int vertical = 0; vertical <= 1; vertical++) {
        node_params p = params_for("wrinkles");
        set(&p, "angle", vertical ? 90.0f : 0.0f);
        set(&p, "scale", 16.0f);
        set(&p, "anisotropy", 4.0f);
        set(&p, "octaves", 2.0f);
        float *pixels = evaluate(&p, N, 9);
        if (!pixels)
            return;
        float lo, hi;
        range_of(pixels, N, &lo, &hi);
        double along_u, along_v, seam;
        neighbour_differences(pixels, N, 1, &along_u, &seam);
        neighbour_differences(pixels, N, 0, &along_v, &seam);
        double along = vertical ? along_v : along_u, across = vertical ? along_u : along_v;
        printf("wrinkles (angle %d): range [%.3f, %.3f], mean step along the creases %.4f, "
               "across %.4f (ratio %.1f)\n",
               vertical ? 90 : 0, lo, hi, along, across, across / along);
        CHECK(lo >= 0.0f && hi <= 1.0f && hi - lo >= 0.5f);
        CHECK_MSG(across >= 2.0 * along, "creases are not stretched along the angle");
        check_tiles(vertical ? "wrinkles (angle 90)" : "wrinkles (angle 0)", pixels, N);
        free(pixels);
    }
    /* Any angle still tiles: the Gabor kernels repeat with their grid. */
    node_params p = params_for("wrinkles");
    set(&p, "angle", 33.0f);
    float *pixels = evaluate(&p, N, 9);
    if (pixels)
        check_tiles("wrinkles (angle 33)", pixels, N);
    free(pixels);
}

static void test_discs(void)
{
    enum { N = 512, CELLS = 16 };
    const uint32_t seed = 21;
    const double radius = 0.25, probability = 0.5;
    node_params p = params_for("discs");
    set(&p, "cells", CELLS);
    set(&p, "radius", (float)radius);
    set(&p, "radius_jitter", 0.0f);
    set(&p, "probability", (float)probability);
    set(&p, "softness", 0.0f);
    set(&p, "shape", 0.0f);
    float *mask = evaluate(&p, N, seed);
    set(&p, "shape", 2.0f);
    set(&p, "softness", 0.2f);
    float *rings = evaluate(&p, N, seed);
    if (!mask || !rings)
        return;
    /* The discs on the CPU: present where random.z < probability. */
    bool present[CELLS][CELLS];
    double cx[CELLS][CELLS], cy[CELLS][CELLS];
    int count = 0;
    for (int y = 0; y < CELLS; y++)
        for (int x = 0; x < CELLS; x++) {
            double r[3];
            random3(x, y, seed, r);
            present[y][x] = r[2] < probability;
            cx[y][x] = x + r[0], cy[y][x] = y + r[1];
            count += present[y][x];
        }
    int wrong = 0, covered = 0;
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            double px = (x + 0.5) * CELLS / N, py = (y + 0.5) * CELLS / N, nearest = 1e9;
            for (int j = -1; j <= 1; j++) /* the 3x3 cells around, wrapped */
                for (int i = -1; i <= 1; i++) {
                    int c = (int)floor(px) + i, r = (int)floor(py) + j;
                    int wc = wrap(c, CELLS), wr = wrap(r, CELLS);
                    if (present[wr][wc])
                        nearest = fmin(nearest, hypot(px - (cx[wr][wc] + c - wc),
                                                      py - (cy[wr][wc] + r - wr)) / radius);
                }
            bool inside = at(mask, N, x, y, 0) > 0.5f;
            covered += inside;
            if (fabs(nearest - 1.0) > 1e-3)
                wrong += inside != (nearest < 1.0);
        }
    double expected_count = probability * CELLS * CELLS;
    double sigma = sqrt(CELLS * CELLS * probability * (1.0 - probability));
    double area = (double)covered / (N * N), expected_area = expected_count * pi * radius * radius / (CELLS * CELLS);
    printf("discs: %d discs (density * probability = %.0f +- %.0f), area %.4f "
           "(expected %.4f), %d texels differ from the CPU discs\n",
           count, expected_count, sigma, area, expected_area, wrong);
    CHECK(fabs(count - expected_count) <= 4.0 * sigma);
    CHECK(fabs(area - expected_area) <= 0.1 * expected_area);
    CHECK(wrong == 0);
    /* Ring (sucker): a cup of 0.25 at the centre inside a rim near 1. */
    double centre = 0.0, rim = 0.0;
    for (int j = 0; j < CELLS; j++)
        for (int i = 0; i < CELLS; i++) {
            if (!present[j][i])
                continue;
            int x = (int)floor(cx[j][i] / CELLS * N), y = (int)floor(cy[j][i] / CELLS * N);
            int rx = (int)floor((cx[j][i] + 0.75 * radius) / CELLS * N) % N;
            centre += at(rings, N, x, y, 0) / count;
            rim += at(rings, N, rx, y, 0) / count;
        }
    printf("discs (ring): mean at the centres %.3f, at 0.75 radius %.3f\n", centre, rim);
    CHECK_NEAR(centre, 0.25, 0.03);
    CHECK(rim >= 0.9);
    free(mask), free(rings);
}

/* The image node samples whatever is bound at unit 8 (input_image). The
 * framework binds the file there; sf_generator_evaluate_node binds nothing
 * there for a node without inputs, so the test binds its own 8x8 image. */
static void test_image(void)
{
    enum { W = 8 };
    float source[W * W * 4];
    for (int y = 0; y < W; y++)
        for (int x = 0; x < W; x++) {
            float *s = source + (y * W + x) * 4;
            s[0] = (x + 1) / 8.0f, s[1] = (y + 1) / 8.0f, s[2] = (x * W + y) / 64.0f, s[3] = 1.0f;
        }
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, GL_RGBA32F, W, W);
    glTextureSubImage2D(texture, 0, 0, 0, W, W, GL_RGBA, GL_FLOAT, source);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
    glBindTextureUnit(8, texture);

    /* Each case: parameters and the output size; the loop says where output
     * texel (x, y) should read from in the source. */
    struct {
        const char *name;
        float scale, offset_u, rotation, tiling;
        int size;
    } cases[] = {
        {"identity", 1, 0, 0, 0, W},
        {"offset 0.25 u", 1, 0.25f, 0, 0, W},
        {"rotation 90", 1, 0, 90, 0, W},
        {"scale 2 repeat", 2, 0, 0, 0, 2 * W},
        {"scale 2 mirror", 2, 0, 0, 1, 2 * W},
        {"scale 2 clamp", 2, 0, 0, 2, 2 * W},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        node_params p = params_for("image");
        set(&p, "scale", cases[k].scale);
        set3(&p, "offset", cases[k].offset_u, 0.0f, 0.0f);
        set(&p, "rotation", cases[k].rotation);
        set(&p, "tiling", cases[k].tiling);
        int n = cases[k].size;
        float *pixels = evaluate(&p, n, 1);
        if (!pixels)
            break;
        double worst = 0.0;
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                int sx = x, sy = y;
                if (k == 1) /* moved +0.25 u: reads 2 texels to the left */
                    sx = (x + W - 2) % W;
                else if (k == 2) /* turned counter-clockwise: reads (v, 1 - u) */
                    sx = y, sy = W - 1 - x;
                else if (k >= 3) { /* st = 2 uv - 0.5: output 4..11 is the image */
                    int t[2] = {x - 4, y - 4};
                    for (int i = 0; i < 2; i++) {
                        if (k == 3)
                            t[i] = (t[i] + 2 * W) % W;
                        else if (k == 4)
                            t[i] = t[i] < 0 ? -1 - t[i] : (t[i] >= W ? 2 * W - 1 - t[i] : t[i]);
                        else
                            t[i] = t[i] < 0 ? 0 : (t[i] >= W ? W - 1 : t[i]);
                    }
                    sx = t[0], sy = t[1];
                }
                for (int c = 0; c < 4; c++)
                    worst = fmax(worst, fabs(at(pixels, n, x, y, c) - source[(sy * W + sx) * 4 + c]));
            }
        printf("image (%s): worst error %.2e\n", cases[k].name, worst);
        CHECK_MSG(worst <= 2e-3, "image (%s)", cases[k].name);
        free(pixels);
    }
    glBindTextureUnit(8, 0);
    glDeleteTextures(1, &texture);
}

int main(void)
{
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    printf("GL: %s\n", sf_gl_context_description(context));
    sf_colour_config *colour = sf_colour_config_load(&err);
    CHECK_MSG(colour != NULL, "%s", err.message);
    colour_config = colour;
    generator = colour ? sf_generator_create(colour, &err) : NULL;
    CHECK_MSG(generator != NULL, "%s", err.message);
    if (generator) {
        test_solid();
        test_gradient();
        test_fbm();
        test_worley();
        test_voronoi();
        test_wrinkles();
        test_discs();
        test_image();
    }
    sf_generator_destroy(generator);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return sf_test_finish("test_node_sources");
}
