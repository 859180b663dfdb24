/* sf_colour: the embedded config and $OCIO, every colour space of the
 * embedded config against independently derived values, the display views
 * on the CPU, and the GPU shader with the tables it samples. */
#include "sf_colour.h"
#include "sf_file.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const char *test_dir;

/* A float image holding `count` RGB pixels. */
static sf_image rgb_image(const float *rgb, int count)
{
    sf_image image;
    sf_error err;
    if (!sf_image_alloc(&image, count, 1, 3, SF_PIXEL_FLOAT, &err)) {
        fprintf(stderr, "%s\n", err.message);
        exit(1);
    }
    memcpy(image.pixels, rgb, sizeof(float) * 3 * (size_t)count);
    return image;
}

static float sample(const sf_image *image, int index)
{
    return ((const float *)image->pixels)[index];
}

static void check_pixels_near(const sf_image *image, const float *expected,
                              int count, double tolerance)
{
    for (int i = 0; i < count * 3; i++)
        CHECK_NEAR(sample(image, i), expected[i], tolerance);
}

static bool listed(const char *name, int count,
                   const char *(*name_at)(const sf_colour_config *, int),
                   const sf_colour_config *config)
{
    for (int i = 0; i < count; i++)
        if (strcmp(name_at(config, i), name) == 0)
            return true;
    return false;
}

static bool view_listed(const sf_colour_config *config, const char *view)
{
    for (int i = 0; i < sf_colour_view_count(config, NULL); i++)
        if (strcmp(sf_colour_view_name(config, NULL, i), view) == 0)
            return true;
    return false;
}

static void test_names(const sf_colour_config *config)
{
    CHECK(strcmp(sf_colour_config_source(config), "built-in") == 0);
    CHECK(strcmp(sf_colour_default_display(config), "sRGB - Display") == 0);
    CHECK(listed("sRGB - Display", sf_colour_display_count(config),
                 sf_colour_display_name, config));
    CHECK(strcmp(sf_colour_default_view(config, NULL), "Standard") == 0);
    CHECK(view_listed(config, "Standard"));
    CHECK(view_listed(config, "ACES 1.0 - SDR Video"));
    CHECK(view_listed(config, "Raw"));
    CHECK(sf_colour_view_count(config, "sRGB - Display") == 3);
    static const char *spaces[] = {"Linear Rec.709 (sRGB)", "sRGB - Texture", "ACEScg",
                                   "ACES2065-1", "CIE-XYZ-D65", "Raw"};
    for (size_t i = 0; i < sizeof spaces / sizeof spaces[0]; i++)
        CHECK_MSG(listed(spaces[i], sf_colour_space_count(config), sf_colour_space_name,
                         config),
                  "colour space %s missing", spaces[i]);
    CHECK(sf_colour_display_name(config, 99) == NULL);
    CHECK(sf_colour_view_name(config, NULL, 99) == NULL);
    CHECK(sf_colour_view_count(config, "No Such Display") == 0);
}

static void test_srgb_texture(const sf_colour_config *config)
{
    /* IEC 61966-2-1: 0.5 decodes to ((0.5 + 0.055) / 1.055)^2.4; below
     * 0.04045 the curve is linear with slope 1/12.92. */
    const float encoded[] = {0.5f, 0.04045f, 1, 0, 0.02f, 0.8f};
    const float linear[] = {0.214041f, 0.04045f / 12.92f, 1, 0, 0.02f / 12.92f,
                            0.603827f};
    sf_image image = rgb_image(encoded, 2);
    sf_error err;
    CHECK_MSG(sf_colour_to_scene_linear(config, NULL, &image, &err), "%s", err.message);
    for (int i = 0; i < 6; i++)
        CHECK_NEAR(sample(&image, i), linear[i], i == 0 || i == 5 ? 1e-4 : 1e-6);
    CHECK_MSG(sf_colour_from_scene_linear(config, "sRGB - Texture", &image, &err), "%s",
              err.message);
    check_pixels_near(&image, encoded, 2, 1e-5);
    sf_image_free(&image);

    /* Alpha passes through untouched. */
    sf_image rgba;
    CHECK(sf_image_alloc(&rgba, 1, 1, 4, SF_PIXEL_FLOAT, &err));
    memcpy(rgba.pixels, (float[]){0.5f, 0.5f, 0.5f, 0.25f}, sizeof(float) * 4);
    CHECK_MSG(sf_colour_to_scene_linear(config, "sRGB - Texture", &rgba, &err), "%s",
              err.message);
    CHECK_NEAR(sample(&rgba, 1), 0.214041, 1e-4);
    CHECK(sample(&rgba, 3) == 0.25f);
    sf_image_free(&rgba);
}

/* Converts the Rec.709 primaries from scene-linear into `space`: the columns
 * of the matrix, expected within 1e-5; then back to scene-linear. */
static void check_matrix(const sf_colour_config *config, const char *space,
                         const double matrix[3][3])
{
    const float primaries[] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    sf_image image = rgb_image(primaries, 3);
    sf_error err;
    CHECK_MSG(sf_colour_from_scene_linear(config, space, &image, &err), "%s", err.message);
    for (int column = 0; column < 3; column++)
        for (int row = 0; row < 3; row++)
            CHECK_MSG(fabs(sample(&image, column * 3 + row) - matrix[row][column]) < 1e-5,
                      "%s: row %d column %d is %.7f, not %.7f", space, row, column,
                      sample(&image, column * 3 + row), matrix[row][column]);
    CHECK_MSG(sf_colour_to_scene_linear(config, space, &image, &err), "%s", err.message);
    check_pixels_near(&image, primaries, 3, 1e-5);
    sf_image_free(&image);
}

static void test_linear_spaces(const sf_colour_config *config)
{
    /* Computed from the primaries and white points (BT.709 with D65; ACES
     * AP0 and AP1 with the ACES white, x 0.32168 y 0.33767), adapting D65 to
     * the ACES white with the Bradford transform, as OCIO's built-ins do. */
    static const double to_xyz[3][3] = {{0.4123908, 0.3575843, 0.1804808},
                                        {0.2126390, 0.7151687, 0.0721923},
                                        {0.0193308, 0.1191948, 0.9505322}};
    static const double to_acescg[3][3] = {{0.6130974, 0.3395231, 0.0473795},
                                           {0.0701937, 0.9163539, 0.0134524},
                                           {0.0206156, 0.1095698, 0.8698146}};
    static const double to_aces2065[3][3] = {{0.4396330, 0.3829887, 0.1773783},
                                             {0.0897764, 0.8134394, 0.0967841},
                                             {0.0175412, 0.1115466, 0.8709123}};
    check_matrix(config, "CIE-XYZ-D65", to_xyz);
    check_matrix(config, "ACEScg", to_acescg);
    check_matrix(config, "ACES2065-1", to_aces2065);

    /* The D65 white point in XYZ is Rec.709 white. */
    sf_image white = rgb_image((float[]){0.3127f / 0.3290f, 1, 0.3583f / 0.3290f}, 1);
    sf_error err;
    CHECK_MSG(sf_colour_to_scene_linear(config, "CIE-XYZ-D65", &white, &err), "%s",
              err.message);
    check_pixels_near(&white, (float[]){1, 1, 1}, 1, 1e-5);
    sf_image_free(&white);

    /* Data is never converted, whatever the numbers. */
    const float data[] = {-3, 0.5f, 70};
    sf_image raw = rgb_image(data, 1);
    CHECK_MSG(sf_colour_to_scene_linear(config, "Raw", &raw, &err), "%s", err.message);
    check_pixels_near(&raw, data, 1, 0);
    sf_image_free(&raw);
}

static double srgb_encode(double linear)
{
    return linear <= 0.0031308 ? linear * 12.92 : 1.055 * pow(linear, 1 / 2.4) - 0.055;
}

/* A grey ramp over 20 stops through the view: non-decreasing, in [0,1]. */
static void check_monotonic(const sf_colour_config *config, const char *view)
{
    enum { steps = 161 };
    float ramp[steps * 3];
    for (int i = 0; i < steps * 3; i++)
        ramp[i] = exp2f((float)(i / 3) / 8 - 12);
    sf_image image = rgb_image(ramp, steps);
    sf_error err;
    CHECK_MSG(sf_colour_apply_display(config, NULL, view, &image, &err), "%s", err.message);
    for (int i = 0; i < steps * 3; i++) {
        CHECK_MSG(sample(&image, i) >= 0 && sample(&image, i) <= 1, "%s: %g", view,
                  sample(&image, i));
        if (i >= 3)
            CHECK_MSG(sample(&image, i) >= sample(&image, i - 3),
                      "%s: not monotonic at step %d", view, i / 3);
    }
    sf_image_free(&image);
}

static void test_views_on_cpu(const sf_colour_config *config)
{
    /* Standard: the sRGB curve, clipped. */
    const float linear[] = {0.214041f, 0.214041f, 0.214041f, 2, 2, 2, -0.5f, 0, 1,
                            1,         0,         0};
    const float display[] = {0.5f, 0.5f, 0.5f, 1, 1, 1, 0, 0, 1, 1, 0, 0};
    sf_image image = rgb_image(linear, 4);
    sf_error err;
    CHECK_MSG(sf_colour_apply_display(config, NULL, NULL, &image, &err), "%s",
              err.message);
    check_pixels_near(&image, display, 4, 1e-4);
    sf_image_free(&image);

    /* ACES 1.0 SDR video, from its CTL (RRT + ODT.Academy.RGBmonitor_100nits
     * _dim): the tone scale takes scene 0.18 to 4.8 cd/m2 of a 0.02-48 range,
     * the dim-surround step raises Y to 0.9811, then the sRGB curve: 0.356.
     * (OCIO's splines follow the CTL to a few 1e-5 here.) */
    double y = pow((4.8 - 0.02) / (48 - 0.02), 0.9811);
    sf_image grey = rgb_image((float[]){0.18f, 0.18f, 0.18f}, 1);
    CHECK_MSG(sf_colour_apply_display(config, "sRGB - Display", "ACES 1.0 - SDR Video",
                                      &grey, &err),
              "%s", err.message);
    for (int c = 0; c < 3; c++)
        CHECK_NEAR(sample(&grey, c), srgb_encode(y), 1e-3);
    printf("ACES 1.0 - SDR Video: scene-linear 0.18 -> %.5f (expected %.5f)\n",
           sample(&grey, 0), srgb_encode(y));
    sf_image_free(&grey);

    check_monotonic(config, "Standard");
    check_monotonic(config, "ACES 1.0 - SDR Video");
}

static void test_errors(const sf_colour_config *config)
{
    sf_image image = rgb_image((float[]){0.5f, 0.5f, 0.5f}, 1);
    sf_error err;
    CHECK(!sf_colour_to_scene_linear(config, "No Such Space", &image, &err));
    CHECK_MSG(strstr(err.message, "No Such Space"), "%s", err.message);
    CHECK(!sf_colour_apply_display(config, NULL, "No Such View", &image, &err));
    CHECK_MSG(strstr(err.message, "No Such View"), "%s", err.message);
    sf_colour_display_shader shader;
    CHECK(!sf_colour_display_shader_create(config, "No Such Display", NULL, "f",
                                           &shader, &err));
    CHECK_MSG(strstr(err.message, "No Such Display"), "%s", err.message);
    CHECK(shader.glsl == NULL && shader.internal == NULL);
    sf_image_free(&image);

    sf_image bytes;
    CHECK(sf_image_alloc(&bytes, 1, 1, 3, SF_PIXEL_U8, &err));
    CHECK(!sf_colour_to_scene_linear(config, NULL, &bytes, &err));
    CHECK_MSG(strstr(err.message, "float RGB"), "%s", err.message);
    sf_image_free(&bytes);
    sf_image grey;
    CHECK(sf_image_alloc(&grey, 1, 1, 1, SF_PIXEL_FLOAT, &err));
    CHECK(!sf_colour_apply_display(config, NULL, NULL, &grey, &err));
    sf_image_free(&grey);
}

/* Builds the view's shader and checks its text and every table; returns
 * how many tables it samples. */
static int check_shader(const sf_colour_config *config, const char *display,
                        const char *view)
{
    static const char *sampler_types[] = {
        [SF_COLOUR_LUT_1D] = "sampler1D",
        [SF_COLOUR_LUT_2D] = "sampler2D",
        [SF_COLOUR_LUT_3D] = "sampler3D",
    };
    sf_colour_display_shader shader;
    sf_error err;
    if (!sf_colour_display_shader_create(config, display, view, "sf_display", &shader,
                                         &err)) {
        CHECK_MSG(false, "%s", err.message);
        return -1;
    }
    CHECK(strcmp(shader.function_name, "sf_display") == 0);
    CHECK_MSG(shader.glsl && strstr(shader.glsl, "vec4 sf_display("),
              "%s: no function in the GLSL", view);
    for (int i = 0; i < shader.lut_count; i++) {
        const sf_colour_lut *lut = &shader.luts[i];
        bool shape_ok = false;
        switch (lut->kind) {
        case SF_COLOUR_LUT_1D:
            shape_ok = lut->width > 1 && lut->height == 1 && lut->depth == 1;
            break;
        case SF_COLOUR_LUT_2D:
            shape_ok = lut->width > 1 && lut->height > 1 && lut->depth == 1;
            break;
        case SF_COLOUR_LUT_3D:
            shape_ok = lut->width > 1 && lut->height == lut->width &&
                       lut->depth == lut->width;
            break;
        }
        CHECK_MSG(shape_ok && (lut->channels == 1 || lut->channels == 3),
                  "%s: table %d is %dx%dx%d, %d channel(s)", view, i, lut->width,
                  lut->height, lut->depth, lut->channels);
        if (!shape_ok)
            continue;
        char declaration[256];
        snprintf(declaration, sizeof declaration, "uniform %s %s;",
                 sampler_types[lut->kind], lut->sampler_name);
        CHECK_MSG(strstr(shader.glsl, declaration), "%s: no \"%s\" in the GLSL", view,
                  declaration);
        size_t count = (size_t)lut->width * lut->height * lut->depth * lut->channels;
        size_t bad = 0;
        for (size_t v = 0; v < count; v++)
            bad += !isfinite(lut->values[v]);
        CHECK_MSG(bad == 0, "%s: table %d has %zu values not finite", view, i, bad);
    }
    int lut_count = shader.lut_count;
    sf_colour_display_shader_free(&shader);
    CHECK(shader.glsl == NULL && shader.luts == NULL);
    return lut_count;
}

static void write_table_files(void)
{
    char path[4096];
    /* y = x^2, 16 and 8192 entries: OCIO folds the long one into 2D rows. */
    static const int lengths[] = {16, 8192};
    static const char *names[] = {"short.spi1d", "long.spi1d"};
    for (int t = 0; t < 2; t++) {
        size_t size = 64 + (size_t)lengths[t] * 16;
        char *text = malloc(size);
        int used = snprintf(text, size, "Version 1\nFrom 0.0 1.0\nLength %d\n"
                                        "Components 1\n{\n", lengths[t]);
        for (int i = 0; i < lengths[t]; i++) {
            double x = (double)i / (lengths[t] - 1);
            used += snprintf(text + used, size - (size_t)used, "%.7f\n", x * x);
        }
        snprintf(text + used, size - (size_t)used, "}\n");
        sf_file_join(test_dir, names[t], path, sizeof path);
        CHECK(sf_test_write_file(path, text));
        free(text);
    }
    char cube[1024];
    int used = snprintf(cube, sizeof cube, "LUT_3D_SIZE 3\n");
    for (int i = 0; i < 27; i++)
        used += snprintf(cube + used, sizeof cube - (size_t)used, "%g %g %g\n",
                         (i % 3) / 2.0, (i / 3 % 3) / 2.0, (i / 9) / 2.0);
    sf_file_join(test_dir, "identity.cube", path, sizeof path);
    CHECK(sf_test_write_file(path, cube));
}

/* The tables hold what the files say: y = x^2, or the identity cube, which
 * OCIO lays out blue fastest (its GLSL swaps the coordinates to match). */
static void check_table_values(const sf_colour_lut *lut)
{
    size_t count = (size_t)lut->width * lut->height * lut->depth * lut->channels;
    for (size_t i = 0; i < count; i++)
        CHECK(lut->values[i] >= 0 && lut->values[i] <= 1);
    if (lut->kind == SF_COLOUR_LUT_1D) {
        CHECK(lut->width == 16 && lut->channels == 1);
        for (int i = 0; i < 16 && lut->width == 16; i++)
            CHECK_NEAR(lut->values[i], (i / 15.0) * (i / 15.0), 1e-6);
    }
    if (lut->kind == SF_COLOUR_LUT_2D)
        CHECK(lut->width * lut->height >= 8192 && lut->channels == 1);
    if (lut->kind == SF_COLOUR_LUT_3D && lut->width == 3) {
        for (int texel = 0; texel < 27; texel++) {
            const float *rgb = lut->values + texel * 3;
            CHECK_NEAR(rgb[0], (texel / 9) / 2.0, 1e-6);
            CHECK_NEAR(rgb[1], (texel / 3 % 3) / 2.0, 1e-6);
            CHECK_NEAR(rgb[2], (texel % 3) / 2.0, 1e-6);
        }
    }
}

static const char table_config[] =
    "ocio_profile_version: 2\n"
    "search_path: \".\"\n"
    "roles: {scene_linear: linear, default: linear}\n"
    "displays:\n"
    "  Tables:\n"
    "    - !<View> {name: Short 1D, colorspace: short}\n"
    "    - !<View> {name: Long 1D, colorspace: long}\n"
    "    - !<View> {name: Cube, colorspace: cube}\n"
    "colorspaces:\n"
    "  - !<ColorSpace> {name: linear}\n"
    "  - !<ColorSpace>\n"
    "    name: short\n"
    "    from_scene_reference: !<FileTransform> {src: short.spi1d, interpolation: linear}\n"
    "  - !<ColorSpace>\n"
    "    name: long\n"
    "    from_scene_reference: !<FileTransform> {src: long.spi1d, interpolation: linear}\n"
    "  - !<ColorSpace>\n"
    "    name: cube\n"
    "    from_scene_reference: !<FileTransform> {src: identity.cube, interpolation: tetrahedral}\n";

/* $OCIO names a config with one table per view, which also exercises the
 * LUT path that the embedded config (all analytic) never takes. */
static void test_ocio_variable(void)
{
    write_table_files();
    char path[4096];
    sf_file_join(test_dir, "tables.ocio", path, sizeof path);
    CHECK(sf_test_write_file(path, table_config));

    setenv("OCIO", path, 1);
    sf_error err;
    sf_colour_config *config = sf_colour_config_load(&err);
    CHECK_MSG(config, "%s", err.message);
    if (config) {
        CHECK(strcmp(sf_colour_config_source(config), path) == 0);
        CHECK(strcmp(sf_colour_default_display(config), "Tables") == 0);
        static const char *views[] = {"Short 1D", "Long 1D", "Cube"};
        static const sf_colour_lut_kind kinds[] = {SF_COLOUR_LUT_1D, SF_COLOUR_LUT_2D,
                                                   SF_COLOUR_LUT_3D};
        for (int v = 0; v < 3; v++) {
            CHECK_MSG(check_shader(config, NULL, views[v]) == 1, "%s", views[v]);
            sf_colour_display_shader shader;
            CHECK(sf_colour_display_shader_create(config, NULL, views[v], "f", &shader,
                                                  &err));
            CHECK(shader.lut_count == 1 && shader.luts[0].kind == kinds[v]);
            if (shader.lut_count == 1)
                check_table_values(&shader.luts[0]);
            sf_colour_display_shader_free(&shader);
        }
        sf_colour_config_free(config);
    }

    sf_file_join(test_dir, "absent.ocio", path, sizeof path);
    setenv("OCIO", path, 1);
    CHECK(sf_colour_config_load(&err) == NULL);
    CHECK_MSG(strstr(err.message, path), "no file name in: %s", err.message);

    setenv("OCIO", "", 1);
    config = sf_colour_config_load(&err);
    CHECK_MSG(config && strcmp(sf_colour_config_source(config), "built-in") == 0, "%s",
              config ? sf_colour_config_source(config) : err.message);
    sf_colour_config_free(config);
    unsetenv("OCIO");
}

int main(void)
{
    test_dir = sf_test_tmpdir("test_colour");
    unsetenv("OCIO");
    sf_error err;
    sf_colour_config *config = sf_colour_config_load(&err);
    if (!config) {
        fprintf(stderr, "embedded config: %s\n", err.message);
        return 1;
    }
    test_names(config);
    test_srgb_texture(config);
    test_linear_spaces(config);
    test_views_on_cpu(config);
    test_errors(config);
    static const char *views[] = {"Standard", "ACES 1.0 - SDR Video", "Raw"};
    for (int v = 0; v < 3; v++)
        printf("%s: the GPU shader samples %d table(s)\n", views[v],
               check_shader(config, NULL, views[v]));
    sf_colour_config_free(config);
    test_ocio_variable();
    return sf_test_finish("test_colour");
}
