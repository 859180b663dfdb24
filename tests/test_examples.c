/* The example programs (examples/), as test_install builds them against the
 * installed library, through find_package (examples-cmake) and through
 * pkg-config (examples-pkgconfig), run from each folder and their outputs
 * checked by invariants:
 *   - generate_maps: the PNG has the asked size, 3 or 4 channels, is not
 *     constant, and each sample is within one 8-bit code value of the same
 *     albedo generated here through the library and encoded by OCIO's sRGB
 *     (sf_colour_from_scene_linear), the mean within half a code value
 *     (rounding is unbiased: an encoding by another curve, gamma 2.2, is
 *     off by more than one on skin);
 *   - glfw_host (a window: CTest runs this test under xvfb-run): the
 *     screenshot has the host's toolbar and button colours exactly in their
 *     rectangles, skin-red pixels in the view below, and the studio's
 *     lighter sky above its floor there (the frame not upside down); with
 *     no display it fails with one line naming glfwInit;
 *   - egl_turntable: frame_0000.png to frame_N-1.png and no more, at the
 *     asked size, every two different, and frames 1 and N-1 (the orbit's
 *     direction and step, a whole turn in N frames) as the library draws
 *     them here with the camera turned by a rotation of its own: at most
 *     0.1% of samples more than one code value apart (the same GPU and
 *     driver: expected equal). Frame k and N-k are not mirror images (the
 *     creature is not symmetric, nor are the studio's lights), and the
 *     studio's bright panels, in view at some angles only, make a step of
 *     the orbit change a frame more than half a turn does, so neither can
 *     be an invariant.
 * Skipped, saying so, before test_install has built the examples, and when
 * glfw_host has no display (after the other checks passed). */
#include "sf_generator.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_session.h"
#include "test_util.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

static char output[16384];

/* generate_maps' size here: not its default (256), so --size must count. */
enum { ALBEDO_SIZE = 96 };

/* Runs an example from `folder` with arguments, and environment
 * ("NAME=VALUE ..." for the example alone, or ""); its exit status. */
static int run_example(const char *environment, const char *folder, const char *name,
                       const char *arguments)
{
    char command[16384];
    snprintf(command, sizeof command, "%s '%s/%s' %s", environment, folder, name, arguments);
    int status = sf_test_run(command, output, sizeof output);
    printf("%s %s: exit %d\n%s", name, arguments, status, output);
    return status;
}

/* Reads an 8-bit PNG of width x height with 3 or 4 channels, or fails a check. */
static bool read_png(const char *path, int width, int height, sf_image *image)
{
    sf_error err = {0};
    if (!sf_image_read(path, image, &err)) {
        CHECK_MSG(false, "%s", err.message);
        return false;
    }
    bool ok = image->type == SF_PIXEL_U8 && image->width == width && image->height == height &&
              (image->channels == 3 || image->channels == 4);
    CHECK_MSG(ok, "%s is %dx%d with %d channels of type %d, expected %dx%d 8-bit RGB(A)", path,
              image->width, image->height, image->channels, (int)image->type, width, height);
    return ok;
}

static const unsigned char *pixel(const sf_image *image, int x, int y)
{
    return (const unsigned char *)image->pixels + ((size_t)y * image->width + x) * image->channels;
}

/* --- generate_maps ------------------------------------------------------------ */

/* The human albedo at `size` as the example makes it, generated here
 * through the library and sRGB-encoded by OCIO: RGBA float, 0..1. */
static bool reference_albedo(int size, sf_image *out)
{
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context for the reference albedo: %s", err.message);
    sf_colour_config *colour = sf_colour_config_load(&err);
    sf_preset *preset = colour ? sf_preset_load_builtin("human", &err) : NULL;
    sf_generator *generator = preset ? sf_generator_create(colour, &err) : NULL;
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats stats;
    bool ok = generator &&
              sf_generator_run(generator, preset, &(sf_generate_desc){.size = size}, &set,
                               &stats, &err) &&
              sf_texture_read_image(set.textures[SF_CHANNEL_ALBEDO], out, &err) &&
              sf_colour_from_scene_linear(colour, NULL, out, &err);
    CHECK_MSG(ok, "reference albedo: %s", err.message);
    sf_generator_destroy(generator);
    sf_preset_free(preset);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return ok;
}

static void check_generate_maps(const char *folder, const char *tmp, const sf_image *reference)
{
    char path[4200], arguments[4400];
    snprintf(path, sizeof path, "%s/albedo.png", tmp);
    snprintf(arguments, sizeof arguments, "'%s' --size %d", path, ALBEDO_SIZE);
    CHECK(run_example("", folder, "generate_maps", arguments) == 0);
    sf_image image = {0};
    if (read_png(path, ALBEDO_SIZE, ALBEDO_SIZE, &image) && reference->pixels) {
        const float *expected = reference->pixels;
        double sum = 0, expected_sum = 0;
        int low = 255, high = 0, worst = 0;
        for (int y = 0; y < ALBEDO_SIZE; y++)
            for (int x = 0; x < ALBEDO_SIZE; x++)
                for (int c = 0; c < 3; c++) {
                    int got = pixel(&image, x, y)[c];
                    float want =
                        255 * fminf(fmaxf(expected[(y * ALBEDO_SIZE + x) * 4 + c], 0), 1);
                    int off = abs(got - (int)lrintf(want));
                    worst = off > worst ? off : worst;
                    low = got < low ? got : low;
                    high = got > high ? got : high;
                    sum += got;
                    expected_sum += want;
                }
        double count = 3.0 * ALBEDO_SIZE * ALBEDO_SIZE;
        printf("generate_maps: samples %d..%d, mean %.3f (the library's %.3f), at worst %d "
               "code values off\n", low, high, sum / count, expected_sum / count, worst);
        CHECK_MSG(high - low >= 4, "the albedo is constant (%d..%d)", low, high);
        CHECK_MSG(worst <= 1, "a sample is %d code values from the library's", worst);
        CHECK_NEAR(sum / count, expected_sum / count, 0.5);
    }
    sf_image_free(&image);
}

/* --- glfw_host ---------------------------------------------------------------- */

/* examples/glfw_host.c's window and UI, top left origin. */
enum { HOST_WIDTH = 480, HOST_HEIGHT = 300, TOOLBAR = 36 };
enum { BUTTON_LEFT = 8, BUTTON_TOP = 6, BUTTON_WIDTH = 80, BUTTON_HEIGHT = 24 };
static const unsigned char toolbar_colour[3] = {40, 44, 52}, button_colour[3] = {64, 156, 255};

static bool in_button(int x, int y)
{
    return x >= BUTTON_LEFT && x < BUTTON_LEFT + BUTTON_WIDTH && y >= BUTTON_TOP &&
           y < BUTTON_TOP + BUTTON_HEIGHT;
}

/* The studio's background is grey; the octopus skin is red over green and blue. */
static bool skin_red(const unsigned char *p)
{
    return p[0] > p[1] + 24 && p[0] > p[2] + 24;
}

static double mean_grey(const sf_image *image, int x0, int x1, int y0, int y1)
{
    double sum = 0;
    for (int y = y0; y < y1; y++)
        for (int x = x0; x < x1; x++)
            sum += pixel(image, x, y)[0] + pixel(image, x, y)[1] + pixel(image, x, y)[2];
    return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

static void check_screenshot(const char *path)
{
    sf_image image = {0};
    if (!read_png(path, HOST_WIDTH, HOST_HEIGHT, &image)) {
        sf_image_free(&image);
        return;
    }
    int wrong_ui = 0, red = 0;
    for (int y = 0; y < HOST_HEIGHT; y++)
        for (int x = 0; x < HOST_WIDTH; x++) {
            const unsigned char *p = pixel(&image, x, y);
            if (y < TOOLBAR)
                wrong_ui += memcmp(p, in_button(x, y) ? button_colour : toolbar_colour, 3) != 0;
            else
                red += skin_red(p);
        }
    int view = HOST_WIDTH * (HOST_HEIGHT - TOOLBAR);
    printf("glfw_host: %d toolbar pixels off its colours, %.1f%% of the view skin-red\n",
           wrong_ui, 100.0 * red / view);
    CHECK_MSG(wrong_ui == 0, "%d pixels of the toolbar are not the host's colours", wrong_ui);
    CHECK_MSG(red > view / 20, "only %d of %d pixels of the view show skin", red, view);
    /* Left of the creature: the studio's sky in the view's top quarter is
     * lighter than its floor in the bottom quarter. */
    int quarter = (HOST_HEIGHT - TOOLBAR) / 4;
    double sky = mean_grey(&image, 0, 40, TOOLBAR, TOOLBAR + quarter);
    double floor = mean_grey(&image, 0, 40, HOST_HEIGHT - quarter, HOST_HEIGHT);
    CHECK_MSG(sky > floor + 16, "the view's top (%.1f) is not lighter than its bottom (%.1f)",
              sky, floor);
    sf_image_free(&image);
}

/* Returns false when there is no display to run it on. */
static bool check_glfw_host(const char *folder, const char *tmp)
{
    char command[16384];
    snprintf(command, sizeof command, "env -u DISPLAY -u WAYLAND_DISPLAY '%s/glfw_host' --frames 1",
             folder);
    CHECK(sf_test_run(command, output, sizeof output) == 1);
    CHECK_MSG(strstr(output, "glfwInit failed"), "without a display: %s", output);
    if (!getenv("DISPLAY") && !getenv("WAYLAND_DISPLAY"))
        return false;
    char path[4200], arguments[4400];
    snprintf(path, sizeof path, "%s/host.png", tmp);
    /* As a host should, glfw_host ends with glfwTerminate, which unloads
     * libGL and with it Mesa's driver; LeakSanitizer (the Sanitize build)
     * then finds the driver's allocations in an unloaded module, which no
     * suppression can name. The library's own leaks are checked by the
     * tests that keep GLFW initialised (test_preview: gl_context_glfw.c). */
    snprintf(arguments, sizeof arguments, "--frames 3 --screenshot '%s'", path);
    CHECK(run_example("LSAN_OPTIONS=detect_leaks=0", folder, "glfw_host", arguments) == 0);
    check_screenshot(path);
    return true;
}

/* --- egl_turntable ------------------------------------------------------------ */

enum { FRAMES = 8, FRAME_WIDTH = 128, FRAME_HEIGHT = 96 };

/* Frame `index` of the turntable as examples/egl_turntable.c sets it up
 * (the default scene, the built-in octopus skin at 256 texels, lightmap
 * 512), drawn here through the library on a context of its own, with the
 * camera turned 360 * index / FRAMES degrees about the vertical through
 * its target by a rotation of its offset (counter-clockwise seen from
 * above, as the orbit's yaw grows). */
static bool reference_frame(int index, sf_image *out)
{
    sf_scene scene;
    sf_scene_defaults(&scene);
    scene.width = FRAME_WIDTH;
    scene.height = FRAME_HEIGHT;
    float angle = 2 * 3.14159265f * index / FRAMES, c = cosf(angle), s = sinf(angle);
    float x = scene.camera.position[0] - scene.camera.target[0];
    float z = scene.camera.position[2] - scene.camera.target[2];
    scene.camera.position[0] = scene.camera.target[0] + c * x + s * z;
    scene.camera.position[2] = scene.camera.target[2] - s * x + c * z;
    sf_render_settings settings = sf_render_settings_defaults();
    settings.lightmap_size = 512;
    sf_error err = {0};
    sf_session session = {0};
    sf_preset *skin = sf_preset_load_builtin("octopus", &err);
    bool ok = skin && sf_session_open(&session,
                                      &(sf_session_desc){.scene = &scene, .settings = &settings,
                                                         .preset = skin, .texture_size = 256},
                                      &err);
    if (ok)
        sf_render_settings_apply_texture_set(&settings, &session.set);
    ok = ok && sf_session_draw(&session, &scene, &settings, &err) &&
         sf_renderer_read_display(session.renderer, out, &err);
    CHECK_MSG(ok, "reference frame %d: %s", index, err.message);
    sf_session_close(&session);
    sf_preset_free(skin);
    return ok;
}

/* The share of colour samples more than one code value apart. */
static double fraction_differing(const sf_image *a, const sf_image *b)
{
    size_t differing = 0;
    for (int y = 0; y < a->height; y++)
        for (int x = 0; x < a->width; x++)
            for (int c = 0; c < 3; c++)
                differing += abs((int)pixel(a, x, y)[c] - (int)pixel(b, x, y)[c]) > 1;
    return (double)differing / (3.0 * a->width * a->height);
}

static void check_egl_turntable(const char *folder, const char *tmp,
                                const sf_image references[FRAMES])
{
    char out[4200], arguments[4400], path[4400];
    snprintf(out, sizeof out, "%s/turntable", tmp);
    snprintf(arguments, sizeof arguments, "'%s' --frames %d --size %dx%d", out, FRAMES,
             FRAME_WIDTH, FRAME_HEIGHT);
    CHECK(run_example("", folder, "egl_turntable", arguments) == 0);
    sf_image frames[FRAMES] = {{0}};
    bool all = true;
    for (int i = 0; i < FRAMES; i++) {
        snprintf(path, sizeof path, "%s/frame_%04d.png", out, i);
        all = read_png(path, FRAME_WIDTH, FRAME_HEIGHT, &frames[i]) && all;
    }
    snprintf(path, sizeof path, "%s/frame_%04d.png", out, FRAMES);
    CHECK_MSG(!sf_test_file_exists(path), "%s: more frames than asked", path);
    for (int i = 0; all && i < FRAMES; i++) {
        for (int j = i + 1; j < FRAMES; j++)
            CHECK_MSG(fraction_differing(&frames[i], &frames[j]) > 0.01,
                      "frames %d and %d are (nearly) the same", i, j);
        if (references[i].pixels) {
            double differing = fraction_differing(&frames[i], &references[i]);
            printf("egl_turntable: frame %d, %.4f%% of samples off the library's\n", i,
                   100 * differing);
            CHECK_MSG(differing <= 0.001, "frame %d: %.2f%% of its samples are more than one "
                      "code value from the library's frame", i, 100 * differing);
        }
    }
    for (int i = 0; i < FRAMES; i++)
        sf_image_free(&frames[i]);
}

int main(void)
{
    const char *ways[] = {"cmake", "pkgconfig"};
    char folders[2][4200];
    struct stat info;
    for (int i = 0; i < 2; i++) {
        snprintf(folders[i], sizeof folders[i], "%s-%s", SKINFORGE_EXAMPLES_DIR, ways[i]);
        if (stat(folders[i], &info) != 0)
            sf_test_skip("%s does not exist: test_install builds the examples (ctest -R "
                         "'test_install|test_examples')", folders[i]);
    }
    sf_image reference = {0}, references[FRAMES] = {{0}};
    reference_albedo(ALBEDO_SIZE, &reference);
    /* The first step of the orbit (its direction and size) and the last (a
     * whole turn in FRAMES frames). */
    reference_frame(1, &references[1]);
    reference_frame(FRAMES - 1, &references[FRAMES - 1]);
    bool displayed = true;
    for (int i = 0; i < 2; i++) {
        printf("--- the examples built through %s: %s\n", ways[i], folders[i]);
        char name[64];
        snprintf(name, sizeof name, "test_examples_%s", ways[i]);
        const char *tmp = sf_test_tmpdir(name);
        check_generate_maps(folders[i], tmp, &reference);
        displayed = check_glfw_host(folders[i], tmp) && displayed;
        check_egl_turntable(folders[i], tmp, references);
    }
    sf_image_free(&reference);
    for (int i = 0; i < FRAMES; i++)
        sf_image_free(&references[i]);
    if (!displayed && !sf_test_failures)
        sf_test_skip("glfw_host has no display to open its window on (run under xvfb-run); "
                     "generate_maps and egl_turntable passed");
    return sf_test_finish("test_examples");
}
