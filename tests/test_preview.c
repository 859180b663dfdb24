/* The preview window, driven by --script under Xvfb (CTest runs this test
 * through xvfb-run; without a display it is skipped, saying so):
 *   - a scripted session's screenshots equal headless `render` of the same
 *     settings, camera moves included, within the stated tolerance;
 *   - the same script offscreen (--gl osmesa) gives the same images;
 *   - at 192 dpi the panel is twice as wide and the view the same image;
 *   - a hot reload of a broken preset keeps the last good image and reports
 *     the error with its line and column; a good one changes the image;
 *     a map given on the command line stays over the reloaded skin;
 *   - opening another preset: a broken one changes nothing, a good one
 *     renders as `render` does and takes the edits saved after;
 *   - node and preset parameters edited by the script regenerate the skin,
 *     save back into the file, and the texture set is written;
 *   - no display: one line that suggests `render`; bad scripts: located errors.
 * The Sanitize build runs the same sessions under LeakSanitizer: a leak at
 * exit makes skinforge exit non-zero, which fails the checks on its status. */
#include "sf_generator.h"
#include "sf_image.h"
#include "test_util.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static char output[65536];

/* View size and the quick settings every run shares. */
#define VIEW "--size 256x144 --lightmap-size 256"
#define TEXTURES "--texture-size 128"

/* Stated tolerance: at most 0.1% of samples differ by more than one 8-bit
 * code value (the same as between GPUs, docs/renderer.md). Here both sides
 * are Mesa's llvmpipe, so the images are expected to be equal or nearly. */
static double fraction_differing(const char *a_path, const char *b_path)
{
    sf_image a = {0}, b = {0};
    sf_error err = {0};
    bool ok = sf_image_read(a_path, &a, &err) && sf_image_read(b_path, &b, &err);
    CHECK_MSG(ok, "%s", err.message);
    double fraction = 1.0;
    if (ok && a.width == b.width && a.height == b.height && a.channels == b.channels &&
        a.type == SF_PIXEL_U8 && b.type == SF_PIXEL_U8) {
        size_t count = (size_t)a.width * a.height * a.channels, differing = 0;
        const unsigned char *x = a.pixels, *y = b.pixels;
        for (size_t i = 0; i < count; i++)
            differing += abs((int)x[i] - (int)y[i]) > 1;
        fraction = (double)differing / (double)count;
    } else if (ok) {
        CHECK_MSG(false, "%s is %dx%dx%d, %s is %dx%dx%d", a_path, a.width, a.height,
                  a.channels, b_path, b.width, b.height, b.channels);
    }
    sf_image_free(&a);
    sf_image_free(&b);
    return fraction;
}

static bool identical(const char *a_path, const char *b_path)
{
    sf_image a = {0}, b = {0};
    sf_error err = {0};
    bool same = sf_image_read(a_path, &a, &err) && sf_image_read(b_path, &b, &err) &&
                a.width == b.width && a.height == b.height && a.channels == b.channels &&
                memcmp(a.pixels, b.pixels, sf_image_size_bytes(&a)) == 0;
    sf_image_free(&a);
    sf_image_free(&b);
    return same;
}

static int run(const char *format, const char *tmp)
{
    char arguments[8192];
    snprintf(arguments, sizeof arguments, format, tmp, tmp, tmp, tmp, tmp, tmp);
    return sf_test_run_cli(arguments, output, sizeof output);
}

/* A script written as tmp/NAME from a format whose %s are tmp. */
static void write_script(const char *tmp, const char *name, const char *format, ...)
    __attribute__((format(printf, 3, 4)));
static void write_script(const char *tmp, const char *name, const char *format, ...)
{
    char script[8192], path[4200];
    va_list args;
    va_start(args, format);
    vsnprintf(script, sizeof script, format, args);
    va_end(args);
    snprintf(path, sizeof path, "%s/%s", tmp, name);
    CHECK(sf_test_write_file(path, script));
}

static void copy_file(const char *from, const char *to)
{
    FILE *in = fopen(from, "rb"), *out = fopen(to, "wb");
    CHECK(in && out);
    char buffer[65536];
    size_t n;
    while (in && out && (n = fread(buffer, 1, sizeof buffer, in)) > 0)
        fwrite(buffer, 1, n, out);
    if (in)
        fclose(in);
    if (out)
        fclose(out);
}

/* The window against headless render, for the final image, a buffer view,
 * changed parameters and an orbit. */
static void test_matches_render(const char *tmp)
{
    char path[4096];
    write_script(tmp, "session.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/final.png\"},\n"
             "  {\"set\": \"translucency\", \"value\": 3},\n"
             "  {\"set\": \"bumpiness\", \"value\": 0.5},\n"
             "  {\"set\": \"ssao\", \"value\": 0},\n"
             "  {\"screenshot\": \"%s/edited.png\"},\n"
             "  {\"view\": \"sss\"},\n"
             "  {\"screenshot\": \"%s/sss.png\"},\n"
             "  {\"view\": \"final\"},\n"
             "  {\"orbit\": [90, 0]},\n"
             "  {\"screenshot\": \"%s/orbit.png\"},\n"
             "  {\"screenshot\": \"%s/window.png\", \"panel\": true},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp, tmp, tmp, tmp);

    int status = run("preview presets/reptile.json " TEXTURES " " VIEW
                     " --script %s/session.json", tmp);
    CHECK_MSG(status == 0, "preview exited %d:\n%s", status, output);
    CHECK_MSG(strstr(output, "frames/s"), "no frame statistics:\n%s", output);

    status = run("render --preset presets/reptile.json " TEXTURES " " VIEW
                 " --gl osmesa --out %s/render-final.png", tmp);
    CHECK_MSG(status == 0, "%s", output);
    status = run("render --preset presets/reptile.json " TEXTURES " " VIEW
                 " --gl osmesa --translucency 3 --bumpiness 0.5 --no-ssao"
                 " --out %s/render-edited.png", tmp);
    CHECK_MSG(status == 0, "%s", output);
    status = run("render --preset presets/reptile.json " TEXTURES " " VIEW
                 " --gl osmesa --translucency 3 --bumpiness 0.5 --no-ssao --view sss"
                 " --out %s/render-sss.png", tmp);
    CHECK_MSG(status == 0, "%s", output);
    /* The default camera, (0, 0.15, 3.9) looking at the origin, turned 90
     * degrees about +Y (counter-clockwise seen from above) is at +X. */
    status = run("render --preset presets/reptile.json " TEXTURES " " VIEW
                 " --gl osmesa --translucency 3 --bumpiness 0.5 --no-ssao"
                 " --camera-position 3.9,0.15,0 --out %s/render-orbit.png", tmp);
    CHECK_MSG(status == 0, "%s", output);

    static const char *const names[] = {"final", "edited", "sss", "orbit"};
    for (int i = 0; i < 4; i++) {
        char shot[4096], render[4096];
        snprintf(shot, sizeof shot, "%s/%s.png", tmp, names[i]);
        snprintf(render, sizeof render, "%s/render-%s.png", tmp, names[i]);
        double fraction = fraction_differing(shot, render);
        printf("preview %s against render: %.4f%% of samples differ by more than 1\n",
               names[i], fraction * 100);
        CHECK_MSG(fraction <= 0.001, "%s: %.4f%% of samples differ by more than 1", names[i],
                  fraction * 100);
    }
    /* The edits took effect: the edited image is not the first one. */
    char first[4096], edited[4096];
    snprintf(first, sizeof first, "%s/final.png", tmp);
    snprintf(edited, sizeof edited, "%s/edited.png", tmp);
    CHECK(fraction_differing(first, edited) > 0.01);

    /* The whole window: the view plus the panel at its left. */
    sf_image window = {0};
    sf_error err = {0};
    snprintf(path, sizeof path, "%s/window.png", tmp);
    CHECK_MSG(sf_image_read(path, &window, &err), "%s", err.message);
    CHECK(window.width > 256 && window.height == 144);
    sf_image_free(&window);

    /* Offscreen, the same frame loop gives the same images. */
    status = run("preview presets/reptile.json " TEXTURES " " VIEW
                 " --gl osmesa --script %s/session.json", tmp);
    CHECK_MSG(status == 0, "headless preview exited %d:\n%s", status, output);
    snprintf(path, sizeof path, "%s/render-orbit.png", tmp);
    char orbit[4096];
    snprintf(orbit, sizeof orbit, "%s/orbit.png", tmp);
    CHECK(fraction_differing(orbit, path) <= 0.001);
}

/* HiDPI: with the display at 192 dpi (Xft.dpi, which GLFW reads for the
 * content scale, set on Xvfb's root window with xprop; CTest starts this
 * Xvfb with -noreset so the property outlives xprop), the panel and its
 * fonts are twice as large, the window is the view plus a panel of
 * 2 x 400 pixels, and the view is the same image as at scale 1 (the
 * render-final.png test_matches_render made). */
static void test_hidpi(const char *tmp)
{
    int set = system("xprop -root -f RESOURCE_MANAGER 8s -set RESOURCE_MANAGER "
                     "\"$(printf 'Xft.dpi:\\t192\\n')\"");
    CHECK_MSG(set == 0, "xprop (Debian's x11-utils) could not set Xft.dpi: status %d", set);
    char path[4096];
    write_script(tmp, "hidpi.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/hidpi-view.png\"},\n"
             "  {\"screenshot\": \"%s/hidpi-window.png\", \"panel\": true},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp);
    int status = run("preview presets/reptile.json " TEXTURES " " VIEW
                     " --script %s/hidpi.json", tmp);
    CHECK(system("xprop -root -remove RESOURCE_MANAGER") == 0);
    CHECK_MSG(status == 0, "preview at 192 dpi exited %d:\n%s", status, output);

    sf_image window = {0};
    sf_error err = {0};
    snprintf(path, sizeof path, "%s/hidpi-window.png", tmp);
    CHECK_MSG(sf_image_read(path, &window, &err), "%s", err.message);
    CHECK_MSG(window.width == 256 + 800 && window.height == 144,
              "the window at scale 2 is %dx%d, expected %dx144", window.width, window.height,
              256 + 800);
    sf_image_free(&window);
    char view[4096], render[4096];
    snprintf(view, sizeof view, "%s/hidpi-view.png", tmp);
    snprintf(render, sizeof render, "%s/render-final.png", tmp);
    double fraction = fraction_differing(view, render);
    printf("preview at 192 dpi against render: %.4f%% of samples differ by more than 1\n",
           fraction * 100);
    CHECK(fraction <= 0.001);
}

/* Hot reload: a broken save keeps the last good skin and says where the
 * error is; a good save changes the image. */
static void test_hot_reload(const char *tmp)
{
    char preset[4096], broken[4096], changed[4096];
    snprintf(preset, sizeof preset, "%s/skin.json", tmp);
    snprintf(broken, sizeof broken, "%s/broken.json", tmp);
    snprintf(changed, sizeof changed, "%s/changed.json", tmp);
    copy_file("presets/reptile.json", preset);
    char *text = NULL;
    FILE *file = fopen(preset, "rb");
    CHECK(file);
    if (!file)
        return;
    text = calloc(1, 1 << 20);
    size_t size = fread(text, 1, (1 << 20) - 1, file);
    fclose(file);
    text[size] = '\0';
    /* Broken: "resolution" becomes a string; the error must say where. */
    char *resolution = strstr(text, "\"resolution\":");
    CHECK(resolution != NULL);
    if (!resolution) {
        free(text);
        return;
    }
    char *value = resolution + strlen("\"resolution\":");
    while (*value == ' ')
        value++;
    char *after = value;
    while (*after >= '0' && *after <= '9')
        after++;
    int line = 1, column = 1;
    for (const char *c = text; c < value; c++)
        line += *c == '\n', column = *c == '\n' ? 1 : column + 1;
    char expected[256];
    snprintf(expected, sizeof expected, "skin.json:%d:%d: resolution: expected an integer", line,
             column);
    FILE *out = fopen(broken, "wb");
    fwrite(text, 1, (size_t)(value - text), out);
    fputs("\"big\"", out);
    fputs(after, out);
    fclose(out);
    /* Changed: the skin tone's colours turn blue. */
    char *colour = strstr(text, "\"colour_a\": [");
    CHECK(colour != NULL);
    if (colour)
        memcpy(colour + strlen("\"colour_a\": ["), "0.05, 0.10, 0.90", 16);
    CHECK(sf_test_write_file(changed, text));
    free(text);

    write_script(tmp, "reload.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/before.png\"},\n"
             "  {\"replace_preset\": \"broken.json\"},\n"
             "  {\"wait\": 2, \"screenshot\": \"%s/after-broken.png\"},\n"
             "  {\"replace_preset\": \"changed.json\"},\n"
             "  {\"wait\": 2, \"screenshot\": \"%s/after-changed.png\"},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp, tmp);
    int status = run("preview %s/skin.json " TEXTURES " " VIEW " --script %s/reload.json", tmp);
    CHECK_MSG(status == 0, "preview exited %d:\n%s", status, output);
    CHECK_MSG(strstr(output, "reload failed, the last good skin stays") &&
                  strstr(output, expected),
              "no located error:\n%s", output);
    CHECK_MSG(strstr(output, "ms from the save to the frame"), "no reload latency:\n%s", output);

    char before[4096], after_broken[4096], after_changed[4096];
    snprintf(before, sizeof before, "%s/before.png", tmp);
    snprintf(after_broken, sizeof after_broken, "%s/after-broken.png", tmp);
    snprintf(after_changed, sizeof after_changed, "%s/after-changed.png", tmp);
    CHECK_MSG(identical(before, after_broken), "the broken save changed the image");
    CHECK_MSG(fraction_differing(before, after_changed) > 0.01,
              "the good save did not change the image");

    /* Opened on a preset that does not load yet: the window opens with the
     * error, and the fixed file, once saved, gives the skin. */
    copy_file(broken, preset);
    write_script(tmp, "fix.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/unloaded.png\"},\n"
             "  {\"replace_preset\": \"changed.json\"},\n"
             "  {\"wait\": 2, \"screenshot\": \"%s/fixed.png\"},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp);
    status = run("preview %s/skin.json " TEXTURES " " VIEW " --script %s/fix.json", tmp);
    CHECK_MSG(status == 0, "preview on a broken preset exited %d:\n%s", status, output);
    CHECK_MSG(strstr(output, "does not load yet") && strstr(output, expected),
              "no located error at the start:\n%s", output);
    char unloaded[4096], fixed[4096];
    snprintf(unloaded, sizeof unloaded, "%s/unloaded.png", tmp);
    snprintf(fixed, sizeof fixed, "%s/fixed.png", tmp);
    CHECK(identical(fixed, after_changed));
    CHECK(fraction_differing(unloaded, fixed) > 0.01);
}

/* An --albedo-map given on the command line stays over the generated
 * albedo after a reload (the changed.json test_hot_reload made turns the
 * generated skin blue; the map is red): the reloaded frame equals render
 * of the changed preset with the same map. Offscreen, to keep it short. */
static void test_maps_survive_reload(const char *tmp)
{
    char preset[4096], map[4096];
    snprintf(preset, sizeof preset, "%s/mapped.json", tmp);
    snprintf(map, sizeof map, "%s/red.png", tmp);
    copy_file("presets/reptile.json", preset);
    sf_image red = {0};
    sf_error err = {0};
    bool made = sf_image_alloc(&red, 8, 8, 3, SF_PIXEL_U8, &err);
    for (int i = 0; made && i < 8 * 8; i++)
        memcpy((unsigned char *)red.pixels + 3 * i, (const unsigned char[3]){200, 40, 40}, 3);
    CHECK_MSG(made && sf_image_write(map, &red, NULL, &err), "%s", err.message);
    sf_image_free(&red);
    write_script(tmp, "mapped-session.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"replace_preset\": \"changed.json\"},\n"
             "  {\"wait\": 2, \"screenshot\": \"%s/mapped-reloaded.png\"},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp);
    int status = run("preview %s/mapped.json " TEXTURES " " VIEW " --gl osmesa --albedo-map "
                     "%s/red.png --script %s/mapped-session.json", tmp);
    CHECK_MSG(status == 0 && strstr(output, "ms from the save to the frame"),
              "preview exited %d:\n%s", status, output);
    status = run("render --preset %s/changed.json " TEXTURES " " VIEW " --gl osmesa "
                 "--albedo-map %s/red.png --out %s/mapped-render.png", tmp);
    CHECK_MSG(status == 0, "%s", output);
    char shot[4096], render[4096];
    snprintf(shot, sizeof shot, "%s/mapped-reloaded.png", tmp);
    snprintf(render, sizeof render, "%s/mapped-render.png", tmp);
    double fraction = fraction_differing(shot, render);
    printf("reloaded with --albedo-map against render: %.4f%% of samples differ by more "
           "than 1\n", fraction * 100);
    CHECK_MSG(fraction <= 0.001, "the reload lost --albedo-map: %.4f%% differ",
              fraction * 100);
}

/* Opening another preset (the script's open_preset, as a dropped file or
 * the panel's Open field does), in a preview started on none: a broken
 * file is reported with its place and changes nothing; a good one gives
 * the image render gives for it, and is then the file edits are saved
 * into and the file watched. Uses broken.json and changed.json from
 * test_hot_reload. */
static void test_open_preset(const char *tmp)
{
    char opened[4096];
    snprintf(opened, sizeof opened, "%s/opened.json", tmp);
    copy_file("presets/human.json", opened);
    write_script(tmp, "open.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/open-none.png\"},\n"
             "  {\"open_preset\": \"broken.json\"},\n"
             "  {\"wait\": 1, \"screenshot\": \"%s/open-broken.png\"},\n"
             "  {\"open_preset\": \"opened.json\"},\n"
             "  {\"wait\": 1, \"screenshot\": \"%s/open-human.png\"},\n"
             "  {\"preset_parameter\": \"skin_tone\", \"value\": 0.9},\n"
             "  {\"save_preset\": \"\"},\n"
             "  {\"replace_preset\": \"changed.json\"},\n"
             "  {\"wait\": 2, \"screenshot\": \"%s/open-replaced.png\"},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp, tmp, tmp);
    int status = run("preview " TEXTURES " " VIEW " --gl osmesa --script %s/open.json", tmp);
    CHECK_MSG(status == 0, "preview exited %d:\n%s", status, output);
    CHECK_MSG(strstr(output, "broken.json:") && strstr(output, "resolution: expected an integer") &&
                  strstr(output, "opened ") && strstr(output, "opened.json"),
              "expected the broken file's place and the opened one:\n%s", output);
    CHECK_MSG(strstr(output, "reloaded ") && strstr(strstr(output, "reloaded "), "opened.json"),
              "no reload of the opened file:\n%s", output);
    /* The file as it was opened (the session saved an edit into it since). */
    status = run("render --preset presets/human.json " TEXTURES " " VIEW
                 " --gl osmesa --out %s/open-render.png", tmp);
    CHECK_MSG(status == 0, "%s", output);
    char none[4096], broken[4096], human[4096], render[4096];
    snprintf(none, sizeof none, "%s/open-none.png", tmp);
    snprintf(broken, sizeof broken, "%s/open-broken.png", tmp);
    snprintf(human, sizeof human, "%s/open-human.png", tmp);
    snprintf(render, sizeof render, "%s/open-render.png", tmp);
    CHECK_MSG(identical(none, broken), "a broken preset changed the image");
    double fraction = fraction_differing(human, render);
    printf("opened preset against render: %.4f%% of samples differ by more than 1\n",
           fraction * 100);
    CHECK(fraction <= 0.001);
    /* The opened file is the one watched: a save over it reloads. */
    char replaced[4096];
    snprintf(replaced, sizeof replaced, "%s/open-replaced.png", tmp);
    CHECK(fraction_differing(human, replaced) > 0.01);
    /* The edit went into the opened file. */
    sf_error err = {0};
    sf_preset *saved = sf_preset_load(opened, &err);
    CHECK_MSG(saved, "%s", err.message);
    for (int i = 0; saved && i < sf_preset_parameter_count(saved); i++) {
        sf_preset_parameter_info info = sf_preset_parameter_at(saved, i);
        if (strcmp(info.name, "skin_tone") == 0)
            CHECK_NEAR(info.value, 0.9, 1e-6);
    }
    sf_preset_free(saved);
}

/* Node and preset parameters edited by a script: regenerated, saved into
 * the file (only those values), and the set written. */
static void test_edit_save_export(const char *tmp)
{
    char preset[4096], path[4096];
    snprintf(preset, sizeof preset, "%s/human.json", tmp);
    copy_file("presets/human.json", preset);
    write_script(tmp, "edit.json",
             "{\"actions\": [\n"
             "  {\"frame\": 1, \"screenshot\": \"%s/light.png\"},\n"
             "  {\"preset_parameter\": \"skin_tone\", \"value\": 0.9},\n"
             "  {\"wait\": 1, \"screenshot\": \"%s/dark.png\"},\n"
             "  {\"save_preset\": \"\"},\n"
             "  {\"write_textures\": \"%s/set\"},\n"
             "  {\"quit\": true}\n"
             "]}\n",
             tmp, tmp, tmp);
    int status = run("preview %s/human.json " TEXTURES " " VIEW " --script %s/edit.json", tmp);
    CHECK_MSG(status == 0, "preview exited %d:\n%s", status, output);
    char light[4096], dark[4096];
    snprintf(light, sizeof light, "%s/light.png", tmp);
    snprintf(dark, sizeof dark, "%s/dark.png", tmp);
    CHECK(fraction_differing(light, dark) > 0.01);

    sf_error err = {0};
    sf_preset *saved = sf_preset_load(preset, &err);
    CHECK_MSG(saved, "%s", err.message);
    bool found = false;
    for (int i = 0; saved && i < sf_preset_parameter_count(saved); i++) {
        sf_preset_parameter_info info = sf_preset_parameter_at(saved, i);
        if (strcmp(info.name, "skin_tone") == 0) {
            found = true;
            CHECK_NEAR(info.value, 0.9, 1e-6);
        }
    }
    CHECK(found);
    sf_preset_free(saved);
    static const char *const files[] = {"albedo.png", "height.png", "textures.json"};
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/set/%s", tmp, files[i]);
        CHECK_MSG(sf_test_file_exists(path), "%s was not written", path);
    }
}

static void test_errors(const char *tmp)
{
    char path[4096];
    /* No display: one line, naming render. */
    char command[8192];
    snprintf(command, sizeof command, "env -u DISPLAY -u WAYLAND_DISPLAY %s preview "
             "presets/reptile.json 2>&1", SKINFORGE_EXE);
    FILE *pipe = popen(command, "r");
    size_t n = pipe ? fread(output, 1, sizeof output - 1, pipe) : 0;
    output[n] = '\0';
    int status = pipe ? pclose(pipe) : -1;
    CHECK_MSG(status != 0, "preview without a display exited 0");
    CHECK_MSG(strstr(output, "no display") && strstr(output, "skinforge render") &&
                  strchr(output, '\n') == output + n - 1,
              "expected one line about the display and render, got:\n%s", output);

    /* A script with an unknown control, located. */
    snprintf(path, sizeof path, "%s/bad.json", tmp);
    CHECK(sf_test_write_file(path, "{\"actions\": [\n"
                                   "  {\"set\": \"shininess\", \"value\": 1}\n]}\n"));
    status = run("preview presets/reptile.json " TEXTURES " " VIEW " --script %s/bad.json", tmp);
    CHECK(status != 0);
    CHECK_MSG(strstr(output, "bad.json:2:11: actions[0].set: unknown control \"shininess\""),
              "%s", output);
    /* Headless without a script would never end. */
    status = run("preview presets/reptile.json --gl osmesa", tmp);
    CHECK(status != 0);
    CHECK_MSG(strstr(output, "--script"), "%s", output);
}

int main(void)
{
    const char *display = getenv("DISPLAY");
    if (!display || !display[0])
        sf_test_skip("no display: run under xvfb-run (Debian's xvfb, scripts/install-deps.sh)");
    /* Paths in the scripts and presets are relative to the source tree. */
    CHECK_MSG(chdir(SKINFORGE_SOURCE_DIR) == 0, "cannot enter %s", SKINFORGE_SOURCE_DIR);
    const char *tmp = sf_test_tmpdir("preview");
    test_matches_render(tmp);
    test_hidpi(tmp);
    test_hot_reload(tmp);
    test_maps_survive_reload(tmp);
    test_open_preset(tmp);
    test_edit_save_export(tmp);
    test_errors(tmp);
    return sf_test_finish("test_preview");
}
