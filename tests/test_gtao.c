/* GTAO, ground-truth ambient occlusion (Jimenez et al. 2016; shaders/
 * gtao.glsl, gtao_denoise.glsl), against the cosine-weighted visibility
 *   A = 1/pi  integral over the hemisphere of V(w) (n . w)+ dw
 * where it is known exactly:
 *  - a plane occludes nothing: A = 1, seen square on and seen 60 degrees
 *    off its normal (there single slices give values on both sides of 1,
 *    and only Eq. 10's projected-normal correction brings their mean back);
 *  - a floor meeting a wall in a concave right angle: at distance x from
 *    the wall, for an AO radius R and c = x / R,
 *      A(c) = 1 - (acos c - c sqrt(1 - c^2)) / pi   (c < 1; 1 beyond),
 *    1/2 at the crease. Why: projected onto the floor, the cosine-weighted
 *    hemisphere becomes the unit disc with uniform area (Nusselt's
 *    analogue), so A = 1 - (blocked area) / pi. A direction whose
 *    projection reaches toward the wall by w > 0 (w its component along
 *    the wall's normal, reversed) meets the wall at distance x / w: within
 *    R when w > c. The blocked set is the disc's segment beyond the chord
 *    w = c, of area acos c - c sqrt(1 - c^2). A horizon cut at distance R
 *    (GTAO's) blocks the same directions: for a plane, the farthest point
 *    within R is the highest. The wall needs to be R tall and reach R to
 *    either side, which the corner's are; the same holds on the wall with
 *    the floor as the occluder;
 *  - the compositions take it: thesis mode's SSS by its multi-bounce fit
 *    (Eq. 14), skin mode's reflection by the visibility itself, skin
 *    mode's diffuse term between the two bounds its ambient share allows;
 *  - --ao and renderer.ao refuse junk in the same words;
 *  - frames with GTAO hold no NaN or infinity. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_mesh.h"
#include "sf_renderer.h"
#include "sf_scene.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { SIZE = 256 };
static const double PI = 3.14159265358979323846;

/* The shared fixture: a renderer, its scene and settings. */
typedef sf_test_skin fixture;

static const float *pixel(const sf_image *image, int x, int y)
{
    return (const float *)image->pixels + 4 * ((size_t)y * image->width + x);
}

/* The frame's view `view` (rows top-down, RGBA float). */
static bool draw(fixture *f, sf_render_view view, sf_image *out)
{
    f->settings.view = view;
    return sf_test_draw(f->renderer, &f->scene, &f->settings, out);
}

/* The ray through the centre of pixel (x, y), rows top-down. */
static void pixel_ray(const sf_camera *camera, int x, int y, double ray[3])
{
    double forward[3], right[3], up[3], length = 0;
    for (int i = 0; i < 3; i++)
        forward[i] = camera->target[i] - camera->position[i];
    for (int i = 0; i < 3; i++)
        length += forward[i] * forward[i];
    for (int i = 0; i < 3; i++)
        forward[i] /= sqrt(length);
    const float *u = camera->up;
    right[0] = forward[1] * u[2] - forward[2] * u[1];
    right[1] = forward[2] * u[0] - forward[0] * u[2];
    right[2] = forward[0] * u[1] - forward[1] * u[0];
    length = sqrt(right[0] * right[0] + right[1] * right[1] + right[2] * right[2]);
    for (int i = 0; i < 3; i++)
        right[i] /= length;
    up[0] = right[1] * forward[2] - right[2] * forward[1];
    up[1] = right[2] * forward[0] - right[0] * forward[2];
    up[2] = right[0] * forward[1] - right[1] * forward[0];
    double tan_half = tan(0.5 * camera->fov_y_degrees * PI / 180);
    double sx = ((x + 0.5) / SIZE * 2 - 1) * tan_half, sy = (1 - (y + 0.5) / SIZE * 2) * tan_half;
    for (int i = 0; i < 3; i++)
        ray[i] = forward[i] + sx * right[i] + sy * up[i];
}

/* Where the ray from the camera meets the plane coordinate[axis] = value:
 * false when it does not (parallel, or behind). */
static bool hit_plane(const sf_camera *camera, const double ray[3], int axis, double value,
                      double hit[3])
{
    if (fabs(ray[axis]) < 1e-12)
        return false;
    double t = (value - camera->position[axis]) / ray[axis];
    for (int i = 0; i < 3; i++)
        hit[i] = camera->position[i] + t * ray[i];
    return t > 0;
}

/* A(c) of the corner: the header's derivation. */
static double corner_visibility(double c)
{
    return c >= 1 ? 1 : 1 - (acos(c) - c * sqrt(1 - c * c)) / PI;
}

/* The plane y = 0 from `camera`, 40 units wide (its edges beyond the
 * frame): mean and lowest GTAO over the pixels it fills. */
static void check_open_plane(fixture *f, const sf_camera *camera, const char *what)
{
    sf_mesh plane;
    sf_error err = {0};
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){.size = 40}, &plane, &err));
    if (!sf_test_set_mesh(f->renderer, &plane))
        return;
    f->scene.camera = *camera;
    sf_image image = {0};
    if (!draw(f, SF_VIEW_GTAO, &image))
        return;
    double sum = 0, lowest = INFINITY;
    long count = 0;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++) {
            double ray[3], hit[3] = {0};
            pixel_ray(camera, x, y, ray);
            if (!hit_plane(camera, ray, 1, 0, hit) || fabs(hit[0]) > 19 || fabs(hit[2]) > 19)
                continue;
            sum += pixel(&image, x, y)[0];
            lowest = fmin(lowest, pixel(&image, x, y)[0]);
            count++;
        }
    printf("open plane, %s: %ld pixels, GTAO mean %.4f, lowest %.4f\n", what, count,
           sum / count, lowest);
    CHECK(count > SIZE * SIZE / 2);
    /* Measured: means 0.998 square on, 0.997 at 60 degrees; lowest 0.993
     * and 0.973 (the slices' spread the denoise leaves, less the clamp). */
    CHECK(sum / count > 0.99);
    CHECK(lowest > 0.96);
    sf_image_free(&image);
}

/* Pixels of the corner binned by c = (distance to the crease) / radius,
 * the floor's and the wall's apart: GTAO's mean and A(c)'s mean. */
typedef struct corner_bin {
    double c_from, c_to, tolerance;
    double gtao[2], analytic[2];
    long count[2];
} corner_bin;

static void check_corner(fixture *f)
{
    sf_mesh corner;
    if (!sf_test_make_corner(&corner) || !sf_test_set_mesh(f->renderer, &corner))
        return;
    /* A unit (100 mm) is about 88 pixels on screen along either face. */
    f->scene.camera = sf_test_corner_camera;
    const double radius = f->settings.gtao_radius_mm / 100.0; /* in units */
    sf_image image = {0};
    if (!draw(f, SF_VIEW_GTAO, &image))
        return;
    /* Tolerances, about 1.5 times what was measured: GTAO reads the corner
     * too open, because the highest point of the other face within R is
     * the farthest, and 16 samples a side (spaced as s^1.5) reach it only
     * now and then: +0.009 at the crease, where the nearest samples
     * already see the other face rise straight up, +0.013 at c = 0.5
     * (with 8 a side +0.011 and +0.029, with 32 +0.008 and +0.006: the
     * estimate converges to A(c)). Beyond R, 1 less what the denoise's
     * clamp takes from the noise. */
    corner_bin bins[] = {
        {0.00, 0.06, 0.015, {0}, {0}, {0}}, {0.20, 0.30, 0.015, {0}, {0}, {0}},
        {0.45, 0.55, 0.02, {0}, {0}, {0}}, {0.70, 0.80, 0.015, {0}, {0}, {0}},
        {1.30, 2.00, 0.01, {0}, {0}, {0}},
    };
    const int bin_count = (int)(sizeof bins / sizeof bins[0]);
    for (int y = 0; y < SIZE; y++)
        for (int x = SIZE / 4; x < 3 * SIZE / 4; x++) {
            double ray[3], floor_hit[3] = {0}, wall_hit[3] = {0};
            pixel_ray(&f->scene.camera, x, y, ray);
            bool on_floor = hit_plane(&f->scene.camera, ray, 1, 0, floor_hit) &&
                            floor_hit[2] >= -1 && floor_hit[2] <= 1;
            bool on_wall = hit_plane(&f->scene.camera, ray, 2, -1, wall_hit) &&
                           wall_hit[1] >= 0 && wall_hit[1] <= 2;
            if (on_floor == on_wall)
                continue;
            double c = (on_floor ? floor_hit[2] + 1 : wall_hit[1]) / radius;
            for (int b = 0; b < bin_count; b++)
                if (c >= bins[b].c_from && c < bins[b].c_to) {
                    bins[b].gtao[on_wall] += pixel(&image, x, y)[0];
                    bins[b].analytic[on_wall] += corner_visibility(c);
                    bins[b].count[on_wall]++;
                }
        }
    for (int b = 0; b < bin_count; b++)
        for (int face = 0; face < 2; face++) {
            corner_bin *bin = &bins[b];
            double gtao = bin->gtao[face] / bin->count[face];
            double analytic = bin->analytic[face] / bin->count[face];
            printf("corner, %s, c = x/R in [%.2f, %.2f): %4ld pixels, GTAO %.4f, analytic "
                   "%.4f, difference %+.4f (tolerance %.3f)\n", face ? "wall " : "floor",
                   bin->c_from, bin->c_to, bin->count[face], gtao, analytic, gtao - analytic,
                   bin->tolerance);
            CHECK(bin->count[face] >= 64);
            CHECK_NEAR(gtao, analytic, bin->tolerance);
        }
    sf_image_free(&image);
}

/* sf_frame term `view` of the corner with --ao `ao`. */
static bool draw_with(fixture *f, sf_ao_mode ao, sf_render_view view, sf_image *out)
{
    f->settings.ao = ao;
    return draw(f, view, out);
}

/* Eq. 14: the multi-bounce fit, clamped as compose_inputs.glsl clamps it. */
static double multi_bounce(double visibility, double rho)
{
    double a = 2.0404 * rho - 0.3324, b = -4.7951 * rho + 0.6417, c = 2.7552 * rho + 0.6903;
    return fmin(fmax(((a * visibility + b) * visibility + c) * visibility, visibility), 1);
}

/* Over the model's pixels where `without` (the term with nothing occluded)
 * exceeds 0.001: the worst difference between with / without and the
 * factor expected of the pixel's visibility, or in skin mode's diffuse
 * term how far the ratio leaves [multi_bounce, 1]. */
typedef enum { EXPECT_MULTI_BOUNCE, EXPECT_VISIBILITY, EXPECT_BETWEEN } expected_factor;

static double worst_factor(const sf_image *with, const sf_image *without,
                           const sf_image *visibility, const sf_image *albedo,
                           expected_factor expected, long *compared, double *lowest_ratio)
{
    double worst = 0;
    *compared = 0;
    *lowest_ratio = INFINITY;
    for (int y = 0; y < SIZE; y++)
        for (int x = 0; x < SIZE; x++)
            for (int c = 0; c < 3; c++) {
                double base = pixel(without, x, y)[c];
                if (base <= 0.001)
                    continue;
                double ratio = pixel(with, x, y)[c] / base, v = pixel(visibility, x, y)[0];
                double bounced = multi_bounce(v, pixel(albedo, x, y)[c]);
                double off = expected == EXPECT_MULTI_BOUNCE ? fabs(ratio - bounced)
                           : expected == EXPECT_VISIBILITY ? fabs(ratio - v)
                           : fmax(fmax(bounced - ratio, ratio - 1), 0);
                worst = fmax(worst, off);
                *lowest_ratio = fmin(*lowest_ratio, ratio);
                (*compared)++;
            }
    return worst;
}

/* The corner lit by the studio alone, nothing specular but the
 * environment's reflection: each term with GTAO against the same term
 * with nothing occluded (--ao baked: no bake yet, so no occlusion). */
static void check_composition(fixture *f)
{
    sf_mesh corner;
    if (!sf_test_make_corner(&corner) || !sf_test_set_mesh(f->renderer, &corner))
        return;
    sf_render_settings saved = f->settings;
    f->scene.camera = sf_test_corner_camera;
    f->scene.light_count = 0;
    f->settings.effects.specular = false;
    static const struct {
        sf_shading shading;
        sf_render_view view;
        expected_factor expected;
        double tolerance;
        const char *what;
    } cases[] = {
        {SF_SHADING_THESIS, SF_VIEW_SSS, EXPECT_MULTI_BOUNCE, 3e-3,
         "thesis mode, SSS: ratio - multi_bounce(V, albedo)"},
        {SF_SHADING_SKIN, SF_VIEW_REFLECTION, EXPECT_VISIBILITY, 3e-3,
         "skin mode, reflection: ratio - V"},
        {SF_SHADING_SKIN, SF_VIEW_SSS, EXPECT_BETWEEN, 3e-3,
         "skin mode, diffuse: ratio outside [multi_bounce(V, albedo), 1]"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        sf_render_settings_set_shading(&f->settings, cases[i].shading);
        sf_image with = {0}, without = {0}, visibility = {0}, albedo = {0};
        if (draw_with(f, SF_AO_GTAO, cases[i].view, &with) &&
            draw_with(f, SF_AO_BAKED, cases[i].view, &without) &&
            draw_with(f, SF_AO_GTAO, SF_VIEW_GTAO, &visibility) &&
            draw_with(f, SF_AO_GTAO, SF_VIEW_ALBEDO, &albedo)) {
            long compared;
            double lowest;
            double worst = worst_factor(&with, &without, &visibility, &albedo,
                                        cases[i].expected, &compared, &lowest);
            printf("composition, %s: worst %.2e over %ld values (lowest ratio %.3f)\n",
                   cases[i].what, worst, compared, lowest);
            CHECK(compared > SIZE * SIZE);
            CHECK(lowest < 0.9); /* the crease is in the frame */
            CHECK(worst <= cases[i].tolerance);
        }
        sf_image_free(&with);
        sf_image_free(&without);
        sf_image_free(&visibility);
        sf_image_free(&albedo);
    }
    f->settings = saved;
    sf_scene_defaults(&f->scene);
    f->scene.width = f->scene.height = SIZE;
}

/* Every value of the final frame finite, in both modes with GTAO, on the
 * default model and the corner. */
static void check_finite(fixture *f)
{
    sf_render_settings saved = f->settings;
    for (int model = 0; model < 2; model++) {
        sf_mesh mesh;
        sf_error err = {0};
        bool made = model == 0 ? sf_mesh_make_creature(&(sf_creature_desc){.detail = 1}, &mesh,
                                                        &err)
                               : sf_test_make_corner(&mesh);
        CHECK_MSG(made, "%s", err.message);
        if (!made || !sf_test_set_mesh(f->renderer, &mesh))
            continue;
        sf_scene_defaults(&f->scene);
        f->scene.width = f->scene.height = SIZE;
        if (model == 1)
            f->scene.camera = sf_test_corner_camera;
        for (int shading = 0; shading < SF_SHADING_COUNT; shading++) {
            f->settings = sf_render_settings_defaults();
            f->settings.lightmap_size = 64;
            sf_render_settings_set_shading(&f->settings, (sf_shading)shading);
            f->settings.ao = shading == SF_SHADING_THESIS ? SF_AO_GTAO : SF_AO_DEFAULT;
            sf_image image = {0};
            if (!draw(f, SF_VIEW_FINAL, &image))
                continue;
            long not_finite = 0;
            for (size_t i = 0; i < (size_t)SIZE * SIZE * 4; i++)
                not_finite += !isfinite(((const float *)image.pixels)[i]);
            printf("%s, %s mode, ao %s: %ld values not finite\n",
                   model == 0 ? "creature" : "corner",
                   sf_shading_name((sf_shading)shading),
                   sf_ao_mode_name(sf_ao_mode_resolve(f->settings.ao, (sf_shading)shading)),
                   not_finite);
            CHECK(not_finite == 0);
            sf_image_free(&image);
        }
    }
    f->settings = saved;
    sf_scene_defaults(&f->scene);
    f->scene.width = f->scene.height = SIZE;
}

/* "expected ...;" of a message: what --ao and renderer.ao must share. */
static void expected_part(const char *message, char *out, size_t size)
{
    const char *start = strstr(message, "expected ");
    const char *end = start ? strchr(start, ';') : NULL;
    snprintf(out, size, "%.*s", end ? (int)(end - start) : 0, start ? start : "");
}

static void check_names(void)
{
    const char *dir = sf_test_tmpdir("gtao");
    char path[4200], text[256], output[4096], arguments[8600];
    snprintf(path, sizeof path, "%s/scene.json", dir);
    CHECK(sf_test_write_file(path, "{\"renderer\": {\"ao\": \"junk\"}}"));
    sf_scene scene;
    sf_scene_defaults(&scene);
    sf_render_settings settings = sf_render_settings_defaults();
    sf_error err = {0};
    CHECK(!sf_scene_load_file(path, &scene, &settings, &err));
    printf("renderer.ao junk: %s\n", err.message);
    CHECK(strstr(err.message, "renderer.ao: expected one of: thesis, gtao, baked, baked+gtao; "
                              "got \"junk\"") != NULL);
    char from_scene[256], from_flag[256];
    expected_part(err.message, from_scene, sizeof from_scene);

    snprintf(arguments, sizeof arguments, "render --ao junk --out '%s/refused.png'", dir);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    printf("--ao junk: exit %d, %s", status, output);
    CHECK(status == 1);
    CHECK(strstr(output, "--ao: expected one of: thesis, gtao, baked, baked+gtao; got 'junk'"));
    expected_part(output, from_flag, sizeof from_flag);
    CHECK_MSG(from_scene[0] && strcmp(from_scene, from_flag) == 0, "scene '%s', flag '%s'",
              from_scene, from_flag);

    for (int mode = SF_AO_THESIS; mode < SF_AO_COUNT; mode++) {
        snprintf(text, sizeof text, "{\"renderer\": {\"ao\": \"%s\"}}",
                 sf_ao_mode_name((sf_ao_mode)mode));
        CHECK(sf_test_write_file(path, text));
        settings = sf_render_settings_defaults();
        CHECK_MSG(sf_scene_load_file(path, &scene, &settings, &err), "%s", err.message);
        sf_ao_mode named;
        CHECK(sf_ao_mode_from_name(sf_ao_mode_name((sf_ao_mode)mode), &named) &&
              named == (sf_ao_mode)mode);
        CHECK(settings.ao == (sf_ao_mode)mode);
    }
    sf_ao_mode unchanged = SF_AO_GTAO;
    CHECK(!sf_ao_mode_from_name("default", &unchanged) && unchanged == SF_AO_GTAO);
    CHECK(sf_ao_mode_resolve(SF_AO_DEFAULT, SF_SHADING_THESIS) == SF_AO_THESIS);
    CHECK(sf_ao_mode_resolve(SF_AO_DEFAULT, SF_SHADING_SKIN) == SF_AO_BAKED_GTAO);
    CHECK(sf_ao_mode_resolve(SF_AO_GTAO, SF_SHADING_THESIS) == SF_AO_GTAO);
}

int main(void)
{
    check_names();

    fixture f;
    if (!sf_test_open_skin(&f))
        return sf_test_finish("test_gtao");
    sf_scene_defaults(&f.scene);
    f.scene.width = f.scene.height = SIZE;
    /* GTAO reads the G-buffer alone: thesis mode is the cheaper frame. No
     * bump map in the default set: the normals are the geometric ones. */
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.lightmap_size = 64;
    f.settings.ao = SF_AO_GTAO;
    f.settings.gtao_radius_mm = 50;

    check_open_plane(&f, &(sf_camera){.position = {0, 3, 0}, .target = {0, 0, 0},
                                      .up = {0, 0, -1}, .fov_y_degrees = 40},
                     "square on");
    check_open_plane(&f, &(sf_camera){.position = {0, 1.5f, 2.598f}, .target = {0, 0, 0},
                                      .up = {0, 1, 0}, .fov_y_degrees = 40},
                     "60 degrees off its normal");
    check_corner(&f);
    check_composition(&f);
    check_finite(&f);

    sf_test_close_skin(&f);
    return sf_test_finish("test_gtao");
}
