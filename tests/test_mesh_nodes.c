/* The model's bakes in the generator and on disk (generator/nodes/mesh_*.c,
 * cli/command_bake.c, session/session_bakes.c, platform/mesh_maps_files.c):
 *  - a preset reading the bakes is deterministic (two fresh generators, one
 *    model: the same pixels);
 *  - another model re-runs exactly the nodes that read the bakes and those
 *    downstream (a node that does not stays cached) and changes their
 *    output (a sphere's curvature against a plane's); the same model again
 *    runs nothing;
 *  - the nodes' values: on the plane AO 1 and curvature 0.5 (flat), on the
 *    sphere of radius 100 mm curvature 0.5 + 0.5 x 50 mm / 100 mm;
 *  - without a model the constants, AO 1, thickness 1, curvature 0.5, and
 *    one note naming the preset and the nodes (none with a model, none for
 *    a preset without mesh nodes);
 *  - human and octopus without a model give exactly the maps they give
 *    with their mesh terms taken out (every blend whose b or mask reads a
 *    bake replaced by its a): the constants change nothing;
 *  - skinforge bake writes its five maps with their sample types and
 *    bake.json; a negative --ao-distance, a --size of 8 and a missing
 *    model are refused in one line naming the flag or file, with nothing
 *    left at the target; into an existing folder, its other files stay;
 *  - skinforge generate --model bakes it (the sidecar names the model),
 *    without --model prints the note and refuses bake flags; render bakes
 *    for a preset reading the bakes.
 * Bakes are small (32 to 64 texels, few rays): llvmpipe is slow. */
#include "sf_colour.h"
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "sf_mesh_bake.h"
#include "test_util.h"

#include <jansson.h>
#include <stdlib.h>
#include <string.h>

enum { SIZE = 64 };

static char tmp[4096];
static sf_colour_config *colour;
static char output[16384];

/* noise does not read the bakes; ao, thick and curv do, and shade and
 * blend are downstream of them. */
static const char mesh_graph[] =
    "{\n"
    "  \"name\": \"mesh nodes\",\n"
    "  \"nodes\": {\n"
    "    \"noise\": {\"type\": \"fbm\", \"params\": {\"scale\": 4}},\n"
    "    \"ao\": {\"type\": \"mesh_ao\"},\n"
    "    \"thick\": {\"type\": \"mesh_thickness\", \"params\": {\"range_mm\": 1000}},\n"
    "    \"curv\": {\"type\": \"mesh_curvature\", \"params\": {\"radius_mm\": 50}},\n"
    "    \"shade\": {\"type\": \"blend\", \"inputs\": {\"a\": \"noise\", \"b\": \"ao\"},\n"
    "              \"params\": {\"mode\": \"multiply\"}},\n"
    "    \"mixed\": {\"type\": \"blend\", \"inputs\": {\"a\": \"thick\", \"b\": \"curv\"},\n"
    "              \"params\": {\"opacity\": 0.5}}\n"
    "  },\n"
    "  \"outputs\": {\"albedo\": \"shade\", \"height\": \"noise\", \"specular\": \"mixed\"}\n"
    "}\n";
enum { MESH_GRAPH_NODES = 6, READ_BAKES_OR_DOWNSTREAM = 5 };

/* The three nodes as they are. */
static const char raw_graph[] =
    "{\n"
    "  \"name\": \"raw mesh nodes\",\n"
    "  \"nodes\": {\n"
    "    \"ao\": {\"type\": \"mesh_ao\"},\n"
    "    \"thick\": {\"type\": \"mesh_thickness\"},\n"
    "    \"curv\": {\"type\": \"mesh_curvature\", \"params\": {\"radius_mm\": 50}}\n"
    "  },\n"
    "  \"outputs\": {\"albedo\": \"ao\", \"height\": \"thick\", \"specular\": \"curv\"}\n"
    "}\n";

static sf_preset *load_text(const char *name, const char *text)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/%s", tmp, name);
    CHECK_MSG(sf_test_write_file(path, text), "cannot write %s", path);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    CHECK_MSG(preset, "%s", err.message);
    return preset;
}

static bool bake(sf_mesh_baker *baker, const char *model, sf_mesh_maps *maps)
{
    sf_error err = {0};
    sf_mesh mesh = {0};
    bool ok = sf_mesh_open(&(sf_mesh_load_desc){.path = model}, &mesh, &err) &&
              sf_mesh_bake(baker, &mesh, &(sf_mesh_bake_desc){.size = SIZE, .ao_rays = 16},
                           maps, NULL, &err);
    CHECK_MSG(ok, "%s: %s", model, err.message);
    sf_mesh_free(&mesh);
    return ok;
}

static bool run(sf_generator *generator, const sf_preset *preset, const sf_mesh_maps *maps,
                sf_texture_set *set, sf_generate_stats *stats)
{
    sf_error err = {0};
    sf_generate_desc desc = {.size = SIZE, .mesh_maps = maps};
    bool ok = sf_generator_run(generator, preset, &desc, set, stats, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

/* A channel's level 0, RGBA floats. */
static float *read_channel(const sf_texture_set *set, sf_channel channel)
{
    size_t bytes = (size_t)SIZE * SIZE * 4 * sizeof(float);
    float *pixels = calloc(1, bytes);
    if (pixels && set->textures[channel])
        glGetTextureImage(set->textures[channel], 0, GL_RGBA, GL_FLOAT, (GLsizei)bytes, pixels);
    return pixels;
}

static uint64_t channel_hash(const sf_texture_set *set, sf_channel channel)
{
    float *pixels = read_channel(set, channel);
    uint64_t hash = 0xcbf29ce484222325ull;
    const unsigned char *bytes = (const unsigned char *)pixels;
    for (size_t i = 0; pixels && i < (size_t)SIZE * SIZE * 4 * sizeof(float); i++)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    free(pixels);
    return hash;
}

/* The median of a channel's red, and how many texels differ from `equal`
 * (when not NULL). */
static int compare_floats(const void *a, const void *b)
{
    float x = *(const float *)a, y = *(const float *)b;
    return (x > y) - (x < y);
}

static float median_red(const sf_texture_set *set, sf_channel channel, const float *equal,
                        int *differing)
{
    float *pixels = read_channel(set, channel);
    static float red[SIZE * SIZE];
    if (differing)
        *differing = 0;
    for (int i = 0; pixels && i < SIZE * SIZE; i++) {
        red[i] = pixels[4 * i];
        if (differing && equal && pixels[4 * i] != *equal)
            ++*differing;
    }
    free(pixels);
    qsort(red, SIZE * SIZE, sizeof red[0], compare_floats);
    return red[SIZE * SIZE / 2];
}

/* --- The generator ---------------------------------------------------------- */

static void test_generator(sf_mesh_baker *baker)
{
    sf_mesh_maps sphere = {0}, plane = {0};
    sf_error err = {0};
    sf_preset *preset = load_text("mesh.json", mesh_graph);
    sf_preset *raw = load_text("raw.json", raw_graph);
    sf_generator *first = sf_generator_create(colour, &err);
    sf_generator *second = sf_generator_create(colour, &err);
    CHECK_MSG(first && second, "%s", err.message);
    if (!preset || !raw || !first || !second || !bake(baker, "sphere", &sphere) ||
        !bake(baker, "plane", &plane))
        goto done;
    CHECK(sf_preset_uses_mesh_maps(preset) && sphere.key != plane.key);

    /* Deterministic: two fresh generators, one model. */
    sf_texture_set a, b;
    sf_generate_stats stats;
    if (!run(first, preset, &sphere, &a, &stats) || !run(second, preset, &sphere, &b, &stats))
        goto done;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        CHECK_MSG(channel_hash(&a, c) == channel_hash(&b, c), "%s differs between runs",
                  sf_channel_name(c));
    CHECK_MSG(stats.note[0] == '\0', "a note with a model: %s", stats.note);
    uint64_t sphere_specular = channel_hash(&a, SF_CHANNEL_SPECULAR);
    uint64_t sphere_height = channel_hash(&a, SF_CHANNEL_HEIGHT);

    /* Another model: the nodes reading the bakes and those downstream run
     * again, noise stays cached; the curvature term changes. */
    if (!run(first, preset, &plane, &a, &stats))
        goto done;
    CHECK_MSG(stats.passes_run == READ_BAKES_OR_DOWNSTREAM && stats.nodes == MESH_GRAPH_NODES,
              "%d of %d nodes ran for another model", stats.passes_run, stats.nodes);
    CHECK(channel_hash(&a, SF_CHANNEL_SPECULAR) != sphere_specular);
    CHECK(channel_hash(&a, SF_CHANNEL_HEIGHT) == sphere_height);
    if (run(first, preset, &plane, &a, &stats))
        CHECK_MSG(stats.passes_run == 0, "%d nodes ran again for the same model",
                  stats.passes_run);
    /* No model: the same again for those nodes, and the note. */
    if (run(first, preset, NULL, &a, &stats))
        CHECK_MSG(stats.passes_run == READ_BAKES_OR_DOWNSTREAM, "%d nodes ran without a model",
                  stats.passes_run);

    /* The values: the plane is open and flat; the sphere (radius 100 mm)
     * reads 0.5 + 0.5 x 50 / 100 at radius_mm 50. */
    const float one = 1, half = 0.5f;
    int differing;
    if (run(first, raw, &plane, &a, &stats)) {
        CHECK_NEAR(median_red(&a, SF_CHANNEL_ALBEDO, NULL, NULL), 1, 1e-3);
        CHECK_NEAR(median_red(&a, SF_CHANNEL_SPECULAR, NULL, NULL), 0.5, 1e-3);
    }
    if (run(first, raw, &sphere, &a, &stats)) {
        CHECK_NEAR(median_red(&a, SF_CHANNEL_SPECULAR, NULL, NULL), 0.75, 0.02);
        CHECK_NEAR(median_red(&a, SF_CHANNEL_ALBEDO, NULL, NULL), 1, 0.02);
    }
    /* Without a model: exactly the constants, and one note naming them. */
    if (run(first, raw, NULL, &a, &stats)) {
        median_red(&a, SF_CHANNEL_ALBEDO, &one, &differing);
        CHECK_MSG(differing == 0, "mesh_ao without a model: %d texels not 1", differing);
        median_red(&a, SF_CHANNEL_HEIGHT, &one, &differing);
        CHECK_MSG(differing == 0, "mesh_thickness without a model: %d texels not 1", differing);
        median_red(&a, SF_CHANNEL_SPECULAR, &half, &differing);
        CHECK_MSG(differing == 0, "mesh_curvature without a model: %d texels not 0.5",
                  differing);
        CHECK_MSG(strstr(stats.note, "raw.json: no model to bake, so mesh_ao, mesh_thickness "
                                     "and mesh_curvature read as an open, thick, flat surface"),
                  "note: '%s'", stats.note);
    }
    sf_preset *plain = load_text("plain.json",
                                 "{\"name\": \"plain\", \"nodes\": {\"n\": {\"type\": \"fbm\"}}, "
                                 "\"outputs\": {\"albedo\": \"n\"}}");
    if (plain && run(first, plain, NULL, &a, &stats))
        CHECK_MSG(!sf_preset_uses_mesh_maps(plain) && stats.note[0] == '\0', "note: '%s'",
                  stats.note);
    sf_preset_free(plain);
done:
    sf_generator_destroy(first);
    sf_generator_destroy(second);
    sf_mesh_maps_release(&sphere);
    sf_mesh_maps_release(&plane);
    sf_preset_free(preset);
    sf_preset_free(raw);
}

/* --- The shipped presets without a model ----------------------------------- */

/* Whether node `id` reads a bake, itself or through its inputs. */
static bool reads_bakes(json_t *nodes, const char *id)
{
    json_t *node = json_object_get(nodes, id);
    const char *type = json_string_value(json_object_get(node, "type"));
    if (type && strncmp(type, "mesh_", 5) == 0)
        return true;
    const char *key;
    json_t *input;
    json_object_foreach(json_object_get(node, "inputs"), key, input)
        if (json_is_string(input) && reads_bakes(nodes, json_string_value(input)))
            return true;
    return false;
}

/* The preset with its mesh terms taken out: each output that is a blend
 * whose b or mask reads a bake becomes that blend's a, until none is. */
static char *without_mesh_terms(const char *path)
{
    json_t *root = json_load_file(path, 0, NULL);
    CHECK_MSG(root, "cannot read %s", path);
    if (!root)
        return NULL;
    json_t *nodes = json_object_get(root, "nodes");
    const char *channel;
    json_t *output;
    int taken = 0;
    json_object_foreach(json_object_get(root, "outputs"), channel, output) {
        const char *id = json_string_value(output);
        for (;;) {
            json_t *node = json_object_get(nodes, id);
            json_t *inputs = json_object_get(node, "inputs");
            const char *b = json_string_value(json_object_get(inputs, "b"));
            const char *mask = json_string_value(json_object_get(inputs, "mask"));
            if (strcmp(json_string_value(json_object_get(node, "type")), "blend") != 0 ||
                !((b && reads_bakes(nodes, b)) || (mask && reads_bakes(nodes, mask))))
                break;
            id = json_string_value(json_object_get(inputs, "a"));
            taken++;
        }
        json_string_set(output, id);
    }
    CHECK_MSG(taken > 0, "%s has no mesh terms", path);
    char *text = json_dumps(root, 0);
    json_decref(root);
    return text;
}

static void test_neutral_without_model(const char *name)
{
    char path[4200], plain_name[64];
    snprintf(path, sizeof path, "%s/presets/%s.json", SKINFORGE_SOURCE_DIR, name);
    snprintf(plain_name, sizeof plain_name, "%s-plain.json", name);
    char *plain_text = without_mesh_terms(path);
    sf_error err = {0};
    sf_preset *shipped = sf_preset_load(path, &err);
    CHECK_MSG(shipped, "%s", err.message);
    sf_preset *plain = plain_text ? load_text(plain_name, plain_text) : NULL;
    sf_generator *generator = sf_generator_create(colour, &err);
    sf_texture_set a, b;
    sf_generate_stats stats;
    if (shipped && plain && generator && sf_preset_uses_mesh_maps(shipped) &&
        !sf_preset_uses_mesh_maps(plain) && run(generator, shipped, NULL, &a, &stats)) {
        uint64_t hashes[SF_CHANNEL_COUNT];
        for (int c = 0; c < SF_CHANNEL_COUNT; c++)
            hashes[c] = channel_hash(&a, c);
        if (run(generator, plain, NULL, &b, &stats))
            for (int c = 0; c < SF_CHANNEL_COUNT; c++)
                CHECK_MSG(channel_hash(&b, c) == hashes[c],
                          "%s: %s without a model differs from the preset without its mesh "
                          "terms", name, sf_channel_name(c));
    } else {
        CHECK_MSG(false, "%s: not evaluated", name);
    }
    printf("%s: without a model, every map equals the preset's without its mesh terms\n", name);
    sf_generator_destroy(generator);
    sf_preset_free(shipped);
    sf_preset_free(plain);
    free(plain_text);
}

/* --- skinforge bake, generate, render ------------------------------------- */

static void check_image(const char *folder, const char *name, int channels, sf_pixel_type type)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/%s", folder, name);
    sf_image image = {0};
    sf_error err = {0};
    bool read = sf_image_read(path, &image, &err);
    CHECK_MSG(read, "%s", err.message);
    CHECK_MSG(!read || (image.width == 32 && image.channels == channels && image.type == type),
              "%s: %dx%d, %d channels, type %d", name, image.width, image.height,
              image.channels, (int)image.type);
    sf_image_free(&image);
}

/* Runs the CLI: its exit status; what it printed in output. */
static int cli(const char *format, const char *folder)
{
    char arguments[8192];
    snprintf(arguments, sizeof arguments, format, folder);
    return sf_test_run_cli(arguments, output, sizeof output);
}

/* Exit 1 with one line "skinforge: error: MESSAGE...", and no target. */
static void check_refused(const char *format, const char *folder, const char *message)
{
    int status = cli(format, folder);
    char expected[512];
    snprintf(expected, sizeof expected, "skinforge: error: %s", message);
    CHECK_MSG(status == 1 && strncmp(output, expected, strlen(expected)) == 0 &&
                  strchr(output, '\n') == output + strlen(output) - 1,
              "exited %d, printed:\n%s\nexpected one line starting '%s'", status, output,
              expected);
    CHECK_MSG(!sf_test_file_exists(folder), "%s was left behind", folder);
}

static void test_bake_command(void)
{
    char folder[4200], existing[4200], keep[4300], path[4400];
    snprintf(folder, sizeof folder, "%s/bake", tmp);
    int status = cli("bake --model sphere --size 32 --ao-rays 4 --out '%s'", folder);
    const char *line = "baked sphere at 32x32: 3968 triangles, 4 rays per texel within 100 mm";
    CHECK_MSG(status == 0 && strncmp(output, line, strlen(line)) == 0, "exited %d:\n%s",
              status, output);
    check_image(folder, "ao.png", 1, SF_PIXEL_U16);
    check_image(folder, "bent_normal.png", 3, SF_PIXEL_U16);
    check_image(folder, "thickness.exr", 1, SF_PIXEL_FLOAT);
    check_image(folder, "curvature.exr", 1, SF_PIXEL_FLOAT);
    check_image(folder, "curvature.png", 1, SF_PIXEL_U16);
    snprintf(path, sizeof path, "%s/bake.json", folder);
    json_t *sidecar = json_load_file(path, 0, NULL);
    CHECK_MSG(sidecar, "cannot read %s", path);
    CHECK(!strcmp(json_string_value(json_object_get(sidecar, "model")), "sphere"));
    CHECK(json_integer_value(json_object_get(sidecar, "size")) == 32);
    CHECK(json_integer_value(json_object_get(sidecar, "ao_rays")) == 4);
    CHECK(json_integer_value(json_object_get(sidecar, "triangles")) == 3968);
    CHECK_NEAR(json_real_value(json_object_get(sidecar, "ao_error_max")), 0.25, 1e-9);
    CHECK_NEAR(json_real_value(json_object_get(sidecar, "ao_distance_mm")), 100, 1e-6);
    CHECK(json_object_size(json_object_get(sidecar, "files")) == 5);
    CHECK(json_is_string(json_object_get(sidecar, "mesh_hash")));
    json_decref(sidecar);
    CHECK(sf_test_count_temporaries(folder, false) == 0 &&
          sf_test_count_temporaries(tmp, false) == 0);

    /* Refused before anything is written. */
    snprintf(folder, sizeof folder, "%s/refused", tmp);
    check_refused("bake --model sphere --ao-distance -1 --out '%s'", folder,
                  "--ao-distance: expected a number in (0, 10000], got '-1'");
    check_refused("bake --model sphere --size 8 --out '%s'", folder,
                  "--size: expected an integer in [16, 8192], got '8'");
    check_refused("bake --model sphere --ao-rays 0 --out '%s'", folder,
                  "--ao-rays: expected an integer in [1, 4096], got '0'");
    char missing[8192];
    snprintf(missing, sizeof missing, "bake --model '%s/missing.glb' --out '%%s'", tmp);
    check_refused(missing, folder, "");
    CHECK_MSG(strstr(output, "missing.glb: cannot load mesh"), "printed: %s", output);
    check_refused("bake --model sphere --bogus --out '%s'", folder,
                  "bake: unknown option '--bogus'");
    status = cli("bake --model sphere%s", "");
    CHECK_MSG(status == 1 && strstr(output, "bake: --out DIR is required"), "%s", output);

    /* An existing folder keeps its other files. */
    snprintf(existing, sizeof existing, "%s/existing", tmp);
    snprintf(keep, sizeof keep, "%s/notes.txt", existing);
    char command[8700];
    snprintf(command, sizeof command, "mkdir -p '%s' && echo kept > '%s'", existing, keep);
    CHECK(system(command) == 0);
    status = cli("bake --model plane --size 32 --ao-rays 4 --out '%s'", existing);
    CHECK_MSG(status == 0, "exited %d:\n%s", status, output);
    CHECK(sf_test_file_exists(keep));
    check_image(existing, "ao.png", 1, SF_PIXEL_U16);
    CHECK(sf_test_count_temporaries(existing, false) == 0);
}

static void test_generate_and_render(void)
{
    char folder[4200], arguments[8192], path[4400];
    snprintf(folder, sizeof folder, "%s/generated", tmp);
    snprintf(arguments, sizeof arguments,
             "generate '%s/presets/human.json' --size 64 --model sphere --ao-rays 4 --out '%s'",
             SKINFORGE_SOURCE_DIR, folder);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0 && strstr(output, "sphere baked in") && !strstr(output, "note:"),
              "exited %d:\n%s", status, output);
    snprintf(path, sizeof path, "%s/textures.json", folder);
    json_t *sidecar = json_load_file(path, 0, NULL);
    CHECK_MSG(sidecar && !strcmp(json_string_value(json_object_get(sidecar, "model")), "sphere"),
              "%s names no model", path);
    json_decref(sidecar);

    snprintf(arguments, sizeof arguments,
             "generate '%s/presets/human.json' --size 64 --out '%s'", SKINFORGE_SOURCE_DIR,
             folder);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0 && strstr(output, "human.json: no model to bake, so ") &&
                  strstr(output, "give --model M to bake one\ngenerated human"),
              "exited %d:\n%s", status, output);

    snprintf(arguments, sizeof arguments,
             "generate '%s/presets/human.json' --size 64 --ao-rays 4 --out '%s'",
             SKINFORGE_SOURCE_DIR, folder);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 1 && strstr(output, "generate: the model and bake flags") &&
                  strstr(output, "need --model M"),
              "exited %d:\n%s", status, output);

    snprintf(path, sizeof path, "%s/render.png", tmp);
    snprintf(arguments, sizeof arguments,
             "render --model sphere --preset '%s/presets/octopus.json' --texture-size 64 "
             "--ao-rays 4 --size 32x24 --lightmap-size 64 --out '%s'",
             SKINFORGE_SOURCE_DIR, path);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0 && sf_test_file_exists(path), "exited %d:\n%s", status, output);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("test_mesh_nodes"));
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(&(sf_gl_context_desc){0}, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    colour = sf_colour_config_load(&err);
    sf_mesh_baker *baker = colour ? sf_mesh_baker_create(&err) : NULL;
    CHECK_MSG(baker, "%s", err.message);
    if (baker) {
        test_generator(baker);
        test_neutral_without_model("human");
        test_neutral_without_model("octopus");
    }
    sf_mesh_baker_destroy(baker);
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    test_bake_command();
    test_generate_and_render();
    return sf_test_finish("test_mesh_nodes");
}
