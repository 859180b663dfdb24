/* Skin mode works in millimetres (sf_mesh_mm_per_unit, the stretch map),
 * not in scene units or texels:
 *  - the creature with its unit doubled and the scatter radius doubled
 *    renders the same image (transmission's thickness doubles too, and
 *    T(d) depends on d / radius); doubling the unit alone does not, so
 *    the comparison can tell;
 *  - 512 and 1024 texel lightmaps give nearly the same final image;
 *  - on a plane whose UVs are stretched 4:1 (12.8 mm along u, 51.2 mm
 *    along v), one lit texel spreads as far in mm along both axes. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { FRAME = 192 };

typedef sf_test_skin fixture;

/* The creature (detail 1) fitted to the unit sphere, one file unit
 * `unit_scale` times its own length. */
static bool set_creature(fixture *f, float unit_scale)
{
    sf_mesh mesh;
    sf_error err = {0};
    if (!sf_mesh_make_creature(&(sf_creature_desc){.detail = 1}, &mesh, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return false;
    }
    mesh.metres_per_unit *= unit_scale;
    sf_mesh_fit_unit_sphere(&mesh);
    return sf_test_set_mesh(f->renderer, &mesh);
}

/* The display-encoded final frame (RGBA8). */
static bool draw_final(fixture *f, float unit_scale, float radius, int lightmap,
                       sf_image *out)
{
    sf_image linear = {0};
    sf_error err = {0};
    for (int c = 0; c < 3; c++)
        f->settings.skin.scatter_radius_mm[c] = radius;
    f->settings.lightmap_size = lightmap;
    bool ok = set_creature(f, unit_scale) &&
              sf_test_draw(f->renderer, &f->scene, &f->settings, &linear);
    sf_image_free(&linear);
    ok = ok && sf_renderer_read_display(f->renderer, out, &err);
    CHECK_MSG(ok || !err.message[0], "%s", err.message);
    return ok;
}

/* How two RGBA8 frames differ: the fraction of colour samples more than
 * `codes` apart and the mean absolute difference (in 0..1). */
typedef struct difference {
    double beyond, mean;
} difference;

static difference compare(const sf_image *a, const sf_image *b, int codes)
{
    const unsigned char *p = a->pixels, *q = b->pixels;
    long samples = (long)a->width * a->height, beyond = 0;
    double sum = 0;
    for (long i = 0; i < samples; i++)
        for (int c = 0; c < 3; c++) {
            int d = abs(p[4 * i + c] - q[4 * i + c]);
            beyond += d > codes;
            sum += d / 255.0;
        }
    return (difference){(double)beyond / (3.0 * samples), sum / (3.0 * samples)};
}

/* Unit and radius doubled together: 99% of samples within one code and a
 * mean difference under 0.002 (the taps' offsets are rounded from the
 * same sigma in texels, so only float rounding differs). The unit alone
 * doubled (a profile half as wide on the surface) must miss that bound.
 * 1024 against 512 texels: the profile is the same in mm, but texels
 * round the taps' offsets and the G-buffer reads the lightmap bilinearly:
 * 97% of samples within two codes, mean under 0.002. */
static void check_units_and_lightmap_size(fixture *f)
{
    sf_image base = {0}, both = {0}, unit_only = {0}, fine = {0};
    if (draw_final(f, 1, 2, 512, &base) && draw_final(f, 2, 4, 512, &both) &&
        draw_final(f, 2, 2, 512, &unit_only) && draw_final(f, 1, 2, 1024, &fine)) {
        difference same = compare(&base, &both, 1), control = compare(&base, &unit_only, 1);
        difference sizes = compare(&base, &fine, 2);
        printf("unit and radius x2: %.3f%% of samples beyond 1 code, mean %.5f\n",
               100 * same.beyond, same.mean);
        printf("unit x2 alone (control): %.3f%% beyond 1 code, mean %.5f\n",
               100 * control.beyond, control.mean);
        printf("lightmap 1024 vs 512: %.3f%% beyond 2 codes, mean %.5f\n",
               100 * sizes.beyond, sizes.mean);
        CHECK(same.beyond <= 0.01 && same.mean < 0.002);
        CHECK(control.beyond > 0.01 || control.mean >= 0.002);
        CHECK(sizes.beyond <= 0.03 && sizes.mean < 0.002);
    }
    sf_image_free(&base);
    sf_image_free(&both);
    sf_image_free(&unit_only);
    sf_image_free(&fine);
}

/* One lit texel at radius 0.5 mm on the 4:1 plane: u texels are 0.025 mm,
 * v texels 0.1 mm, so the spread in texels differs fourfold and in mm must
 * not. Red and green within 10%; blue's narrow Gaussians (0.04 mm) are
 * under a v texel, so it is printed only. */
static void check_stretch(fixture *f)
{
    enum { LIGHTMAP = 512, AT = LIGHTMAP / 2 };
    const float width_mm = 12.8f, depth_mm = 51.2f;
    sf_mesh mesh;
    if (!sf_test_make_impulse_plane(width_mm, depth_mm, LIGHTMAP, AT, AT, &mesh) ||
        !sf_test_set_mesh(f->renderer, &mesh))
        return;
    for (int c = 0; c < 3; c++)
        f->settings.skin.scatter_radius_mm[c] = 0.5f;
    f->settings.lightmap_size = LIGHTMAP;
    f->settings.view = SF_VIEW_LIGHTMAP_BLURRED;
    sf_test_light_from_above(&f->scene);
    /* No transmission: the cells facing away from the light are a sheet of
     * no thickness, which transmits all (T(0) = 1). */
    f->settings.effects.shadows = f->settings.effects.transmission = false;
    sf_image blurred = {0};
    if (!sf_test_draw(f->renderer, &f->scene, &f->settings, &blurred))
        return;
    for (int c = 0; c < 3; c++) {
        sf_test_spread s = sf_test_measure_spread(&blurred, c, AT, LIGHTMAP - 1 - AT);
        double along_u = sqrt(s.variance_x) * width_mm / LIGHTMAP;
        double along_v = sqrt(s.variance_y) * depth_mm / LIGHTMAP;
        printf("stretch 4:1 channel %d: spread %.4f mm along u (%.1f texels), %.4f mm along "
               "v (%.1f texels)\n", c, along_u, sqrt(s.variance_x), along_v,
               sqrt(s.variance_y));
        CHECK(s.total > 0);
        if (c < 2)
            CHECK(fabs(along_u / along_v - 1) <= 0.10);
    }
    sf_image_free(&blurred);
}

int main(void)
{
    fixture f;
    if (!sf_test_open_skin(&f))
        goto done;
    /* The creature in the studio under three lights, bump mapped. */
    sf_scene_defaults(&f.scene);
    f.scene.width = f.scene.height = FRAME;
    f.settings.effects.bump = true;
    check_units_and_lightmap_size(&f);
    check_stretch(&f);
done:
    sf_test_close_skin(&f);
    return sf_test_finish("test_skin_units");
}
