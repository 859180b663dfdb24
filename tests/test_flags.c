/* The command line refuses what a scene file refuses, in the same words:
 * every flag whose scene key has a range, given an out-of-range value,
 * NaN and junk, fails with the range the scene reader names for that key;
 * then the checks only flags have (a camera the flags leave without a
 * frame, --light's parts, colours, combinations that mean nothing, the
 * figures command's own option). Nearly every case fails before any GL
 * work; the few that must succeed render 8x8. */
#include "sf_renderer.h"
#include "sf_scene.h"
#include "test_util.h"

#include <string.h>
#include <unistd.h>

static char dir[4096];
static char output[16384];

/* Runs `skinforge COMMAND --out X FLAGS` (arguments: "COMMAND FLAGS"); it
 * must exit 1 with one line that contains expected, and write nothing. X
 * comes first, so that it is no flag's value. */
static void expect_refused(const char *arguments, const char *expected)
{
    char command[8192], out[4200];
    snprintf(out, sizeof out, "%s/refused.png", dir);
    int name = (int)strcspn(arguments, " ");
    snprintf(command, sizeof command, "%.*s --out '%s'%s", name, arguments, out,
             arguments + name);
    int status = sf_test_run_cli(command, output, sizeof output);
    CHECK_MSG(status == 1 && strncmp(output, "skinforge: error: ", 18) == 0 &&
                  strstr(output, expected) && strchr(output, '\n') == output + strlen(output) - 1,
              "'%s' exited %d and printed:\n%s\nexpected one line containing: %s", command,
              status, output, expected);
    CHECK_MSG(!sf_test_file_exists(out), "'%s' wrote %s", command, out);
}

/* What the scene reader expects of a key: the words between "expected " and
 * ", got" of its message for a file that gives the key `bad`. */
static void scene_expects(const char *scene_template, const char *bad, char *what, size_t size)
{
    char text[512], path[4200];
    snprintf(text, sizeof text, scene_template, bad);
    snprintf(path, sizeof path, "%s/scene.json", dir);
    CHECK(sf_test_write_file(path, text));
    sf_scene scene;
    sf_render_settings settings = sf_render_settings_defaults();
    sf_error err = {0};
    sf_scene_defaults(&scene);
    CHECK_MSG(!sf_scene_load_file(path, &scene, &settings, &err), "accepted: %s", text);
    const char *start = strstr(err.message, "expected ");
    const char *end = start ? strstr(start, ", got") : NULL;
    CHECK_MSG(end, "no 'expected ..., got' in: %s", err.message);
    snprintf(what, size, "%.*s", end ? (int)(end - start - 9) : 0, start ? start + 9 : "");
}

typedef enum { NUMBER, INTEGER, VECTOR } flag_kind;

/* A flag, the scene file that gives its key the out-of-range value, and
 * that value as the flag takes it. */
static const struct {
    const char *flag;
    flag_kind kind;
    const char *scene; /* %s: the value */
    const char *bad;
} ranged[] = {
    {"--fov", NUMBER, "{\"camera\": {\"fov_degrees\": %s}}", "180"},
    {"--env-intensity", NUMBER, "{\"environment\": {\"intensity\": %s}}", "-1"},
    {"--env-rotation", NUMBER, "{\"environment\": {\"rotation_degrees\": %s}}", "1e300"},
    {"--unit-mm", NUMBER, "{\"model\": {\"unit_mm\": %s}}", "0"},
    {"--bumpiness", NUMBER, "{\"skin\": {\"bumpiness\": %s}}", "-1"},
    {"--reflectivity", NUMBER, "{\"skin\": {\"reflectivity\": %s}}", "-0.5"},
    {"--translucency", NUMBER,
     "{\"renderer\": {\"shading\": \"thesis\"}, \"skin\": {\"translucency\": %s}}", "1e30"},
    {"--skin-ambient", NUMBER, "{\"skin\": {\"ambient\": %s}}", "-1"},
    {"--skin-diffuse", NUMBER, "{\"skin\": {\"diffuse\": %s}}", "-1"},
    {"--skin-specular", NUMBER, "{\"skin\": {\"specular\": %s}}", "-1"},
    {"--specular-exponent", NUMBER, "{\"skin\": {\"specular_exponent\": %s}}", "0"},
    {"--roughness", NUMBER, "{\"skin\": {\"roughness\": %s}}", "1.5"},
    {"--ior", NUMBER, "{\"skin\": {\"ior\": %s}}", "0.9"},
    {"--exposure", NUMBER, "{\"renderer\": {\"exposure\": %s}}", "33"},
    {"--gtao-radius", NUMBER, "{\"renderer\": {\"gtao_radius_mm\": %s}}", "0"},
    {"--subdivide", INTEGER, "{\"model\": {\"subdivide\": %s}}", "5"},
    {"--lightmap-size", INTEGER, "{\"renderer\": {\"lightmap_size\": %s}}", "16385"},
    {"--scatter-radius", VECTOR, "{\"skin\": {\"scatter_radius_mm\": [%s]}}", "1,1,101"},
    {"--ssao-samples", VECTOR, "{\"ssao\": {\"samples\": [%s]}}", "12,16,257"},
    {"--ssao-radii", VECTOR, "{\"ssao\": {\"radii\": [%s]}}", "12,-60,170"},
    {"--ssao-weights", VECTOR, "{\"ssao\": {\"weights\": [%s]}}", "-1,2.2,3.8"},
};

static void test_ranged_flags(void)
{
    for (size_t i = 0; i < sizeof ranged / sizeof ranged[0]; i++) {
        char what[256];
        scene_expects(ranged[i].scene, ranged[i].bad, what, sizeof what);
        const bool vector = ranged[i].kind == VECTOR;
        /* Out of range, NaN, and junk after a good value (an extra
         * component for a vector). */
        const char *values[] = {ranged[i].bad, vector ? "nan,1,1" : "nan",
                                vector ? "1,1,1,1" : "1x"};
        for (size_t v = 0; v < sizeof values / sizeof values[0]; v++) {
            char arguments[512], expected[512];
            snprintf(arguments, sizeof arguments, "render %s '%s'", ranged[i].flag, values[v]);
            if (vector)
                snprintf(expected, sizeof expected,
                         "%s: expected three numbers 'x,y,z', each %s, got '%s'", ranged[i].flag,
                         what, values[v]);
            else
                snprintf(expected, sizeof expected, "%s: expected %s, got '%s'", ranged[i].flag,
                         what, values[v]);
            expect_refused(arguments, expected);
        }
    }
}

static const struct {
    const char *arguments;
    const char *message;
} refused[] = {
    /* Cameras without a frame, in the scene's words, whichever flags and
     * defaults make them. */
    {"render --camera-position 0,0,0", "render: camera: position and target are the same point"},
    {"render --camera-target 0,0.15,3.9", "render: camera: position and target are the same point"},
    {"render --camera-position 0,3,0", "render: camera: up is parallel to the view direction"},
    {"render --camera-up 0,0,0", "--camera-up: expected a non-zero vector, got '0,0,0'"},
    {"render --camera-up 0,1,0,0", "--camera-up: expected three numbers 'x,y,z', got '0,1,0,0'"},
    {"render --camera-position 1e300,0,0", "expected three numbers 'x,y,z', got '1e300,0,0'"},
    {"render --camera-target 0,nan,0", "expected three numbers 'x,y,z', got '0,nan,0'"},
    /* --light: its parts as the scene's light keys. */
    {"render --light directional:0,-1,0:1,1,1:2:junk",
     "--light: expected TYPE:X,Y,Z[:R,G,B[:INTENSITY]], got 'directional:0,-1,0:1,1,1:2:junk'"},
    {"render --light directional", "--light: expected TYPE:X,Y,Z[:R,G,B[:INTENSITY]]"},
    {"render --light directional:0,-1,0junk",
     "--light direction: expected three numbers 'x,y,z', got '0,-1,0junk'"},
    {"render --light directional:0,0,0", "--light direction: expected a non-zero vector"},
    {"render --light point:0,1,0,5", "--light position: expected three numbers 'x,y,z', got"},
    {"render --light directional:0,-1,0:",
     "--light colour: expected three numbers 'x,y,z', each a number >= 0, got ''"},
    {"render --light directional:0,-1,0:-1,1,1",
     "--light colour: expected three numbers 'x,y,z', each a number >= 0, got '-1,1,1'"},
    {"render --light point:0,2,0:1,1,1:-2", "--light intensity: expected a number >= 0, got '-2'"},
    {"render --light point:0,2,0:1,1,1:nan", "--light intensity: expected a number >= 0, got 'nan'"},
    {"render --light point:0,2,0:1,1,1:2x", "--light intensity: expected a number >= 0, got '2x'"},
    /* Negative colours. */
    {"render --albedo -0.1,0.5,0.5",
     "--albedo: expected three numbers 'x,y,z', each a number >= 0, got '-0.1,0.5,0.5'"},
    /* The translucency's bound is its mode's, whatever order the flags
     * come in. */
    {"render --translucency 17", "render: translucency: expected a number in [0, 16] in skin mode, got 17"},
    {"render --shading thesis --translucency 20 --shading skin",
     "render: translucency: expected a number in [0, 16] in skin mode, got 20"},
    {"render --translucency 130 --shading thesis", "--translucency: expected a number in [0, 129], got '130'"},
    /* Sizes. */
    {"render --size 0x10", "--size: expected WIDTHxHEIGHT, each 1 to 16384, got '0x10'"},
    {"render --size 16385x8", "--size: expected WIDTHxHEIGHT, each 1 to 16384, got '16385x8'"},
    {"render --size 8x8x8", "--size: expected WIDTHxHEIGHT, each 1 to 16384, got '8x8x8'"},
    {"render --texture-size 16385 --preset presets/human.json",
     "--texture-size: expected an integer in [16, 16384], got '16385'"},
    /* Combinations that would mean nothing. */
    {"render --albedo 0.5,0.5,0.5 --texture-size 64", "render: --texture-size: nothing is generated"},
    {"render --texture-size 64 --albedo-map nothing.png", "render: --texture-size: nothing is generated"},
    {"render --albedo 0.5,0.5,0.5 --preset-parameter skin_tone=0.5",
     "--preset-parameter skin_tone=0.5: give --preset FILE first"},
    {"render --env-intensity inf", "--env-intensity: expected a number >= 0, got 'inf'"},
    {"render --scatter-radius 1,1,1x",
     "--scatter-radius: expected three numbers 'x,y,z', each a number in [0, 100], got '1,1,1x'"},
    /* Each command names itself. */
    {"figures --bogus", "figures: unknown option '--bogus' (see skinforge figures --help)"},
    {"preview --bogus", "preview: unknown option '--bogus' (see skinforge preview --help)"},
    {"render --bogus", "render: unknown option '--bogus' (see skinforge render --help)"},
    {"figures --presets", "figures --presets: missing value"},
    /* figures --presets: every entry must name a preset that loads. */
    {"figures --presets ''", "figures: --presets '': entry 1 of 1 is empty"},
    {"figures --presets ',,'", "figures: --presets ',,': entry 1 of 3 is empty"},
    {"figures --presets presets/human.json,", "figures: --presets 'presets/human.json,': entry 2 of 2 is empty"},
    {"figures --presets presets/human.json,,presets/octopus.json", "entry 2 of 3 is empty"},
    {"figures --presets presets/human.json,missing.json",
     "figures: --presets entry 2 of 2: missing.json: cannot open"},
    {"figures --presets a,b,c,d,e,f,g,h,i", "figures: --presets: at most 8 presets, got 9"},
    {"figures --size 4097x8", "figures: --size: tiles of at most 4096x4096, got 4097x8"},
};

static void test_refused(void)
{
    for (size_t i = 0; i < sizeof refused / sizeof refused[0]; i++)
        expect_refused(refused[i].arguments, refused[i].message);
}

/* What the checks must let through: a thesis translucency past skin mode's
 * bound, a camera looking down, a light with every part. */
static void test_accepted(void)
{
    char arguments[4600], out[4200];
    snprintf(out, sizeof out, "%s/accepted.png", dir);
    snprintf(arguments, sizeof arguments,
             "render --model sphere --size 8x8 --lightmap-size 16 --albedo 0.5,0.5,0.5 "
             "--shading thesis --translucency 129 --camera-position 0,3,0 --camera-up 0,0,-1 "
             "--light directional:0,-1,0:1,0.9,0.8:2 --light point:0,2,0 --out '%s'", out);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0 && sf_test_file_exists(out), "'%s' exited %d:\n%s", arguments, status,
              output);
}

int main(void)
{
    snprintf(dir, sizeof dir, "%s", sf_test_tmpdir("flags"));
    /* The cases name the shipped presets as presets/NAME.json. */
    CHECK(chdir(SKINFORGE_SOURCE_DIR) == 0);
    test_ranged_flags();
    test_refused();
    test_accepted();
    return sf_test_finish("test_flags");
}
