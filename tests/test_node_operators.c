/* The generator's operator nodes (generator/nodes/, shaders/node_*.glsl),
 * each run on its own (sf_generator_evaluate_node) on small RGBA16F images
 * and compared with a CPU reference:
 *  - blend: every mode, with and without a mask, against the formulas in
 *    node_blend.glsl, computed from the half-rounded inputs and allowed one
 *    half-float ULP of the result (the output is RGBA16F);
 *  - levels on known values; colour_ramp at its stops, midpoints and beyond;
 *  - hsv: hue_shift 360 is the identity, 120 turns red to green;
 *  - blur keeps a constant and the mean, is symmetric about an impulse and
 *    wraps; warp by a constant field is a shift;
 *  - transform: identity, offset, 90 degree rotation, tile_count 2 repeats;
 *  - height_to_normal of a ramp h = u (or v): with the node's definition
 *    s = strength / 128 * dh/du and n = normalize(-s, 0, 1), so
 *    n.x = -s / sqrt(1 + s^2), n.z = 1 / sqrt(1 + s^2); the same at 32 and
 *    64 texels; a constant height is flat, (0.5, 0.5, 1);
 *  - curvature: flat and constant slope give 0.5; a bowl h = u^2 + v^2
 *    (centred) gives 0.5 - strength * 1.2 r^2 (the 9-point stencil is exact
 *    on quadratics), a dome the mirror image; everywhere equal to the CPU
 *    stencil with wrapping. */
#include "sf_colour.h"
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

enum { N = 32, MAX_SIZE = 64 };

static sf_generator *generator;
static sf_colour_config *colour;

/* Nearest binary16 value (round to nearest even), for normal and subnormal
 * halves: 11 significant bits, ULP 2^-24 at the bottom. */
static float half_ulp(float x)
{
    int e;
    frexpf(fabsf(x), &e);
    return ldexpf(1.0f, (e < -13 ? -13 : e) - 11);
}

static float half_round(float x)
{
    if (x == 0.0f)
        return x;
    float ulp = half_ulp(x);
    return nearbyintf(x / ulp) * ulp;
}

static uint32_t rng_state = 12345;
static float random01(void)
{
    rng_state = rng_state * 1664525u + 1013904223u;
    return (float)(rng_state >> 8) / 16777216.0f;
}

/* An image: size * size RGBA floats, row 0 at v = 0 (GL order). */
typedef struct image {
    int size;
    float p[MAX_SIZE * MAX_SIZE * 4];
} image;

static float *texel(image *img, int x, int y)
{
    x = ((x % img->size) + img->size) % img->size;
    y = ((y % img->size) + img->size) % img->size;
    return &img->p[(y * img->size + x) * 4];
}

static void fill_random(image *img, int size)
{
    img->size = size;
    for (int i = 0; i < size * size * 4; i++)
        img->p[i] = random01();
}

static void fill_constant(image *img, int size, float r, float g, float b, float a)
{
    img->size = size;
    for (int i = 0; i < size * size; i++) {
        float *t = &img->p[i * 4];
        t[0] = r, t[1] = g, t[2] = b, t[3] = a;
    }
}

/* Rounds the image to halves in place (so that the upload is exact and the
 * CPU reference sees what the GPU sees) and makes a texture of it. */
static GLuint upload(image *img)
{
    for (int i = 0; i < img->size * img->size * 4; i++)
        img->p[i] = half_round(img->p[i]);
    GLuint texture;
    glCreateTextures(GL_TEXTURE_2D, 1, &texture);
    glTextureStorage2D(texture, 1, GL_RGBA16F, img->size, img->size);
    glTextureSubImage2D(texture, 0, 0, 0, img->size, img->size, GL_RGBA, GL_FLOAT, img->p);
    glTextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_REPEAT);
    return texture;
}

typedef struct node {
    const sf_node_type *type;
    float params[SF_NODE_MAX_PARAMS][4];
} node;

static node node_defaults(const char *name)
{
    node n = {.type = sf_node_type_find(name)};
    CHECK_MSG(n.type, "node type %s is not registered", name);
    for (int i = 0; n.type && i < SF_NODE_MAX_PARAMS && n.type->params[i].name; i++)
        memcpy(n.params[i], n.type->params[i].default_value, sizeof n.params[i]);
    return n;
}

static void set(node *n, const char *param, float x, float y, float z)
{
    for (int i = 0; n->type && i < SF_NODE_MAX_PARAMS && n->type->params[i].name; i++)
        if (strcmp(n->type->params[i].name, param) == 0) {
            n->params[i][0] = x, n->params[i][1] = y, n->params[i][2] = z;
            return;
        }
    CHECK_MSG(0, "%s has no parameter %s", n->type ? n->type->name : "?", param);
}

/* Runs the node on the inputs (0-terminated up to 4) into out. */
static bool run(const node *n, const GLuint *inputs, int size, image *out)
{
    sf_error err = {0};
    out->size = size;
    if (!n->type)
        return false;
    GLuint texture = sf_generator_evaluate_node(generator, n->type, n->params, inputs, size,
                                                1, &err);
    CHECK_MSG(texture, "%s: %s", n->type->name, err.message);
    if (!texture)
        return false;
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)sizeof out->p, out->p);
    glDeleteTextures(1, &texture);
    return glGetError() == GL_NO_ERROR;
}

/* How many channels of got differ from want by more than tolerance (or one
 * half ULP of want, whichever is larger); reports the first. */
static int compare(const char *what, image *got, image *want, float tolerance)
{
    int bad = 0;
    for (int i = 0; i < got->size * got->size * 4; i++) {
        float limit = fmaxf(tolerance, half_ulp(want->p[i]));
        if (!(fabsf(got->p[i] - want->p[i]) <= limit)) {
            if (!bad)
                fprintf(stderr, "%s: texel (%d, %d) channel %d: got %.9g, want %.9g\n", what,
                        i / 4 % got->size, i / 4 / got->size, i % 4, got->p[i], want->p[i]);
            bad++;
        }
    }
    CHECK_MSG(bad == 0, "%s: %d channel(s) differ", what, bad);
    return bad;
}

/* ---- blend -------------------------------------------------------------- */

static float blend_channel(int mode, float a, float b, float ar, float br, float contrast)
{
    switch (mode) {
    case 1: return a * b;
    case 2: return 1.0f - (1.0f - a) * (1.0f - b);
    case 3: return a < 0.5f ? 2.0f * a * b : 1.0f - 2.0f * (1.0f - a) * (1.0f - b);
    case 4: return a + b;
    case 5: return a - b;
    case 6: return fminf(a, b);
    case 7: return fmaxf(a, b);
    case 8: {
        float w = fmaxf(1.0f - contrast, 1.0f / 256.0f);
        float t = fminf(fmaxf((br - ar) / w + 0.5f, 0.0f), 1.0f);
        return a * (1.0f - t) + b * t;
    }
    default: return b;
    }
}

static void test_blend(void)
{
    static image a, b, mask, got, want;
    fill_random(&a, N);
    fill_random(&b, N);
    fill_random(&mask, N);
    GLuint ta = upload(&a), tb = upload(&b), tm = upload(&mask);
    const char *const *modes = NULL;
    node n = node_defaults("blend");
    if (n.type)
        modes = n.type->params[0].choices;
    for (int mode = 0; modes && modes[mode]; mode++) {
        for (int masked = 0; masked < 2; masked++) {
            const float opacity = 0.75f, contrast = mode == 8 && masked ? 0.75f : 0.5f;
            set(&n, "mode", (float)mode, 0, 0);
            set(&n, "opacity", opacity, 0, 0);
            set(&n, "contrast", contrast, 0, 0);
            const GLuint inputs[] = {ta, tb, masked ? tm : 0, 0};
            if (!run(&n, inputs, N, &got))
                continue;
            want.size = N;
            for (int i = 0; i < N * N; i++) {
                const float *pa = &a.p[i * 4], *pb = &b.p[i * 4];
                float o = fminf(fmaxf(opacity * (masked ? mask.p[i * 4] : 1.0f), 0.0f), 1.0f);
                for (int c = 0; c < 3; c++) {
                    float f = blend_channel(mode, pa[c], pb[c], pa[0], pb[0], contrast);
                    want.p[i * 4 + c] = pa[c] * (1.0f - o) + f * o;
                }
                want.p[i * 4 + 3] = pa[3] * (1.0f - o) + pb[3] * o;
            }
            char what[64];
            snprintf(what, sizeof what, "blend %s%s", modes[mode], masked ? " masked" : "");
            if (compare(what, &got, &want, 0.0f) == 0)
                printf("%-28s exact to one half ULP (%d texels)\n", what, N * N);
        }
    }
    /* height_blend at contrast 1 picks the higher of the two (a hard edge). */
    set(&n, "mode", 8, 0, 0);
    set(&n, "opacity", 1, 0, 0);
    set(&n, "contrast", 1, 0, 0);
    if (run(&n, (GLuint[]){ta, tb, 0, 0}, N, &got)) {
        int wrong = 0;
        for (int i = 0; i < N * N; i++) {
            float d = b.p[i * 4] - a.p[i * 4];
            if (fabsf(d) > 1.0f / 256)
                wrong += got.p[i * 4 + 1] != (d > 0 ? b.p[i * 4 + 1] : a.p[i * 4 + 1]);
        }
        CHECK_MSG(wrong == 0, "height_blend contrast 1: %d texels not the higher input", wrong);
    }
    glDeleteTextures(1, &ta);
    glDeleteTextures(1, &tb);
    glDeleteTextures(1, &tm);
}

/* ---- levels, colour_ramp, hsv -------------------------------------------- */

static void test_levels(void)
{
    static image in, got;
    const float x[] = {0.0f, 0.25f, 0.5f, 0.75f, 1.0f, 0.375f};
    /* in [0.25, 0.75] -> [0.1, 0.9], gamma 2: t = (x - 0.25) / 0.5, out = 0.1 + 0.8 sqrt(t) */
    const float want[] = {0.1f, 0.1f, 0.1f + 0.8f * sqrtf(0.5f), 0.9f, 0.9f, 0.1f + 0.8f * 0.5f};
    fill_constant(&in, N, 0, 0, 0, 0.5f);
    for (int i = 0; i < 6; i++)
        texel(&in, i, 0)[0] = texel(&in, i, 0)[1] = texel(&in, i, 0)[2] = x[i];
    GLuint t = upload(&in);
    node n = node_defaults("levels");
    set(&n, "in_low", 0.25f, 0, 0);
    set(&n, "in_high", 0.75f, 0, 0);
    set(&n, "gamma", 2, 0, 0);
    set(&n, "out_low", 0.1f, 0, 0);
    set(&n, "out_high", 0.9f, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        for (int i = 0; i < 6; i++)
            for (int c = 0; c < 3; c++)
                CHECK_NEAR(texel(&got, i, 0)[c], want[i], 2 * half_ulp(want[i]));
        CHECK(texel(&got, 0, 0)[3] == 0.5f); /* alpha passes through */
        printf("levels                       known values within 2 half ULPs\n");
    }
    glDeleteTextures(1, &t);
}

static void test_colour_ramp(void)
{
    static image in, got;
    const float srgb[4][3] = {{1, 0, 0}, {0.5f, 0.2f, 0.8f}, {0, 0, 1}, {1, 1, 1}};
    const float stops[4] = {0.0f, 0.25f, 0.5f, 1.0f};
    float linear[4][3];
    memcpy(linear, srgb, sizeof linear);
    sf_error err = {0};
    sf_image pixels = {4, 1, 3, SF_PIXEL_FLOAT, linear};
    CHECK_MSG(sf_colour_to_scene_linear(colour, NULL, &pixels, &err), "%s", err.message);
    /* Positions probed: each stop, each midpoint, below and above. */
    const float x[] = {0.0f, 0.25f, 0.5f, 1.0f, 0.125f, 0.375f, 0.75f, -0.5f, 1.5f};
    const float seg[][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {0, 0.5f}, {1, 0.5f}, {2, 0.5f},
                            {0, 0}, {3, 0}};
    fill_constant(&in, N, 0, 0, 0, 1);
    for (int i = 0; i < 9; i++)
        texel(&in, i, 0)[0] = x[i];
    GLuint t = upload(&in);
    node n = node_defaults("colour_ramp");
    set(&n, "stop_count", 4, 0, 0);
    for (int s = 0; s < 4; s++) {
        char name[32];
        snprintf(name, sizeof name, "position_%d", s);
        set(&n, name, stops[s], 0, 0);
        snprintf(name, sizeof name, "colour_%d", s);
        set(&n, name, srgb[s][0], srgb[s][1], srgb[s][2]);
    }
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        for (int i = 0; i < 9; i++) {
            int s = (int)seg[i][0];
            float f = seg[i][1];
            for (int c = 0; c < 3; c++) {
                float want = f == 0 ? linear[s][c] : linear[s][c] * (1 - f) + linear[s + 1][c] * f;
                CHECK_NEAR(texel(&got, i, 0)[c], want, half_ulp(want) + 1e-6);
            }
            CHECK(texel(&got, i, 0)[3] == 1.0f);
        }
    }
    /* Three stops: past stop 2 the colour stays colour_2, whatever colour_3 is. */
    set(&n, "stop_count", 3, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        for (int c = 0; c < 3; c++) {
            CHECK_NEAR(texel(&got, 6, 0)[c], linear[2][c], half_ulp(linear[2][c]) + 1e-6);
            CHECK_NEAR(texel(&got, 3, 0)[c], linear[2][c], half_ulp(linear[2][c]) + 1e-6);
        }
    printf("colour_ramp                  stops, midpoints, ends within one half ULP\n");
    glDeleteTextures(1, &t);
}

static void test_hsv(void)
{
    static image in, got, want;
    fill_random(&in, N);
    texel(&in, 0, 0)[0] = 1, texel(&in, 0, 0)[1] = 0, texel(&in, 0, 0)[2] = 0; /* red */
    texel(&in, 1, 0)[0] = texel(&in, 1, 0)[1] = texel(&in, 1, 0)[2] = 0.5f;   /* grey */
    GLuint t = upload(&in);
    node n = node_defaults("hsv");
    set(&n, "hue_shift", 360, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        if (compare("hsv hue_shift 360", &got, &in, 4e-6f) == 0)
            printf("hsv hue_shift 360            identity to one half ULP (or 4e-6)\n");
    set(&n, "hue_shift", 120, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        CHECK_NEAR(texel(&got, 0, 0)[0], 0.0, 1e-3);
        CHECK_NEAR(texel(&got, 0, 0)[1], 1.0, 1e-3);
        CHECK_NEAR(texel(&got, 0, 0)[2], 0.0, 1e-3);
        CHECK_NEAR(texel(&got, 1, 0)[1], 0.5, 1e-3); /* grey has no hue */
    }
    /* saturation 0, value 0.5: grey at half the brightest channel. */
    set(&n, "hue_shift", 0, 0, 0);
    set(&n, "saturation", 0, 0, 0);
    set(&n, "value", 0.5f, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        want = in;
        for (int i = 0; i < N * N; i++) {
            float *p = &want.p[i * 4];
            float v = 0.5f * fmaxf(p[0], fmaxf(p[1], p[2]));
            p[0] = p[1] = p[2] = v;
        }
        compare("hsv saturation 0 value 0.5", &got, &want, 0.0f);
    }
    glDeleteTextures(1, &t);
}

/* ---- blur, warp, transform ----------------------------------------------- */

static double mean(const image *img, int channel)
{
    double sum = 0;
    for (int i = 0; i < img->size * img->size; i++)
        sum += img->p[i * 4 + channel];
    return sum / (img->size * img->size);
}

static void test_blur(void)
{
    static image in, got;
    node n = node_defaults("blur");
    set(&n, "radius", 0.05f, 0, 0); /* 3.2 texels at 64 */

    fill_constant(&in, MAX_SIZE, 0.3f, 0.6f, 0.9f, 1.0f);
    GLuint t = upload(&in);
    if (run(&n, (GLuint[]){t, 0}, MAX_SIZE, &got))
        compare("blur of a constant", &got, &in, 0.0f);
    glDeleteTextures(1, &t);

    /* Values in [0.25, 0.5), where a half's ULP is 2^-12 throughout (a blur
     * stays in that range): rounding the output to halves moves the mean by
     * less than that ULP, even where stores truncate (llvmpipe does). */
    fill_random(&in, MAX_SIZE);
    for (int i = 0; i < MAX_SIZE * MAX_SIZE * 4; i++)
        in.p[i] = 0.25f + 0.25f * in.p[i];
    t = upload(&in);
    if (run(&n, (GLuint[]){t, 0}, MAX_SIZE, &got)) {
        for (int c = 0; c < 4; c++)
            CHECK_NEAR(mean(&got, c), mean(&in, c), 1.0 / 4096);
        double var_in = 0, var_out = 0, m = mean(&in, 0);
        for (int i = 0; i < MAX_SIZE * MAX_SIZE; i++) {
            var_in += (in.p[i * 4] - m) * (in.p[i * 4] - m);
            var_out += (got.p[i * 4] - m) * (got.p[i * 4] - m);
        }
        CHECK_MSG(var_out < 0.25 * var_in, "blur: variance %g of %g", var_out, var_in);
        printf("blur                         mean %.6f -> %.6f, variance x %.4f\n",
               mean(&in, 0), mean(&got, 0), var_out / var_in);
    }
    glDeleteTextures(1, &t);

    /* An impulse at (0, 0): symmetric in x, in y and across the diagonal,
     * largest at the impulse, and wrapped onto the far edges. */
    fill_constant(&in, MAX_SIZE, 0, 0, 0, 1);
    texel(&in, 0, 0)[0] = 1;
    t = upload(&in);
    if (run(&n, (GLuint[]){t, 0}, MAX_SIZE, &got)) {
        float peak = texel(&got, 0, 0)[0], worst = 0;
        for (int y = -5; y <= 5; y++)
            for (int x = -5; x <= 5; x++) {
                float v = texel(&got, x, y)[0];
                worst = fmaxf(worst, fabsf(v - texel(&got, -x, y)[0]));
                worst = fmaxf(worst, fabsf(v - texel(&got, x, -y)[0]));
                worst = fmaxf(worst, fabsf(v - texel(&got, y, x)[0]));
                CHECK(v <= peak);
            }
        CHECK_MSG(worst <= 1e-3 * peak, "blur: asymmetry %g of peak %g", worst, peak);
        CHECK(texel(&got, MAX_SIZE - 1, 0)[0] > 0.1f * peak); /* wrapped */
        printf("blur impulse                 peak %.5f, largest asymmetry %.2g\n", peak, worst);
    }
    glDeleteTextures(1, &t);
}

static void test_warp(void)
{
    static image in, by, got, want;
    fill_random(&in, N);
    fill_constant(&by, N, 0.75f, 0.5f, 0.5f, 1.0f);
    GLuint t = upload(&in), tb = upload(&by);
    node n = node_defaults("warp");
    set(&n, "strength", 1.0f / 16, 0, 0); /* (0.75 - 0.5) * 2 / 16 = 1/32: one texel in u */
    if (run(&n, (GLuint[]){t, tb, 0}, N, &got)) {
        want.size = N;
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++)
                memcpy(texel(&want, x, y), texel(&in, x + 1, y), 4 * sizeof(float));
        compare("warp by a constant field", &got, &want, 0.0f);
    }
    glDeleteTextures(1, &t);
    glDeleteTextures(1, &tb);
}

static void test_transform(void)
{
    static image in, got, want;
    fill_random(&in, N);
    want.size = N;
    GLuint t = upload(&in);
    node n = node_defaults("transform");
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        compare("transform identity", &got, &in, 0.0f);

    set(&n, "offset", 0.25f, 0, 0); /* the image moves right by 8 texels */
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++)
                memcpy(texel(&want, x, y), texel(&in, x - 8, y), 4 * sizeof(float));
        compare("transform offset 0.25", &got, &want, 0.0f);
    }

    set(&n, "offset", 0, 0, 0);
    set(&n, "rotation", 90, 0, 0); /* counter-clockwise: out(u, v) = in(v, 1 - u) */
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++)
                memcpy(texel(&want, x, y), texel(&in, y, N - 1 - x), 4 * sizeof(float));
        compare("transform rotation 90", &got, &want, 1e-3f);
    }

    /* tile_count 2: the image twice in u and v. Output texel x samples the
     * input at texel 2x + 0.5, halfway between texels 2x and 2x + 1. */
    set(&n, "rotation", 0, 0, 0);
    set(&n, "tile_count", 2, 0, 0);
    if (run(&n, (GLuint[]){t, 0}, N, &got)) {
        int repeats = 0;
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++) {
                for (int c = 0; c < 4; c++)
                    texel(&want, x, y)[c] =
                        0.25f * (texel(&in, 2 * x, 2 * y)[c] + texel(&in, 2 * x + 1, 2 * y)[c] +
                                 texel(&in, 2 * x, 2 * y + 1)[c] +
                                 texel(&in, 2 * x + 1, 2 * y + 1)[c]);
                repeats += memcmp(texel(&got, x, y), texel(&got, x + N / 2, y), 16) == 0 &&
                           memcmp(texel(&got, x, y), texel(&got, x, y + N / 2), 16) == 0;
            }
        CHECK_MSG(repeats == N * N, "tile_count 2: %d of %d texels repeat", repeats, N * N);
        if (compare("transform tile_count 2", &got, &want, 1e-3f) == 0 && repeats == N * N)
            printf("transform                    identity, offset, rotation, tile_count 2 ok\n");
    }
    glDeleteTextures(1, &t);
}

/* ---- height_to_normal, curvature ----------------------------------------- */

static void test_height_to_normal(void)
{
    static image in, got;
    node n = node_defaults("height_to_normal");
    const float strength = 64;
    set(&n, "strength", strength, 0, 0);
    /* s = strength / 128 per UV unit of slope; the ramp's slope is 1. */
    const double s = strength / 128.0, nx = -s / sqrt(1 + s * s), nz = 1 / sqrt(1 + s * s);
    for (int size = N; size <= MAX_SIZE; size *= 2) {
        for (int axis = 0; axis < 2; axis++) {
            in.size = size;
            for (int y = 0; y < size; y++)
                for (int x = 0; x < size; x++) {
                    float h = ((axis ? y : x) + 0.5f) / (float)size;
                    float *p = texel(&in, x, y);
                    p[0] = p[1] = p[2] = h, p[3] = 1;
                }
            GLuint t = upload(&in);
            if (run(&n, (GLuint[]){t, 0}, size, &got)) {
                /* Away from the wrap, where the ramp jumps from 1 to 0. */
                for (int y = 1; y < size - 1; y++)
                    for (int x = 1; x < size - 1; x++) {
                        const float *p = texel(&got, x, y);
                        double want[3] = {axis ? 0.5 : nx * 0.5 + 0.5, axis ? nx * 0.5 + 0.5 : 0.5,
                                          nz * 0.5 + 0.5};
                        for (int c = 0; c < 3; c++)
                            CHECK_NEAR(p[c], want[c], 1e-3);
                    }
                printf("height_to_normal ramp %s %2d  n = (%.5f, %.5f, %.5f), "
                       "want x = -s/sqrt(1+s^2) = %.5f\n",
                       axis ? "v" : "u", size, 2 * texel(&got, 5, 5)[0] - 1,
                       2 * texel(&got, 5, 5)[1] - 1, 2 * texel(&got, 5, 5)[2] - 1, nx);
            }
            glDeleteTextures(1, &t);
        }
    }
    static image flat, want;
    fill_constant(&flat, N, 0.7f, 0.7f, 0.7f, 1);
    fill_constant(&want, N, 0.5f, 0.5f, 1.0f, 1);
    GLuint t = upload(&flat);
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        compare("height_to_normal of a constant", &got, &want, 0.0f);
    glDeleteTextures(1, &t);
}

static void curvature_reference(image *in, int r, float strength, image *out)
{
    out->size = in->size;
    for (int y = 0; y < in->size; y++)
        for (int x = 0; x < in->size; x++) {
            float axial = texel(in, x + r, y)[0] + texel(in, x - r, y)[0] +
                          texel(in, x, y + r)[0] + texel(in, x, y - r)[0];
            float diagonal = texel(in, x + r, y + r)[0] + texel(in, x - r, y - r)[0] +
                             texel(in, x + r, y - r)[0] + texel(in, x - r, y + r)[0];
            float h = texel(in, x, y)[0];
            float v = 0.5f + strength * (h - (4 * axial + diagonal) / 20);
            v = fminf(fmaxf(v, 0), 1);
            float *p = texel(out, x, y);
            p[0] = p[1] = p[2] = v, p[3] = 1;
        }
}

static void test_curvature(void)
{
    static image in, got, want;
    node n = node_defaults("curvature");
    const float strength = 16;
    set(&n, "radius", 2.0f / N, 0, 0); /* two texels: samples at texel centres */
    set(&n, "strength", strength, 0, 0);

    fill_constant(&in, N, 0.4f, 0.4f, 0.4f, 1);
    fill_constant(&want, N, 0.5f, 0.5f, 0.5f, 1);
    GLuint t = upload(&in);
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        compare("curvature of a flat height", &got, &want, 0.0f);
    glDeleteTextures(1, &t);

    for (int sign = 1; sign >= -1; sign -= 2) {
        /* bowl (sign 1) or dome: h = +-(du^2 + dv^2), du = u - 0.5, exact in halves */
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++) {
                float du = (x + 0.5f) / N - 0.5f, dv = (y + 0.5f) / N - 0.5f;
                float *p = texel(&in, x, y);
                p[0] = p[1] = p[2] = 0.5f + sign * (du * du + dv * dv), p[3] = 1;
            }
        t = upload(&in);
        if (run(&n, (GLuint[]){t, 0}, N, &got)) {
            curvature_reference(&in, 2, strength, &want);
            compare(sign > 0 ? "curvature of a bowl" : "curvature of a dome", &got, &want, 0.0f);
            const double r = 2.0 / N, expected = 0.5 - sign * strength * 1.2 * r * r;
            CHECK_NEAR(texel(&got, N / 2, N / 2)[0], expected, half_ulp((float)expected));
            CHECK_NEAR(texel(&got, 6, 20)[0], expected, half_ulp((float)expected));
            printf("curvature %s               %.5f in the interior (0.5 %c 16 * 1.2 r^2 = %.5f)\n",
                   sign > 0 ? "bowl" : "dome", texel(&got, N / 2, N / 2)[0], sign > 0 ? '-' : '+',
                   expected);
        }
        glDeleteTextures(1, &t);
    }

    /* A constant slope (interior of a ramp) is not curved. */
    for (int y = 0; y < N; y++)
        for (int x = 0; x < N; x++) {
            float *p = texel(&in, x, y);
            p[0] = p[1] = p[2] = (x + 0.5f) / N, p[3] = 1;
        }
    t = upload(&in);
    if (run(&n, (GLuint[]){t, 0}, N, &got))
        for (int x = 2; x < N - 2; x++)
            CHECK_NEAR(texel(&got, x, 7)[0], 0.5, half_ulp(0.5f));
    glDeleteTextures(1, &t);
}

int main(void)
{
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    printf("%s\n", sf_gl_context_description(context));
    colour = sf_colour_config_load(&err);
    CHECK_MSG(colour, "%s", err.message);
    generator = colour ? sf_generator_create(colour, &err) : NULL;
    CHECK_MSG(generator, "%s", err.message);
    if (generator) {
        test_blend();
        test_levels();
        test_colour_ramp();
        test_hsv();
        test_blur();
        test_warp();
        test_transform();
        test_height_to_normal();
        test_curvature();
        CHECK(glGetError() == GL_NO_ERROR);
    }
    sf_generator_destroy(generator);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return sf_test_finish("test_node_operators");
}
