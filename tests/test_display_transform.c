/* The display pass runs OCIO's generated GLSL on the GPU; here it must give
 * what OCIO's CPU processor gives for the same view, on a ramp from deep
 * shadow to far above white, for every view of the built-in config, with
 * exposure applied as 2^stops. */
#include "renderer_internal.h"
#include "sf_gl_context.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

enum { WIDTH = 256, HEIGHT = 4 };

/* Scene-linear values from 2^-12 to 2^6, grey and three tints (a row each). */
static void fill_ramp(float *rgba)
{
    static const float tints[HEIGHT][3] = {
        {1, 1, 1}, {1, 0.3f, 0.1f}, {0.2f, 1, 0.4f}, {0.1f, 0.2f, 1}};
    for (int y = 0; y < HEIGHT; y++)
        for (int x = 0; x < WIDTH; x++) {
            float value = exp2f(-12.0f + 18.0f * x / (WIDTH - 1));
            float *p = rgba + 4 * (y * WIDTH + x);
            for (int c = 0; c < 3; c++)
                p[c] = value * tints[y][c];
            p[3] = 1;
        }
}

static void check_view(const sf_colour_config *colour, const char *view, float exposure)
{
    sf_error err = {0};
    sf_pass_display pass;
    sf_gpu objects = {{0}};
    if (!sf_pass_display_create(&pass, &objects, colour, NULL, view, &err)) {
        CHECK_MSG(false, "%s: %s", view, err.message);
        return;
    }
    sf_present_targets targets = {.width = WIDTH, .height = HEIGHT};
    float *ramp = malloc(sizeof(float) * 4 * WIDTH * HEIGHT);
    fill_ramp(ramp);
    glCreateTextures(GL_TEXTURE_2D, 1, &targets.linear);
    glTextureStorage2D(targets.linear, 1, GL_RGBA32F, WIDTH, HEIGHT);
    glTextureSubImage2D(targets.linear, 0, 0, 0, WIDTH, HEIGHT, GL_RGBA, GL_FLOAT, ramp);
    glCreateTextures(GL_TEXTURE_2D, 1, &targets.display);
    glTextureStorage2D(targets.display, 1, GL_RGBA8, WIDTH, HEIGHT);
    sf_pass_display_run(&pass, &targets, exposure, true);
    unsigned char *gpu = malloc(4 * WIDTH * HEIGHT);
    glGetTextureImage(targets.display, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                      4 * WIDTH * HEIGHT, gpu);
    CHECK(glGetError() == GL_NO_ERROR);

    /* The CPU reference: the same exposure, then OCIO's CPU processor. */
    sf_image cpu = {.width = WIDTH, .height = HEIGHT, .channels = 4,
                    .type = SF_PIXEL_FLOAT, .pixels = ramp};
    for (int i = 0; i < WIDTH * HEIGHT; i++)
        for (int c = 0; c < 3; c++)
            ramp[4 * i + c] *= exp2f(exposure);
    CHECK_MSG(sf_colour_apply_display(colour, NULL, view, &cpu, &err), "%s", err.message);
    int worst = 0;
    for (int i = 0; i < WIDTH * HEIGHT; i++)
        for (int c = 0; c < 3; c++) {
            float expected = fminf(fmaxf(ramp[4 * i + c], 0.0f), 1.0f) * 255.0f;
            int difference = abs((int)gpu[4 * i + c] - (int)lrintf(expected));
            if (difference > worst)
                worst = difference;
        }
    /* One code value: the GPU rounds its float result to 8 bits itself. */
    printf("%s, exposure %+g: largest difference %d / 255\n", view, exposure, worst);
    CHECK(worst <= 1);
    free(ramp);
    free(gpu);
    glDeleteTextures(1, &targets.linear);
    glDeleteTextures(1, &targets.display);
    sf_pass_display_destroy(&pass);
}

int main(void)
{
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    sf_colour_config *colour = sf_colour_config_load(&err);
    CHECK_MSG(colour, "%s", err.message);
    const char *display = sf_colour_default_display(colour);
    int views = sf_colour_view_count(colour, display);
    CHECK(views >= 3);
    for (int i = 0; i < views; i++)
        check_view(colour, sf_colour_view_name(colour, display, i), 0.0f);
    check_view(colour, "Standard", -1.5f);
    check_view(colour, "ACES 1.0 - SDR Video", 2.0f);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return sf_test_finish("test_display_transform");
}
