/* The command line: every command's --help, a successful render of each
 * output kind, and every error path: the message (one line, naming the file
 * and what was expected), the exit code, and that no output appeared and an
 * existing output was not touched. */
#include "test_util.h"

#include <stdlib.h>
#include <string.h>

static char output[16384];

/* Runs the CLI and checks the exit status and that the output contains
 * `expected`. */
static void expect(const char *arguments, int status, const char *expected)
{
    int got = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(got == status, "'%s' exited %d, expected %d; output:\n%s", arguments, got,
              status, output);
    CHECK_MSG(strstr(output, expected) != NULL,
              "'%s' printed:\n%s\nexpected it to contain: %s", arguments, output, expected);
}

static bool read_bytes(const char *path, char *bytes, size_t size, size_t *length)
{
    FILE *file = fopen(path, "rb");
    if (!file)
        return false;
    *length = fread(bytes, 1, size, file);
    fclose(file);
    return true;
}

int main(void)
{
    const char *dir = sf_test_tmpdir("cli");
    char arguments[9000], path[4096], out[4096];

    expect("--help", 0, "usage: skinforge COMMAND");
    expect("render --help", 0, "usage: skinforge render");
    expect("info --help", 0, "usage: skinforge info");
    expect("bench --help", 0, "usage: skinforge bench");
    expect("paint", 2, "skinforge: error: unknown command 'paint'");

    /* Successful renders: PNG (display-referred) and EXR (scene-linear),
     * into a folder that does not exist yet. */
    snprintf(out, sizeof out, "%s/new/folder/sphere.png", dir);
    snprintf(arguments, sizeof arguments, "render --model sphere --size 64x48 --out '%s'", out);
    expect(arguments, 0, "wrote");
    CHECK(sf_test_file_exists(out));
    snprintf(out, sizeof out, "%s/sphere.exr", dir);
    snprintf(arguments, sizeof arguments, "render --model sphere --size 64x48 --out '%s'", out);
    expect(arguments, 0, "scene-linear");
    CHECK(sf_test_file_exists(out));

    /* An existing output that a failed render must leave as it is. */
    snprintf(out, sizeof out, "%s/keep.png", dir);
    CHECK(sf_test_write_file(out, "previous contents"));

    struct {
        const char *flags;  /* %s: a path in the test folder, then the output */
        const char *message;
    } failures[] = {
        {"render --model '%s/missing.glb'", "missing.glb: cannot load mesh"},
        {"render --model '%s/no_uv.obj'", "no_uv.obj: mesh 'defaultobject' has no UV set 0"},
        {"render --env '%s/missing.hdr'", "missing.hdr: cannot read image"},
        {"render --env '%s/square.exr'", "square.exr: expected an equirectangular RGB map"},
        {"render --albedo-map '%s/missing.png' --size 8x8", "missing.png: cannot read image"},
        {"render --scene '%s/broken.json'", "broken.json:3:"},
        {"render --scene '%s/missing.json'", "missing.json: cannot open"},
        {"render --size 0x10 --model '%s'", "--size: expected WIDTHxHEIGHT"},
        {"render --fov 200 --model '%s'", "--fov: expected a number in (0, 180), got '200'"},
        {"render --light spot:0,0,1 --model '%s'", "--light: unknown type 'spot'"},
        {"render --light directional:0,0,0 --model '%s'", "--light direction: expected a non-zero vector, got '0,0,0'"},
        {"render --camera-position 1,2 --model '%s'", "expected three numbers 'x,y,z', got '1,2'"},
        {"render --gl vulkan --model '%s'", "unknown GL backend 'vulkan'"},
        {"render --display-view Nope --model '%s'",
         "--display-view 'Nope': display 'sRGB - Display' has the views: Standard, ACES 1.0 - SDR Video, Raw"},
        {"render --view lightmap-sharp --model '%s'", "--view 'lightmap-sharp': expected one of final,"},
        {"render --translucency 200 --model '%s'", "--translucency: expected a number in [0, 129], got '200'"},
        {"render --ssao-samples 1,2,3.5 --model '%s'", "--ssao-samples: expected whole numbers of samples"},
        {"render --lightmap-size 8 --model '%s'", "--lightmap-size: expected an integer in [16, 16384], got '8'"},
        {"render --display Nope --model '%s'",
         "--display 'Nope': the colour config (built-in) has the displays: sRGB - Display"},
        {"render --frobnicate --model '%s'", "render: unknown option '--frobnicate'"},
        {"render --subdivide --model '%s'", "--subdivide: expected an integer in [0, 4]"},
    };
    snprintf(path, sizeof path, "%s/no_uv.obj", dir);
    sf_test_write_file(path, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    snprintf(path, sizeof path, "%s/broken.json", dir);
    sf_test_write_file(path, "{\n  \"camera\": {\n    \"fov_degrees\": ,\n  }\n}\n");
    /* A square EXR is no equirectangular map: write one with the CLI. */
    snprintf(path, sizeof path, "%s/square.exr", dir);
    snprintf(arguments, sizeof arguments,
             "render --model sphere --size 16x16 --out '%s'", path);
    expect(arguments, 0, "wrote");

    for (size_t i = 0; i < sizeof failures / sizeof failures[0]; i++) {
        char flags[4096];
        snprintf(flags, sizeof flags, failures[i].flags, dir);
        snprintf(arguments, sizeof arguments, "%s --out '%s'", flags, out);
        int status = sf_test_run_cli(arguments, output, sizeof output);
        CHECK_MSG(status == 1, "'%s' exited %d:\n%s", arguments, status, output);
        CHECK_MSG(strncmp(output, "skinforge: error: ", 18) == 0 &&
                      strstr(output, failures[i].message) &&
                      strchr(output, '\n') == output + strlen(output) - 1,
                  "'%s' printed:\n%s\nexpected one line containing: %s", arguments,
                  output, failures[i].message);
        char bytes[64];
        size_t length = 0;
        CHECK_MSG(read_bytes(out, bytes, sizeof bytes, &length) && length == 17 &&
                      memcmp(bytes, "previous contents", 17) == 0,
                  "'%s' changed %s", arguments, out);
    }

    /* Output kinds other than PNG and EXR are refused before any work. */
    snprintf(arguments, sizeof arguments, "render --out '%s/x.jpg'", dir);
    expect(arguments, 1, "x.jpg: expected an output file ending in .png or .exr");
    snprintf(path, sizeof path, "%s/x.jpg", dir);
    CHECK(!sf_test_file_exists(path));

    /* No context possible: only the window backend, and no display. */
    snprintf(arguments, sizeof arguments, "render --gl glfw --size 8x8 --out '%s'", out);
    setenv("DISPLAY", "", 1);
    unsetenv("WAYLAND_DISPLAY");
    expect(arguments, 1, "no OpenGL 4.5 core context (tried glfw): glfw: no display");

    /* Nothing but the outputs asked for: no temporary files left behind. */
    CHECK(sf_test_count_temporaries(dir, false) == 0);

    /* docs/presets.md carries `skinforge nodes` after its marker: the
     * node reference cannot drift from the descriptors. */
    int status = sf_test_run_cli("nodes", output, sizeof output);
    CHECK(status == 0 && strstr(output, "### `worley`"));
    char docs[4096];
    snprintf(docs, sizeof docs, "%s/docs/presets.md", SKINFORGE_SOURCE_DIR);
    FILE *file = fopen(docs, "rb");
    static char text[65536];
    size_t length = file ? fread(text, 1, sizeof text - 1, file) : 0;
    if (file)
        fclose(file);
    text[length] = '\0';
    const char *marker = strstr(text, "<!-- skinforge nodes -->\n");
    CHECK_MSG(marker && strcmp(marker + strlen("<!-- skinforge nodes -->\n"), output) == 0,
              "docs/presets.md's node reference differs from `skinforge nodes`: run "
              "skinforge nodes and paste its output after the marker");

    expect("info --model sphere", 0, "triangles: ");
    snprintf(arguments, sizeof arguments, "info --model '%s/no_uv.obj'", dir);
    expect(arguments, 1, "has no UV set 0");
    return sf_test_finish("test_cli");
}
