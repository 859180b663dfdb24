/* Screen-space ambient occlusion (thesis 3.2): hemisphere samples about the
 * normal tested against the depth buffer (3.2.1, 3.2.2), three scales of
 * radius (3.2.4), each blurred 3x3 (3.2.3) and combined by Equation 2,
 *   SSAO = (High^a Medium^b Low^c)^(1 / (a + b + c)).
 *  - a plane facing the camera occludes nothing: every map is 1;
 *  - in a 90-degree concave corner (a floor meeting a wall, the crease in
 *    the middle of the frame) occlusion is strong at the crease, absent on
 *    the open parts, and a little away from the crease only the wider
 *    (low-frequency) samples reach the wall: Low < High there;
 *  - the combined map is Equation 2 of the blurred maps, pixel by pixel,
 *    for the thesis's weights and for others;
 *  - zero samples occlude nothing. */
#include "sf_colour.h"
#include "sf_gl_context.h"
#include "sf_renderer.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* 320 pixels high: the thesis's radii (12, 60, 170 px at 1080) become 3.6,
 * 18 and 50 px. */
enum { SIZE = 320 };

typedef struct fixture {
    sf_gl_context *context;
    sf_colour_config *colour;
    sf_renderer *renderer;
    sf_scene scene;
    sf_render_settings settings;
} fixture;

/* The three blurred maps and their combination, one float per pixel each
 * (the ssao views are grey copies of one channel of the ssao target). */
typedef struct occlusion {
    float *map[4]; /* high, medium, low, combined */
} occlusion;

static void occlusion_free(occlusion *o)
{
    for (int k = 0; k < 4; k++)
        free(o->map[k]);
    memset(o, 0, sizeof *o);
}

static bool draw_occlusion(fixture *f, occlusion *out)
{
    static const sf_render_view views[4] = {SF_VIEW_SSAO_HIGH, SF_VIEW_SSAO_MEDIUM,
                                            SF_VIEW_SSAO_LOW, SF_VIEW_SSAO};
    memset(out, 0, sizeof *out);
    for (int k = 0; k < 4; k++) {
        sf_error err = {0};
        sf_image image = {0};
        f->settings.view = views[k];
        bool ok = sf_renderer_draw(f->renderer, &f->scene, &f->settings, &err) &&
                  sf_renderer_read_linear(f->renderer, &image, &err);
        CHECK_MSG(ok, "%s", err.message);
        if (!ok) {
            occlusion_free(out);
            return false;
        }
        out->map[k] = malloc((size_t)SIZE * SIZE * sizeof *out->map[k]);
        for (int i = 0; i < SIZE * SIZE; i++)
            out->map[k][i] = ((const float *)image.pixels)[4 * i];
        sf_image_free(&image);
    }
    return true;
}

/* Smallest and largest value of one map over a rectangle of pixels. */
static void map_range(const float *map, int x0, int y0, int x1, int y1, double *lowest,
                      double *highest)
{
    *lowest = INFINITY, *highest = -INFINITY;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++) {
            *lowest = fmin(*lowest, map[y * SIZE + x]);
            *highest = fmax(*highest, map[y * SIZE + x]);
        }
}

static double map_mean(const float *map, int x0, int y0, int x1, int y1)
{
    double sum = 0;
    for (int y = y0; y <= y1; y++)
        for (int x = x0; x <= x1; x++)
            sum += map[y * SIZE + x];
    return sum / ((double)(x1 - x0 + 1) * (y1 - y0 + 1));
}

/* A plane filling the frame, square to the view axis: every hemisphere
 * sample lies in front of it, so nothing is occluded (3.1: "1, for example
 * straight surface"), border included (samples off screen count as
 * unoccluded). */
static void check_facing_plane(fixture *f)
{
    sf_mesh plane;
    sf_error err = {0};
    CHECK(sf_mesh_make_plane(&(sf_plane_desc){.size = 8}, &plane, &err));
    if (!sf_test_set_mesh(f->renderer, &plane))
        return;
    f->scene.camera = (sf_camera){.position = {0, 3, 0}, .target = {0, 0, 0},
                                  .up = {0, 0, -1}, .fov_y_degrees = 40};
    occlusion o;
    if (!draw_occlusion(f, &o))
        return;
    static const char *const names[4] = {"high", "medium", "low", "combined"};
    for (int k = 0; k < 4; k++) {
        double lowest, highest;
        map_range(o.map[k], 0, 0, SIZE - 1, SIZE - 1, &lowest, &highest);
        printf("facing plane, %s: from %.5f to %.5f\n", names[k], lowest, highest);
        CHECK_NEAR(lowest, 1, 1e-3);
        CHECK_NEAR(highest, 1, 1e-3);
    }
    occlusion_free(&o);
}

/* Equation 2 of the blurred maps against the combined one. The shader
 * combined the maps at full precision; we read them back as stored in
 * half floats, each up to one spacing off (rounded toward zero, as
 * llvmpipe does: 2^-11 for values in [0.5, 1)), and the combination's own
 * store adds one more: under 2^-10, inside the 1e-3. */
static double worst_equation_2(const occlusion *o, const sf_ssao_scale scales[3],
                               long *compared)
{
    double a = scales[0].weight, b = scales[1].weight, c = scales[2].weight;
    double worst = 0;
    *compared = 0;
    for (int i = 0; i < SIZE * SIZE; i++) {
        double high = o->map[0][i], medium = o->map[1][i], low = o->map[2][i];
        double expected = pow(pow(high, a) * pow(medium, b) * pow(low, c), 1.0 / (a + b + c));
        worst = fmax(worst, fabs(o->map[3][i] - expected));
        (*compared)++;
    }
    return worst;
}

static void check_corner(fixture *f)
{
    sf_mesh corner;
    if (!sf_test_make_corner(&corner) || !sf_test_set_mesh(f->renderer, &corner))
        return;
    /* The crease across the middle row, the wall above it, the floor below. */
    f->scene.camera = sf_test_corner_camera;
    occlusion o;
    if (!draw_occlusion(f, &o))
        return;
    const int middle = SIZE / 2, x0 = SIZE / 4, x1 = 3 * SIZE / 4;
    /* Rows at the crease, 10 px from it (beyond the high radius's reach
     * of about 3.6 / sqrt 2 px in the image at 45 degrees, within the
     * low's 35), and beyond every radius (over 60 px). */
    double crease = map_mean(o.map[3], x0, middle - 1, x1, middle);
    double open_lowest, open_highest, wall_lowest, wall_highest;
    map_range(o.map[3], x0, SIZE - 60, x1, SIZE - 20, &open_lowest, &open_highest);
    map_range(o.map[3], x0, 20, x1, 60, &wall_lowest, &wall_highest);
    printf("corner, combined: %.4f at the crease; open floor %.4f to %.4f, open wall "
           "%.4f to %.4f\n", crease, open_lowest, open_highest, wall_lowest, wall_highest);
    CHECK(crease < 0.85);
    CHECK(open_lowest > 0.98);
    CHECK(wall_lowest > 0.98);
    for (int side = -1; side <= 1; side += 2) {
        int row = middle + side * 10;
        double high = map_mean(o.map[0], x0, row, x1, row);
        double medium = map_mean(o.map[1], x0, row, x1, row);
        double low = map_mean(o.map[2], x0, row, x1, row);
        printf("corner, 10 px %s the crease: high %.4f, medium %.4f, low %.4f\n",
               side < 0 ? "above (wall)" : "below (floor)", high, medium, low);
        CHECK(low < high - 0.05);
        CHECK(high > 0.95);
    }

    long compared;
    double worst = worst_equation_2(&o, f->settings.ssao, &compared);
    printf("corner, Equation 2 with a, b, c = %g, %g, %g: worst difference %.2e over %ld "
           "pixels\n", f->settings.ssao[0].weight, f->settings.ssao[1].weight,
           f->settings.ssao[2].weight, worst, compared);
    CHECK(worst <= 1e-3);
    occlusion_free(&o);

    /* Other weights: Equation 2 must follow them, not the defaults. */
    sf_render_settings thesis = f->settings;
    const float other_weights[SF_SSAO_SCALES] = {3, 0.5f, 1.5f};
    for (int k = 0; k < SF_SSAO_SCALES; k++)
        f->settings.ssao[k].weight = other_weights[k];
    if (draw_occlusion(f, &o)) {
        worst = worst_equation_2(&o, f->settings.ssao, &compared);
        double with_thesis_weights = worst_equation_2(&o, thesis.ssao, &compared);
        printf("corner, Equation 2 with a, b, c = 3, 0.5, 1.5: worst difference %.2e "
               "(against the thesis's weights: %.2e)\n", worst, with_thesis_weights);
        CHECK(worst <= 1e-3);
        CHECK(with_thesis_weights > 1e-2);
        occlusion_free(&o);
    }

    /* No samples: nothing is tested, nothing occluded. */
    for (int k = 0; k < SF_SSAO_SCALES; k++)
        f->settings.ssao[k].samples = 0;
    if (draw_occlusion(f, &o)) {
        long not_one = 0;
        for (int k = 0; k < 4; k++)
            for (int i = 0; i < SIZE * SIZE; i++)
                not_one += o.map[k][i] != 1.0f;
        printf("corner, 0 samples: %ld values other than 1\n", not_one);
        CHECK(not_one == 0);
        occlusion_free(&o);
    }
    f->settings = thesis;
}

int main(void)
{
    fixture f = {0};
    if (!sf_test_open_renderer(&f.context, &f.colour, &f.renderer))
        return sf_test_finish("test_ssao");

    CHECK(sf_test_set_studio(f.renderer, 32));
    sf_scene_defaults(&f.scene);
    f.scene.width = f.scene.height = SIZE;
    /* The thesis's SSAO settings (3.2.4); no bump map in the default set,
     * so the G-buffer normals are the geometric ones. */
    f.settings = sf_render_settings_thesis_defaults();
    f.settings.lightmap_size = 64;

    check_facing_plane(&f);
    check_corner(&f);

    sf_test_close_renderer(f.context, f.colour, f.renderer);
    return sf_test_finish("test_ssao");
}
