/* Skin mode's diffusion profile (d'Eon and Luebke, GPU Gems 3 ch. 14), as
 * renderer/pass_skin_diffusion.c applies it in texture space:
 *  - sf_diffusion_profile_deon() is Table 14-1: six variances and, per
 *    channel, six weights that sum to 1;
 *  - one lit texel of a flat plane of known size in mm (the lightmap view
 *    shows it alone) spreads, in the lightmap-blurred view, as the sum of
 *    Gaussians integrated over each texel: radial profile, second moment
 *    and energy per channel;
 *  - constant irradiance stays constant after diffusion;
 *  - scatter radii x1, x4 and x16 give finite images whose second moment
 *    grows as the radius squared (the blur's taps cost the same at any
 *    width, so a wide radius must still be a correct blur);
 *  - the composition reads the diffused light that the lightmap-blurred
 *    view shows. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { LIGHTMAP = 512, IMPULSE = LIGHTMAP / 2 };

typedef sf_test_skin fixture;

/* GPU Gems 3, Table 14-1. */
static const double table_variance[6] = {0.0064, 0.0484, 0.187, 0.567, 1.99, 7.41};
static const double table_weight[6][3] = {{0.233, 0.455, 0.649}, {0.100, 0.336, 0.344},
                                          {0.118, 0.198, 0.0},   {0.113, 0.007, 0.007},
                                          {0.358, 0.004, 0.0},   {0.078, 0.0, 0.0}};

static void check_table(void)
{
    sf_diffusion_profile p = sf_diffusion_profile_deon();
    CHECK(p.count == 6);
    for (int c = 0; c < 3; c++) {
        double sum = 0;
        for (int g = 0; g < p.count && g < 6; g++) {
            sum += p.weight[g][c];
            CHECK_NEAR(p.weight[g][c], table_weight[g][c], 1e-6);
            CHECK_NEAR(p.variance_mm2[g], table_variance[g], 1e-6);
        }
        printf("profile: channel %d weights sum to %.6f\n", c, sum);
        CHECK_NEAR(sum, 1.0, 1e-3);
    }
}

/* The fraction of a 1D Gaussian of variance v (mm^2) over the texel at
 * offset d (texels of t mm). */
static double texel_fraction(double d, double t, double v)
{
    double s = sqrt(2 * v);
    return 0.5 * (erf((d + 0.5) * t / s) - erf((d - 0.5) * t / s));
}

/* The profile at scatter radius `radius` spread from a one-texel source of
 * energy 1, at the texel offset (dx, dy): sum_i w_i P_i(dx) P_i(dy). */
static double profile_texel(int c, double radius, double t, int dx, int dy)
{
    double sum = 0;
    for (int g = 0; g < 6; g++) {
        double v = table_variance[g] * radius * radius;
        sum += table_weight[g][c] * texel_fraction(dx, t, v) * texel_fraction(dy, t, v);
    }
    return sum;
}

/* The profile's variance along one axis in texels^2, with the source
 * texel's own 1/12. */
static double profile_variance(int c, double radius, double t)
{
    double sum = 0;
    for (int g = 0; g < 6; g++)
        sum += table_weight[g][c] * table_variance[g] * radius * radius / (t * t);
    return sum + 1.0 / 12;
}

/* The lightmap and its diffusion of the impulse plane (plane_mm square),
 * one light straight down; returns the texel size in mm. */
static double draw_impulse(fixture *f, double plane_mm, float radius, sf_image *lightmap,
                           sf_image *blurred)
{
    sf_mesh mesh;
    if (!sf_test_make_impulse_plane((float)plane_mm, (float)plane_mm, LIGHTMAP, IMPULSE,
                                    IMPULSE, &mesh) ||
        !sf_test_set_mesh(f->renderer, &mesh))
        return 0;
    for (int c = 0; c < 3; c++)
        f->settings.skin.scatter_radius_mm[c] = radius;
    f->settings.view = SF_VIEW_LIGHTMAP;
    if (!sf_test_draw(f->renderer, &f->scene, &f->settings, lightmap))
        return 0;
    f->settings.view = SF_VIEW_LIGHTMAP_BLURRED;
    if (!sf_test_draw(f->renderer, &f->scene, &f->settings, blurred)) {
        sf_image_free(lightmap);
        return 0;
    }
    return plane_mm / LIGHTMAP;
}

/* Rows are top-down: lightmap texel (x, y) is pixel (x, size - 1 - y). */
static const int impulse_row = LIGHTMAP - 1 - IMPULSE;

static double pixel(const sf_image *image, int x, int y, int c)
{
    return ((const float *)image->pixels)[4 * ((size_t)y * image->width + x) + c];
}

/* The impulse at radius 1 on a 51.2 mm plane (0.1 mm texels; the widest
 * Gaussian, 2.7 mm, spans +-82 texels). Annuli 2 texels wide: the
 * seven-tap passes spread a single texel onto a comb of taps a sigma
 * apart, which the next, wider Gaussian fills in; over an annulus of two
 * texels the energy is what the profile says. Tolerances: the radial
 * profile's relative L1 over r <= 3 widest sigmas <= 15%; the second
 * moment within 10%; the energy within 1% (two half-float stores, taps
 * renormalised). */
static void check_impulse(fixture *f)
{
    sf_image lightmap = {0}, blurred = {0};
    double t = draw_impulse(f, 51.2, 1.0f, &lightmap, &blurred);
    if (t == 0)
        return;
    sf_test_spread source = sf_test_measure_spread(&lightmap, 0, IMPULSE, impulse_row);
    double lit = pixel(&lightmap, IMPULSE, impulse_row, 0);
    printf("impulse: lit texel %.4f, lightmap total %.4f (the lit texel alone)\n", lit,
           source.total);
    CHECK(lit > 0.5 && fabs(source.total - lit) < 1e-3 * lit);
    enum { BINS = 128 };
    for (int c = 0; c < 3 && lit > 0; c++) {
        double energy = pixel(&lightmap, IMPULSE, impulse_row, c);
        double got[BINS] = {0}, want[BINS] = {0};
        int reach = (int)ceil(3 * sqrt(table_variance[5]) / t);
        for (int y = 0; y < LIGHTMAP; y++)
            for (int x = 0; x < LIGHTMAP; x++) {
                int dx = x - IMPULSE, dy = y - impulse_row;
                int bin = (int)(sqrt((double)dx * dx + (double)dy * dy) / 2);
                if (bin >= BINS || 2 * bin > reach)
                    continue;
                got[bin] += pixel(&blurred, x, y, c) / energy;
                want[bin] += profile_texel(c, 1.0, t, dx, dy);
            }
        double l1 = 0, total_want = 0;
        for (int b = 0; b < BINS; b++)
            l1 += fabs(got[b] - want[b]), total_want += want[b];
        l1 /= total_want;
        sf_test_spread spread = sf_test_measure_spread(&blurred, c, IMPULSE, impulse_row);
        double variance = 0.5 * (spread.variance_x + spread.variance_y);
        double expected = profile_variance(c, 1.0, t);
        printf("impulse channel %d: radial L1 %.2f%% (bins of 2 texels, centre %.4f vs "
               "%.4f), energy %.4f, variance %.3f vs %.3f texels^2 (%.2f vs %.2f mm^2)\n",
               c, 100 * l1, got[0], want[0], spread.total / energy, variance, expected,
               variance * t * t, expected * t * t);
        CHECK(l1 <= 0.15);
        CHECK(fabs(variance / expected - 1) <= 0.10);
        CHECK(fabs(spread.total / energy - 1) <= 0.01);
    }
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

/* A plane lit evenly from above: every texel stays at the lightmap's value
 * after the profile at radius 4 (widest sigma 10.9 mm on a 51.2 mm plane,
 * so the chart's edges are well within reach): within 1% away from the
 * edges (one widest sigma in) and, since the taps off the chart are dropped
 * and the weights renormalised, at the edges too. */
static void check_constant(fixture *f)
{
    sf_mesh mesh;
    sf_error err = {0};
    if (!sf_mesh_make_plane(&(sf_plane_desc){.size = 51.2f}, &mesh, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return;
    }
    mesh.metres_per_unit = 0.001f;
    if (!sf_test_set_mesh(f->renderer, &mesh))
        return;
    for (int c = 0; c < 3; c++)
        f->settings.skin.scatter_radius_mm[c] = 4;
    sf_image lightmap = {0}, blurred = {0};
    f->settings.view = SF_VIEW_LIGHTMAP;
    bool ok = sf_test_draw(f->renderer, &f->scene, &f->settings, &lightmap);
    f->settings.view = SF_VIEW_LIGHTMAP_BLURRED;
    ok = ok && sf_test_draw(f->renderer, &f->scene, &f->settings, &blurred);
    if (ok) {
        int margin = (int)(4 * sqrt(table_variance[5]) / (51.2 / LIGHTMAP));
        double inner = 0, edge = 0;
        for (int y = 0; y < LIGHTMAP; y++)
            for (int x = 0; x < LIGHTMAP; x++)
                for (int c = 0; c < 3; c++) {
                    double ratio = fabs(pixel(&blurred, x, y, c) / pixel(&lightmap, x, y, c) - 1);
                    bool inside = x >= margin && y >= margin && x < LIGHTMAP - margin &&
                                  y < LIGHTMAP - margin;
                    if (inside)
                        inner = fmax(inner, ratio);
                    else
                        edge = fmax(edge, ratio);
                }
        printf("constant %.4f: worst change %.3f%% inside (margin %d texels), %.3f%% at "
               "the edges\n", pixel(&lightmap, IMPULSE, IMPULSE, 0), 100 * inner, margin,
               100 * edge);
        CHECK(pixel(&lightmap, IMPULSE, IMPULSE, 0) > 0.5);
        CHECK(inner <= 0.01);
        CHECK(edge <= 0.01);
    }
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

/* Radii x1, x4, x16 on a 256 mm plane (0.5 mm texels: at x16 the widest
 * sigma is 44 mm, 87 texels, within the half plane's 256). Every texel
 * finite; the red and green second moments within 10% of the profile's at
 * x4 and x16 (at x1 the narrow Gaussians are under a texel), and each
 * step x4 in radius at least x10 in variance (x16 expected). */
static void check_radius_scaling(fixture *f)
{
    const float radii[3] = {1, 4, 16};
    double variance[3][3] = {{0}};
    for (int k = 0; k < 3; k++) {
        sf_image lightmap = {0}, blurred = {0};
        double t = draw_impulse(f, 256.0, radii[k], &lightmap, &blurred);
        if (t == 0)
            return;
        long finite = 0;
        for (int i = 0; i < LIGHTMAP * LIGHTMAP * 4; i++)
            finite += isfinite(((const float *)blurred.pixels)[i]);
        CHECK(finite == (long)LIGHTMAP * LIGHTMAP * 4);
        for (int c = 0; c < 3; c++) {
            sf_test_spread s = sf_test_measure_spread(&blurred, c, IMPULSE, impulse_row);
            variance[k][c] = 0.5 * (s.variance_x + s.variance_y);
            double expected = profile_variance(c, radii[k], t);
            printf("radius x%g channel %d: variance %.2f vs %.2f texels^2, energy %.4f\n",
                   radii[k], c, variance[k][c], expected,
                   s.total / pixel(&lightmap, IMPULSE, impulse_row, c));
            if (k > 0 && c < 2)
                CHECK(fabs(variance[k][c] / expected - 1) <= 0.10);
            if (k > 0)
                CHECK(variance[k][c] >= 10 * variance[k - 1][c]);
        }
        sf_image_free(&lightmap);
        sf_image_free(&blurred);
    }
}

/* What the composition reads is what the lightmap-blurred view shows: the
 * impulse plane (51.2 mm, radius x1) seen from straight above, filling a
 * 512x512 frame so each pixel's centre is a lightmap texel's; the sss view
 * (the diffused light times the plane's constant albedo) and the blurred
 * lightmap, each divided by its own total, agree pixel by pixel. Away from
 * a chart's edge the two paths share no code past the layers
 * (skin_compose.glsl filters them, skin_diffusion_sum.glsl sums their
 * texels), so a Gaussian weighted or taken from the wrong layer in one
 * shows here. Tolerance: the normalised L1 difference <= 1% per channel
 * (the pixel centres meet the texels' to float rounding, which bilinear
 * filtering turns into a little blur). */
static void check_composition(fixture *f)
{
    sf_image lightmap = {0}, blurred = {0}, composed = {0};
    if (draw_impulse(f, 51.2, 1.0f, &lightmap, &blurred) == 0)
        return;
    sf_scene scene = f->scene;
    scene.width = scene.height = LIGHTMAP;
    /* At h above the plane a 40 degree field spans 2 h tan 20 = 51.2 mm;
     * up -z puts +x (u) to the right and +v at the top, as the lightmap
     * view shows them. */
    double h = 25.6 / tan(20 * M_PI / 180);
    scene.camera = (sf_camera){.position = {0, (float)h, 0}, .up = {0, 0, -1},
                               .fov_y_degrees = 40};
    f->settings.view = SF_VIEW_SSS;
    if (sf_test_draw(f->renderer, &scene, &f->settings, &composed)) {
        for (int c = 0; c < 3; c++) {
            double total_blurred = 0, total_composed = 0, difference = 0;
            for (int y = 0; y < LIGHTMAP; y++)
                for (int x = 0; x < LIGHTMAP; x++) {
                    total_blurred += pixel(&blurred, x, y, c);
                    total_composed += pixel(&composed, x, y, c);
                }
            for (int y = 0; y < LIGHTMAP; y++)
                for (int x = 0; x < LIGHTMAP; x++)
                    difference += fabs(pixel(&composed, x, y, c) / total_composed -
                                       pixel(&blurred, x, y, c) / total_blurred);
            printf("composition channel %d: normalised L1 against the lightmap-blurred view "
                   "%.3f%% (totals %.4f, %.4f)\n", c, 100 * difference, total_composed,
                   total_blurred);
            CHECK(total_composed > 0 && difference <= 0.01);
        }
        sf_image_free(&composed);
    }
    sf_image_free(&lightmap);
    sf_image_free(&blurred);
}

int main(void)
{
    check_table();
    fixture f;
    if (!sf_test_open_skin(&f))
        goto done;
    /* The lightmap holds the light's n.l times what the specular lobes
     * leave, nothing from shadows or transmission. */
    sf_test_light_from_above(&f.scene);
    f.settings.lightmap_size = LIGHTMAP;
    f.settings.effects.shadows = f.settings.effects.transmission = false;
    check_impulse(&f);
    check_constant(&f);
    check_radius_scaling(&f);
    check_composition(&f);
done:
    sf_test_close_skin(&f);
    return sf_test_finish("test_skin_profile");
}
