/* Texture-space diffusion (thesis 2.3.2): the lightmap blurred by one
 * separable Gaussian, u then v, each tap weighted by the texel's coverage
 * so that the background around the UV charts never leaks in (Figure 12).
 *  - translucency 0 and 1 leave the lightmap as it is, bit for bit;
 *  - on the creature's UV atlas, the GPU blur equals a CPU model of the
 *    same coverage-weighted blur, texel for texel;
 *  - constant irradiance stays constant under a 25-texel blur on every
 *    covered texel, chart edges included, while the same blur without the
 *    coverage weights would darken the edges (computed on the CPU: the
 *    check could fail);
 *  - driven directly on a lightmap of one bright texel, the blur is a
 *    normalised Gaussian of sigma = kernel / 6 and radius (kernel - 1) / 2,
 *    symmetric about the impulse, conserving its energy. */
#include "renderer_internal.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { LIGHTMAP_SIZE = 512, FRAME_SIZE = 64, WIDE_KERNEL = 25 };

/* The spacing of half floats (11 significant bits) around v. A store to an
 * RGBA16F target may move a value by up to one spacing, not half of one:
 * Mesa's llvmpipe rounds float to half toward zero in image stores (a
 * lightmap texel computed a hair under 0.75 reads 0.74951172, a whole
 * spacing under), which GL allows. The blur stores twice (after u, after
 * v), so it may lose two spacings. */
static double half_spacing(double v)
{
    v = fabs(v);
    return v < 1.0 / 16384 ? 1.0 / 16777216 : ldexp(1.0, ilogb(v) - 10);
}

/* How far a blurred texel may lie from its exact value v: the u pass's
 * store moves its own value by up to one spacing, at most 2^-10 of it, and
 * the v pass's store moves v by one spacing of v. */
static double two_stores(double v)
{
    return fabs(v) / 1024 + half_spacing(v);
}

typedef struct fixture {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_scene scene;
    sf_render_settings settings;
} fixture;

/* One texture-space view of the lightmap (rows top-down, RGBA float). */
static bool draw_view(fixture *f, sf_render_view view, float translucency, sf_image *out)
{
    sf_error err = {0};
    f->settings.view = view;
    f->settings.skin.translucency = translucency;
    bool ok = sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err) &&
              sf_renderer_read_linear(f->renderer, out, &err);
    CHECK_MSG(ok, "%s", err.message);
    CHECK(!ok || (out->width == LIGHTMAP_SIZE && out->height == LIGHTMAP_SIZE));
    return ok;
}

/* Coverage per texel from the texture-normal view: it shows n * 0.5 + 0.5
 * where a triangle was rasterised (never 0 for a unit n) and 0 elsewhere
 * (masked by the target's alpha). The presented views drop alpha, so this
 * is how coverage reaches a test through the public API. */
static float *coverage_from_normal_view(const sf_image *normals)
{
    size_t count = (size_t)normals->width * normals->height;
    float *coverage = malloc(count * sizeof *coverage);
    const float *p = normals->pixels;
    for (size_t i = 0; i < count; i++)
        coverage[i] = (p[4 * i] != 0 || p[4 * i + 1] != 0 || p[4 * i + 2] != 0) ? 1.0f : 0.0f;
    return coverage;
}

/* tsd_blur.glsl on the CPU, on RGBA texels: a pass along u, then one along
 * v, taps clamped to the border, weights exp(-i^2 / (2 sigma^2)) over i in
 * [-(kernel - 1) / 2, (kernel - 1) / 2]; the shader's sigma is kernel / 6
 * (the kernel spans +-3 sigma). With by_coverage, every tap is also
 * weighted by its coverage (alpha; the u pass keeps each texel's own) and
 * the sum renormalised; without it, the plain Gaussian whose background
 * leaks into the charts (Figure 12, left). */
static void cpu_blur(const float *rgba, int size, int kernel, double sigma, bool by_coverage,
                     float *out)
{
    int radius = (kernel - 1) / 2;
    float *after_u = malloc((size_t)size * size * 4 * sizeof *after_u);
    const float *source = rgba;
    float *target = after_u;
    for (int pass = 0; pass < 2; pass++) {
        for (int y = 0; y < size; y++)
            for (int x = 0; x < size; x++) {
                double sum[3] = {0, 0, 0}, weight_sum = 0;
                for (int i = -radius; i <= radius; i++) {
                    int ax = pass == 0 ? x + i : x, ay = pass == 0 ? y : y + i;
                    ax = ax < 0 ? 0 : ax >= size ? size - 1 : ax;
                    ay = ay < 0 ? 0 : ay >= size ? size - 1 : ay;
                    const float *tap = source + 4 * ((size_t)ay * size + ax);
                    double weight = exp(-0.5 * i * i / (sigma * sigma)) *
                                    (by_coverage ? tap[3] : 1.0);
                    for (int c = 0; c < 3; c++)
                        sum[c] += weight * tap[c];
                    weight_sum += weight;
                }
                float *texel = target + 4 * ((size_t)y * size + x);
                for (int c = 0; c < 3; c++)
                    texel[c] = weight_sum > 0 ? (float)(sum[c] / weight_sum) : 0.0f;
                texel[3] = source[4 * ((size_t)y * size + x) + 3];
            }
        source = after_u;
        target = out;
    }
    free(after_u);
}

/* The lightmap view's RGB with the coverage as alpha: what the blur reads. */
static float *lightmap_with_coverage(const sf_image *lightmap, const float *coverage)
{
    size_t count = (size_t)lightmap->width * lightmap->height;
    float *rgba = malloc(count * 4 * sizeof *rgba);
    memcpy(rgba, lightmap->pixels, count * 4 * sizeof *rgba);
    for (size_t i = 0; i < count; i++)
        rgba[4 * i + 3] = coverage[i];
    return rgba;
}

/* Translucency 0 switches diffusion off and 1 is a one-texel kernel: the
 * blurred lightmap must be the lightmap itself (5.3: "without blur"). A
 * wide kernel must change it, or the comparison proves nothing. */
static void check_no_blur_is_identity(fixture *f, const float *coverage)
{
    sf_image lightmap = {0}, blurred = {0};
    if (!draw_view(f, SF_VIEW_LIGHTMAP, 0, &lightmap))
        return;
    const float translucencies[3] = {0, 1, WIDE_KERNEL};
    for (int k = 0; k < 3; k++) {
        if (!draw_view(f, SF_VIEW_LIGHTMAP_BLURRED, translucencies[k], &blurred))
            break;
        long covered = 0, different = 0;
        for (int i = 0; i < LIGHTMAP_SIZE * LIGHTMAP_SIZE; i++) {
            if (coverage[i] == 0)
                continue;
            covered++;
            const float *a = (const float *)lightmap.pixels + 4 * i;
            const float *b = (const float *)blurred.pixels + 4 * i;
            different += a[0] != b[0] || a[1] != b[1] || a[2] != b[2];
        }
        printf("translucency %g: %ld of %ld covered texels differ from the lightmap\n",
               translucencies[k], different, covered);
        if (translucencies[k] < 2)
            CHECK(different == 0);
        else
            CHECK(different > covered / 2);
        sf_image_free(&blurred);
    }
    sf_image_free(&lightmap);
}

/* The renderer's blur of a lit lightmap on the creature's atlas against the
 * CPU model of the same coverage-weighted blur. The GPU stores the u and
 * v passes as half floats, the CPU keeps doubles: two_stores() apart. */
static void check_against_cpu_blur(fixture *f, const float *coverage)
{
    sf_image lightmap = {0}, blurred = {0};
    if (!draw_view(f, SF_VIEW_LIGHTMAP, 0, &lightmap) ||
        !draw_view(f, SF_VIEW_LIGHTMAP_BLURRED, WIDE_KERNEL, &blurred)) {
        sf_image_free(&lightmap);
        return;
    }
    float *rgba = lightmap_with_coverage(&lightmap, coverage);
    float *expected = malloc((size_t)LIGHTMAP_SIZE * LIGHTMAP_SIZE * 4 * sizeof *expected);
    cpu_blur(rgba, LIGHTMAP_SIZE, WIDE_KERNEL, WIDE_KERNEL / 6.0, true, expected);
    double worst = 0, brightest = 0; /* worst as a fraction of two_stores() */
    for (int i = 0; i < LIGHTMAP_SIZE * LIGHTMAP_SIZE; i++) {
        if (coverage[i] == 0)
            continue;
        for (int c = 0; c < 3; c++) {
            double want = expected[4 * i + c], got = ((const float *)blurred.pixels)[4 * i + c];
            worst = fmax(worst, fabs(got - want) / two_stores(want));
            brightest = fmax(brightest, want);
        }
    }
    printf("lit creature, kernel %d: worst difference from the CPU blur %.2f of the "
           "two-store bound (brightest texel %.3f)\n", WIDE_KERNEL, worst, brightest);
    CHECK(brightest > 0.1);
    CHECK(worst <= 1.0);
    free(expected);
    free(rgba);
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

/* The irradiance of a uniform environment of radiance L, in closed form:
 * E(n) = pi L for every n, all of it in the constant SH band
 * (E_00 = pi L / Y_00), so the lightmap is the same number on every texel
 * whatever the normal. */
static bool set_uniform_environment(fixture *f, float radiance)
{
    sf_environment environment = {0};
    sf_error err = {0};
    if (!sf_image_alloc(&environment.radiance, 16, 8, 3, SF_PIXEL_FLOAT, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return false;
    }
    for (int i = 0; i < 16 * 8 * 3; i++)
        ((float *)environment.radiance.pixels)[i] = radiance;
    for (int c = 0; c < 3; c++)
        environment.irradiance_sh[0][c] = (float)(3.14159265358979 * radiance / 0.282095);
    bool ok = sf_renderer_set_environment(f->renderer, &environment, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_environment_free(&environment);
    return ok;
}

/* Constant irradiance, blurred over 25 texels: the coverage weights keep
 * every covered texel at the constant, at chart edges too (2.3.2, Figure 12
 * right); texels just outside a chart are either untouched (0) or carry
 * the constant, never a mix. The plain Gaussian would not: count the edge
 * texels it darkens. */
static void check_constant_survives(fixture *f, const float *coverage)
{
    const float constant = 0.75f;
    f->scene.light_count = 0;
    f->scene.environment_intensity = 1;
    f->settings.skin.ambient = 1;
    if (!set_uniform_environment(f, constant))
        return;
    sf_image lightmap = {0}, blurred = {0};
    if (!draw_view(f, SF_VIEW_LIGHTMAP, 0, &lightmap) ||
        !draw_view(f, SF_VIEW_LIGHTMAP_BLURRED, WIDE_KERNEL, &blurred)) {
        sf_image_free(&lightmap);
        return;
    }
    const float *light = lightmap.pixels, *blur = blurred.pixels;
    /* The lightmap holds one number on every covered texel: the constant,
     * as one half-float store leaves it. */
    float stored = 0;
    for (int i = 0; i < LIGHTMAP_SIZE * LIGHTMAP_SIZE && stored == 0; i++)
        stored = coverage[i] != 0 ? light[4 * i] : 0;
    const double spacing = half_spacing(constant);
    long covered = 0, edge = 0, lightmap_varies = 0, off_constant = 0;
    long outside_mixed = 0, outside_reached = 0;
    double worst_blurred = 0; /* in half spacings */
    for (int y = 0; y < LIGHTMAP_SIZE; y++)
        for (int x = 0; x < LIGHTMAP_SIZE; x++) {
            int i = y * LIGHTMAP_SIZE + x;
            if (coverage[i] == 0) {
                /* Outside every chart: 0, or skin carried over by the blur. */
                for (int c = 0; c < 3; c++)
                    outside_mixed += blur[4 * i + c] != 0 &&
                                     fabs(blur[4 * i + c] - stored) > 2 * spacing;
                outside_reached += blur[4 * i] != 0;
                continue;
            }
            covered++;
            bool at_edge = false;
            for (int d = -1; d <= 1; d += 2) {
                int xs = x + d, ys = y + d;
                at_edge |= xs >= 0 && xs < LIGHTMAP_SIZE && coverage[y * LIGHTMAP_SIZE + xs] == 0;
                at_edge |= ys >= 0 && ys < LIGHTMAP_SIZE && coverage[ys * LIGHTMAP_SIZE + x] == 0;
            }
            edge += at_edge;
            for (int c = 0; c < 3; c++) {
                lightmap_varies += light[4 * i + c] != stored;
                double off = fabs(blur[4 * i + c] - stored) / spacing;
                worst_blurred = fmax(worst_blurred, off);
                off_constant += off > 2;
            }
        }
    printf("constant %.2f: lightmap %.8f (%.2f half spacings off) on %ld covered texels "
           "(%ld channel values differ), %ld of them beside the background; blurred: worst "
           "%.2f half spacings from the lightmap, %ld channel values beyond 2\n",
           constant, stored, fabs(stored - constant) / spacing, covered, lightmap_varies,
           edge, worst_blurred, off_constant);
    printf("constant: %ld texels outside the charts reached by the blur, %ld channel values "
           "there neither 0 nor the constant\n", outside_reached, outside_mixed);
    CHECK(covered > LIGHTMAP_SIZE * LIGHTMAP_SIZE / 10);
    CHECK(edge > 1000); /* the atlas has many chart edges to leak across */
    CHECK(fabs(stored - constant) <= spacing);
    CHECK(lightmap_varies == 0);
    CHECK(worst_blurred <= 2.0);
    CHECK(off_constant == 0);
    CHECK(outside_reached > 0);
    CHECK(outside_mixed == 0);

    /* Without the coverage weights: how many covered texels darken by more
     * than 1%? */
    float *rgba = lightmap_with_coverage(&lightmap, coverage);
    float *naive = malloc((size_t)LIGHTMAP_SIZE * LIGHTMAP_SIZE * 4 * sizeof *naive);
    cpu_blur(rgba, LIGHTMAP_SIZE, WIDE_KERNEL, WIDE_KERNEL / 6.0, false, naive);
    long darkened = 0;
    double darkest = constant;
    for (int i = 0; i < LIGHTMAP_SIZE * LIGHTMAP_SIZE; i++)
        if (coverage[i] != 0) {
            darkened += naive[4 * i] < 0.99f * constant;
            darkest = fmin(darkest, naive[4 * i]);
        }
    printf("constant, blur without coverage weights (CPU): %ld covered texels darkened by "
           "more than 1%%, darkest %.3f\n", darkened, darkest);
    CHECK(darkened >= edge);
    CHECK(darkest < 0.75 * constant);
    free(naive);
    free(rgba);
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

/* The blur pass alone on a lightmap we fill: coverage 1 everywhere, black
 * but for one texel in the middle, blurred with kernel sizes odd and even.
 * The result must be the CPU's separable Gaussian (and measurably not one
 * of a sigma 5% wider), zero beyond the radius, mirror symmetric about the
 * impulse, and sum to the impulse (normalised). */
static void check_impulse_response(void)
{
    enum { SIZE = 96, CENTRE = 48 };
    const float impulse[3] = {1000.0f, 500.0f, 250.0f}; /* each channel its own */
    sf_gpu gpu = {{0}};
    sf_pass_tsd_blur pass = {0};
    sf_error err = {0};
    CHECK_MSG(sf_pass_tsd_blur_create(&pass, &gpu, &err), "%s", err.message);
    if (!pass.program)
        return;
    sf_texture_space_targets targets = {.size = SIZE};
    targets.lightmap = sf_gpu_texture(&gpu, GL_RGBA16F, SIZE, SIZE, 1);
    targets.blur_temporary = sf_gpu_texture(&gpu, GL_RGBA16F, SIZE, SIZE, 1);
    targets.lightmap_blurred = sf_gpu_texture(&gpu, GL_RGBA16F, SIZE, SIZE, 1);
    size_t floats = (size_t)SIZE * SIZE * 4;
    float *input = calloc(floats, sizeof *input), *got = malloc(floats * sizeof *got);
    float *expected = malloc(floats * sizeof *expected);
    float *wider = malloc(floats * sizeof *wider);
    for (int i = 0; i < SIZE * SIZE; i++)
        input[4 * i + 3] = 1.0f;
    memcpy(input + 4 * (CENTRE * SIZE + CENTRE), impulse, sizeof impulse);
    glTextureSubImage2D(targets.lightmap, 0, 0, 0, SIZE, SIZE, GL_RGBA, GL_FLOAT, input);

    const int kernels[3] = {9, 12, 25};
    for (int k = 0; k < 3; k++) {
        int kernel = kernels[k], radius = (kernel - 1) / 2;
        sf_pass_tsd_blur_run(&pass, &targets, kernel);
        glGetTextureImage(targets.lightmap_blurred, 0, GL_RGBA, GL_FLOAT,
                          (GLsizei)(floats * sizeof *got), got);
        cpu_blur(input, SIZE, kernel, kernel / 6.0, true, expected);
        cpu_blur(input, SIZE, kernel, 1.05 * kernel / 6.0, true, wider);
        /* worst, from_wider and transposed as fractions of two_stores() */
        double sum[3] = {0, 0, 0}, worst = 0, from_wider = 0, asymmetry = 0, transposed = 0;
        long outside_support = 0, unreached = 0;
        for (int y = 0; y < SIZE; y++)
            for (int x = 0; x < SIZE; x++) {
                const float *texel = got + 4 * (y * SIZE + x);
                int dx = x - CENTRE, dy = y - CENTRE;
                unreached += texel[3] != 1.0f;
                for (int c = 0; c < 3; c++) {
                    sum[c] += texel[c];
                    double want = expected[4 * (y * SIZE + x) + c];
                    if (abs(dx) > radius || abs(dy) > radius) {
                        outside_support += texel[c] != 0;
                        continue;
                    }
                    worst = fmax(worst, fabs(texel[c] - want) / two_stores(want));
                    double other = wider[4 * (y * SIZE + x) + c];
                    from_wider = fmax(from_wider, fabs(texel[c] - other) / two_stores(other));
                    /* Left/right and up/down: the same taps in the same
                     * order, so bit-exact; the transpose takes its two
                     * half-float stores in the other order, each rounded
                     * the same way (down, on llvmpipe): two_stores() apart
                     * at most. */
                    const float *mirror_x = got + 4 * (y * SIZE + CENTRE - dx);
                    const float *mirror_y = got + 4 * ((CENTRE - dy) * SIZE + x);
                    const float *transpose = got + 4 * ((CENTRE + dx) * SIZE + CENTRE + dy);
                    asymmetry = fmax(asymmetry, fabs(texel[c] - mirror_x[c]));
                    asymmetry = fmax(asymmetry, fabs(texel[c] - mirror_y[c]));
                    transposed = fmax(transposed,
                                      fabs(texel[c] - transpose[c]) / two_stores(texel[c]));
                }
            }
        double worst_energy = 0;
        for (int c = 0; c < 3; c++)
            worst_energy = fmax(worst_energy, fabs(sum[c] - impulse[c]) / impulse[c]);
        printf("impulse, kernel %d (radius %d, sigma %.3f): worst difference from the CPU "
               "Gaussian %.2f of the two-store bound (from one 5%% wider: %.1f), energy error "
               "%.2e, mirror asymmetry %g, transpose asymmetry %.2f of the bound, %ld values "
               "beyond the radius, %ld texels unreached\n",
               kernel, radius, kernel / 6.0, worst, from_wider, worst_energy, asymmetry,
               transposed, outside_support, unreached);
        CHECK(worst <= 1.0);
        CHECK(from_wider > 2.0);
        /* Every texel may lose two spacings, at most 2^-10 of it each. */
        CHECK(worst_energy <= 2.0 / 1024);
        CHECK(asymmetry == 0);
        CHECK(transposed <= 1.0);
        CHECK(outside_support == 0);
        CHECK(unreached == 0);
    }
    free(input);
    free(got);
    free(expected);
    free(wider);
    sf_gpu_delete_texture(&targets.lightmap);
    sf_gpu_delete_texture(&targets.blur_temporary);
    sf_gpu_delete_texture(&targets.lightmap_blurred);
    sf_pass_tsd_blur_destroy(&pass);
}

int main(void)
{
    fixture f = {0};
    sf_error err = {0};
    if (!sf_test_open_renderer(&f.context, &f.colour, &f.renderer))
        return sf_test_finish("test_tsd");

    /* The default model: every part its own UV chart in one atlas. */
    sf_mesh creature;
    CHECK(sf_mesh_make_creature(&(sf_creature_desc){.detail = 1}, &creature, &err));
    sf_mesh_fit_unit_sphere(&creature);
    printf("creature: %u triangles, %u UV charts\n", creature.triangle_count,
           sf_mesh_count_uv_charts(&creature));
    CHECK(sf_renderer_set_mesh(f.renderer, &creature, &err));
    sf_mesh_free(&creature);
    CHECK(sf_test_set_studio(f.renderer, 64));

    /* The three-point lights and the studio: a lightmap that varies. Only
     * the texture-space passes matter here; the frame is small. */
    sf_scene_defaults(&f.scene);
    f.scene.width = f.scene.height = FRAME_SIZE;
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.lightmap_size = LIGHTMAP_SIZE;

    sf_image normals = {0};
    if (draw_view(&f, SF_VIEW_TEXTURE_NORMAL, 0, &normals)) {
        float *coverage = coverage_from_normal_view(&normals);
        check_no_blur_is_identity(&f, coverage);
        check_against_cpu_blur(&f, coverage);
        check_constant_survives(&f, coverage);
        free(coverage);
        sf_image_free(&normals);
    }
    check_impulse_response();

    sf_test_close_renderer(f.context, f.colour, f.renderer);
    return sf_test_finish("test_tsd");
}
