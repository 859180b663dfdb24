/* Editing a preset and saving it back (generator/preset.c's accessors,
 * generator/preset_save.c, sf_json_find_span), no GL:
 *  - human.json with a node number, a colour, the skin_tone parameter, a
 *    skin value the file has and one it lacks, and a parameter left at its
 *    default edited: the saved file loads with every value as edited, and
 *    only the lines of those values differ (the text exactly as expected);
 *    the nodes skin_tone drives keep their text;
 *  - inserting into multi-line objects follows their indentation, and
 *    "params" and "skin" are created where missing;
 *  - saving an unedited preset leaves the file byte-identical;
 *  - saved as a new file in another folder, blended.json's image paths are
 *    written relative to it (sf_file_relative on a known layout too);
 *  - failures (a read-only folder, nodes renamed on disk, an edit the
 *    loader refuses) name the file and leave it, and its folder, as they
 *    were;
 *  - sf_json_find_span's offsets and depth;
 *  - sf_preset_set_node_parameter's checks and messages. */
#include "sf_file.h"
#include "sf_generator.h"
#include "sf_json.h"
#include "test_util.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char tmp[4096]; /* this test's directory */

static void check_string(const char *got, const char *expected)
{
    CHECK_MSG(got && strcmp(got, expected) == 0, "\n  got      '%s'\n  expected '%s'",
              got ? got : "(null)", expected);
}

static char *read_text(const char *path)
{
    char *text = NULL;
    sf_error err = {0};
    CHECK_MSG(sf_file_read(path, &text, NULL, &err), "%s", err.message);
    return text;
}

/* presets/NAME from the source tree copied into tmp/COPY; the copy's path
 * into out. */
static bool copy_preset(const char *name, const char *copy, char *out, size_t size)
{
    char source[4096];
    snprintf(source, sizeof source, "%s/presets/%s", SKINFORGE_SOURCE_DIR, name);
    snprintf(out, size, "%s/%s", tmp, copy);
    char *text = read_text(source);
    bool ok = text && sf_test_write_file(out, text);
    CHECK_MSG(ok, "cannot copy %s to %s", source, out);
    free(text);
    return ok;
}

static sf_preset *load(const char *path)
{
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    CHECK_MSG(preset, "%s", err.message);
    return preset;
}

static bool save(const sf_preset *preset, const char *path)
{
    sf_error err = {0};
    bool ok = sf_preset_save(preset, path, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

/* The values of NODE.PARAM (NULL when either is missing). */
static float *values_of(sf_preset *preset, const char *id, const char *param)
{
    for (int n = 0; n < sf_preset_node_count(preset); n++) {
        const sf_node_type *type = sf_preset_node_type(preset, n);
        for (int p = 0; strcmp(sf_preset_node_id(preset, n), id) == 0 &&
                        p < SF_NODE_MAX_PARAMS && type->params[p].name; p++)
            if (strcmp(type->params[p].name, param) == 0)
                return sf_preset_node_values(preset, n, p);
    }
    CHECK_MSG(false, "no %s.%s", id, param);
    return NULL;
}

static bool set_node(sf_preset *preset, const char *name, const float *values, int count)
{
    sf_error err = {0};
    bool ok = sf_preset_set_node_parameter(preset, name, values, count, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

/* text with `from` (which must occur once) replaced by `to`; malloc'd. */
static char *replace_once(const char *text, const char *from, const char *to)
{
    const char *at = strstr(text, from);
    CHECK_MSG(at && !strstr(at + 1, from), "'%s' is not in the text once", from);
    if (!at)
        return strdup(text);
    size_t size = strlen(text) - strlen(from) + strlen(to) + 1;
    char *out = malloc(size);
    snprintf(out, size, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
    return out;
}

static void replace_in(char **text, const char *from, const char *to)
{
    char *replaced = replace_once(*text, from, to);
    free(*text);
    *text = replaced;
}

/* The text's lines, split in place (text is modified); their count. */
static int split_lines(char *text, char **lines, int capacity)
{
    int count = 0;
    for (char *line = strtok(text, "\n"); line && count < capacity; line = strtok(NULL, "\n"))
        lines[count++] = line;
    return count;
}

/* --- Saving human with edits ---------------------------------------------- */

static void test_save_edits(void)
{
    char path[4200];
    if (!copy_preset("human.json", "human.json", path, sizeof path))
        return;
    char *original = read_text(path);
    sf_preset *preset = load(path);
    if (!original || !preset)
        return;
    check_string(sf_preset_path(preset), path);
    sf_error err = {0};

    /* A node number, through the script's setter. */
    const float jitter = 0.75f;
    set_node(preset, "pores.jitter", &jitter, 1);
    /* A colour, in place as a panel edits it. */
    float *colour = values_of(preset, "skin_tone", "colour_1");
    colour[0] = 0.9f, colour[1] = 0.61f, colour[2] = 0.5f;
    /* The named parameter; it drives tone.out_low and out_high. */
    CHECK_MSG(sf_preset_set_parameter(preset, "skin_tone", 0.6f, &err), "%s", err.message);
    CHECK(values_of(preset, "tone", "out_low")[0] == 0.6f);
    /* A skin value the file gives, and one it does not. */
    sf_preset_set_skin(preset, SF_SKIN_REFLECTIVITY, &(float){0.08f});
    sf_preset_set_skin(preset, SF_SKIN_AMBIENT, &(float){0.3f});
    /* A parameter the file leaves at its default. */
    const float gamma = 1.5f;
    set_node(preset, "blotches.gamma", &gamma, 1);
    CHECK(save(preset, NULL));

    /* (a) Every value reads back exactly: the edited ones and all others. */
    sf_preset *saved = load(path);
    if (saved) {
        CHECK(values_of(saved, "pores", "jitter")[0] == 0.75f);
        const float *saved_colour = values_of(saved, "skin_tone", "colour_1");
        CHECK(saved_colour[0] == 0.9f && saved_colour[1] == 0.61f && saved_colour[2] == 0.5f);
        CHECK(values_of(saved, "blotches", "gamma")[0] == 1.5f);
        CHECK(values_of(saved, "tone", "out_high")[0] == 0.6f);
        CHECK(sf_preset_parameter_count(saved) == 1);
        sf_preset_parameter_info tone = sf_preset_parameter_at(saved, 0);
        check_string(tone.name, "skin_tone");
        CHECK(tone.value == 0.6f && tone.min == 0 && tone.max == 1);
        sf_texture_set set = {0};
        sf_preset_skin(saved, &set);
        CHECK(set.skin[SF_SKIN_REFLECTIVITY][0] == 0.08f && set.skin[SF_SKIN_AMBIENT][0] == 0.3f);
        const float *radius = set.skin[SF_SKIN_SCATTER_RADIUS];
        CHECK(radius[0] == 1 && radius[1] == 1 && radius[2] == 1);
        CHECK(set.skin[SF_SKIN_ROUGHNESS][0] == 0.5f && set.skin[SF_SKIN_IOR][0] == 1.4f);
        CHECK(set.skin_set == ((1u << SF_SKIN_BUMPINESS) | (1u << SF_SKIN_REFLECTIVITY) |
                               (1u << SF_SKIN_AMBIENT) | (1u << SF_SKIN_SPECULAR) |
                               (1u << SF_SKIN_SPECULAR_EXPONENT) |
                               (1u << SF_SKIN_SCATTER_RADIUS) | (1u << SF_SKIN_ROUGHNESS) |
                               (1u << SF_SKIN_IOR)));
        CHECK(sf_preset_node_count(saved) == sf_preset_node_count(preset));
        for (int n = 0; n < sf_preset_node_count(saved); n++)
            for (int p = 0; p < SF_NODE_MAX_PARAMS &&
                            sf_preset_node_type(saved, n)->params[p].name; p++)
                CHECK_MSG(memcmp(sf_preset_node_values(saved, n, p),
                                 sf_preset_node_values(preset, n, p), 4 * sizeof(float)) == 0,
                          "%s parameter %d", sf_preset_node_id(saved, n), p);
    }

    /* (b) Only the lines of the edited values changed, exactly so; the
     * nodes skin_tone drives keep their text (0.35), only its "value"
     * changed. */
    char *now = read_text(path);
    char *expected = strdup(original);
    replace_in(&expected, "\"reflectivity\": 0.05", "\"reflectivity\": 0.08");
    replace_in(&expected, "\"ior\": 1.4}", "\"ior\": 1.4, \"ambient\": 0.3}");
    replace_in(&expected, "{\"value\": 0.35,", "{\"value\": 0.6,");
    replace_in(&expected, "\"colour_1\": [0.86, 0.64, 0.52]", "\"colour_1\": [0.9, 0.61, 0.5]");
    replace_in(&expected, "\"jitter\": 1.0,", "\"jitter\": 0.75,");
    replace_in(&expected, "\"out_low\": 0.9, \"out_high\": 1.0}}",
               "\"out_low\": 0.9, \"out_high\": 1.0, \"gamma\": 1.5}}");
    check_string(now, expected);
    CHECK(now && strstr(now, "\"params\": {\"out_low\": 0.35, \"out_high\": 0.35}"));

    char *before[256], *after[256];
    int before_count = split_lines(original, before, 256);
    int after_count = now ? split_lines(now, after, 256) : 0;
    CHECK(before_count == after_count);
    const char *edited[] = {"\"skin\":", "\"skin_tone\": {\"value\"", "\"colour_1\"",
                            "\"pores\":", "\"blotches\":"};
    int changed = 0;
    for (int i = 0; i < before_count && i < after_count; i++) {
        if (strcmp(before[i], after[i]) == 0)
            continue;
        changed++;
        bool expected_change = false;
        for (int e = 0; e < 5; e++)
            expected_change |= strstr(before[i], edited[e]) != NULL;
        CHECK_MSG(expected_change, "line %d changed:\n  %s\n  %s", i + 1, before[i], after[i]);
    }
    CHECK_MSG(changed == 5, "%d lines changed, expected 5", changed);

    /* Saving the same edits again finds nothing to change. */
    char *first = read_text(path);
    CHECK(save(preset, path));
    char *second = read_text(path);
    CHECK(first && second && strcmp(first, second) == 0);
    CHECK(sf_test_count_temporaries(tmp, false) == 0);

    free(first);
    free(second);
    free(now);
    free(expected);
    free(original);
    sf_preset_free(saved);
    sf_preset_free(preset);
}

/* (c) Unedited, and edited back to what the file has: the file stays
 * byte-identical. */
static void test_save_unedited(void)
{
    char path[4200];
    if (!copy_preset("human.json", "unedited.json", path, sizeof path))
        return;
    char *original = read_text(path);
    sf_preset *preset = load(path);
    if (!original || !preset)
        return;
    CHECK(save(preset, NULL));
    char *now = read_text(path);
    CHECK(now && strcmp(now, original) == 0);
    free(now);

    const float cells = 100, back = 220;
    set_node(preset, "pores.cells", &cells, 1);
    set_node(preset, "pores.cells", &back, 1);
    CHECK(save(preset, NULL));
    now = read_text(path);
    CHECK(now && strcmp(now, original) == 0);
    free(now);
    free(original);
    sf_preset_free(preset);
}

/* --- Saving into another folder ----------------------------------------------- */

/* The file named by nodes.NODE.params.file of the preset text saved as
 * `path`, resolved beside it, is the source tree's presets/images/IMAGE,
 * and is written relative. */
static void check_image_path(const char *path, const char *text, const char *node,
                             const char *image)
{
    json_error_t error;
    json_t *root = json_loads(text, 0, &error);
    const char *written = json_string_value(json_object_get(
        json_object_get(json_object_get(json_object_get(root, "nodes"), node), "params"),
        "file"));
    char folder[4096], resolved[8300], expected[4200];
    sf_file_dirname(path, folder, sizeof folder);
    snprintf(expected, sizeof expected, "%s/presets/images/%s", SKINFORGE_SOURCE_DIR, image);
    CHECK_MSG(written && written[0] != '/', "%s: %s's file is '%s', expected a relative path",
              path, node, written ? written : "(none)");
    if (written) {
        sf_file_join(folder, written, resolved, sizeof resolved);
        CHECK_MSG(sf_file_same(resolved, expected), "%s: %s's file '%s' is not %s", path, node,
                  written, expected);
    }
    json_decref(root);
}

/* blended.json names its images relative to itself: saved as a new file in
 * another folder, those paths are written from there (and only they and the
 * edited value change); saved again beside that copy, nothing changes. */
static void test_save_into_other_folder(void)
{
    char source[4096], folder[4200], path[4300], again[4300];
    snprintf(source, sizeof source, "%s/presets/blended.json", SKINFORGE_SOURCE_DIR);
    snprintf(folder, sizeof folder, "%s/elsewhere", tmp);
    snprintf(path, sizeof path, "%s/blended.json", folder);
    snprintf(again, sizeof again, "%s/again.json", folder);
    CHECK(mkdir(folder, 0755) == 0);
    sf_preset *preset = load(source);
    if (!preset)
        return;
    const float scale = 5;
    set_node(preset, "scales.scale", &scale, 1);
    if (!save(preset, path)) {
        sf_preset_free(preset);
        return;
    }
    char *original = read_text(source), *saved = read_text(path);
    check_image_path(path, saved, "scales", "scales.png");
    check_image_path(path, saved, "freckle_mask", "freckles.png");
    char *lines_before[256], *lines_after[256];
    char *before = strdup(original), *after = strdup(saved);
    int count = split_lines(before, lines_before, 256);
    CHECK(split_lines(after, lines_after, 256) == count);
    for (int i = 0; i < count; i++) {
        bool changes = strstr(lines_before[i], "\"file\"") != NULL;
        CHECK_MSG((strcmp(lines_before[i], lines_after[i]) != 0) == changes,
                  "line %d: '%s' became '%s'", i + 1, lines_before[i], lines_after[i]);
    }
    CHECK(strstr(saved, "\"scale\": 5}") != NULL);

    sf_preset *copy = load(path);
    if (copy && save(copy, again)) {
        char *text = read_text(again);
        CHECK_MSG(text && strcmp(text, saved) == 0, "saving beside the copy changed its text");
        free(text);
    }
    CHECK(sf_test_count_temporaries(folder, false) == 0);
    sf_preset_free(copy);
    free(before);
    free(after);
    free(original);
    free(saved);
    sf_preset_free(preset);
}

/* sf_file_relative on a known layout: rel/a/b, rel/c/x.txt, rel/link -> a/b. */
static void test_relative_paths(void)
{
    char root[4200], b[4300], c[4300], file[4400], link[4300], out[4096];
    snprintf(root, sizeof root, "%s/rel", tmp);
    snprintf(b, sizeof b, "%s/a", root);
    CHECK(mkdir(root, 0755) == 0 && mkdir(b, 0755) == 0);
    snprintf(b, sizeof b, "%s/a/b", root);
    snprintf(c, sizeof c, "%s/c", root);
    snprintf(file, sizeof file, "%s/x.txt", c);
    snprintf(link, sizeof link, "%s/link", root);
    CHECK(mkdir(b, 0755) == 0 && mkdir(c, 0755) == 0 && sf_test_write_file(file, "x"));
    CHECK(symlink("a/b", link) == 0);
    CHECK(sf_file_relative(file, b, out, sizeof out));
    check_string(out, "../../c/x.txt");
    CHECK(sf_file_relative(file, link, out, sizeof out));
    check_string(out, "../../c/x.txt");
    CHECK(sf_file_relative(file, root, out, sizeof out));
    check_string(out, "c/x.txt");
    CHECK(sf_file_relative(file, c, out, sizeof out));
    check_string(out, "x.txt");
    /* Only the root shared: the absolute path. */
    char *absolute = realpath(file, NULL);
    CHECK(sf_file_relative(file, "/", out, sizeof out));
    check_string(out, absolute ? absolute : "");
    free(absolute);
    char missing[4400];
    snprintf(missing, sizeof missing, "%s/missing", root);
    CHECK(!sf_file_relative(file, missing, out, sizeof out));
    CHECK(!sf_file_relative(missing, root, out, sizeof out));
    CHECK(sf_file_same(file, file) && !sf_file_same(file, c) && !sf_file_same(missing, missing));
}

/* --- Inserting into objects --------------------------------------------------- */

static const char layout_text[] =
    "{\n"
    "  \"name\": \"layout\",\n"
    "  \"nodes\": {\n"
    "    \"base\": {\n"
    "      \"type\": \"solid\"\n"
    "    },\n"
    "    \"dots\": {\n"
    "      \"type\": \"worley\",\n"
    "      \"params\": {\n"
    "        \"cells\": 8\n"
    "      }\n"
    "    },\n"
    "    \"grey\": {\"type\": \"levels\", \"inputs\": {\"in\": \"dots\"}, \"params\": {}},\n"
    "    \"ramp\": {\n"
    "      \"type\": \"gradient\",\n"
    "      \"params\": {\n"
    "        \"angle\": 10,\n"
    "        \"offset\": 0.5\n"
    "      }\n"
    "    }\n"
    "  },\n"
    "  \"outputs\": {\"albedo\": \"base\", \"height\": \"grey\"}\n"
    "}\n";

/* New members follow the indentation of their neighbours (or, for a lone
 * member, of the line after the '{'); an empty object gets them inline;
 * "params" and "skin" are created after the last member. */
static void test_insertions(void)
{
    char path[4200];
    snprintf(path, sizeof path, "%s/layout.json", tmp);
    CHECK(sf_test_write_file(path, layout_text));
    sf_preset *preset = load(path);
    if (!preset)
        return;
    const float colour[3] = {0.2f, 0.4f, 0.6f}, jitter = 0.5f, mode = 2, gamma = 2;
    const float offset = 1.0f / 3, colour_b[3] = {1, 1, 0};
    set_node(preset, "base.colour", colour, 3);
    set_node(preset, "dots.jitter", &jitter, 1);
    set_node(preset, "dots.mode", &mode, 1);
    set_node(preset, "grey.gamma", &gamma, 1);
    set_node(preset, "ramp.offset", &offset, 1);
    set_node(preset, "ramp.colour_b", colour_b, 3);
    sf_preset_set_skin(preset, SF_SKIN_BUMPINESS, &(float){0.5f});
    CHECK(save(preset, NULL));
    char *now = read_text(path);
    check_string(now, "{\n"
                      "  \"name\": \"layout\",\n"
                      "  \"nodes\": {\n"
                      "    \"base\": {\n"
                      "      \"type\": \"solid\",\n"
                      "      \"params\": {\"colour\": [0.2, 0.4, 0.6]}\n"
                      "    },\n"
                      "    \"dots\": {\n"
                      "      \"type\": \"worley\",\n"
                      "      \"params\": {\n"
                      "        \"cells\": 8,\n"
                      "        \"jitter\": 0.5,\n"
                      "        \"mode\": \"f2_minus_f1\"\n"
                      "      }\n"
                      "    },\n"
                      "    \"grey\": {\"type\": \"levels\", \"inputs\": {\"in\": \"dots\"}, "
                      "\"params\": {\"gamma\": 2}},\n"
                      "    \"ramp\": {\n"
                      "      \"type\": \"gradient\",\n"
                      "      \"params\": {\n"
                      "        \"angle\": 10,\n"
                      "        \"offset\": 0.33333334,\n"
                      "        \"colour_b\": [1, 1, 0]\n"
                      "      }\n"
                      "    }\n"
                      "  },\n"
                      "  \"outputs\": {\"albedo\": \"base\", \"height\": \"grey\"},\n"
                      "  \"skin\": {\"bumpiness\": 0.5}\n"
                      "}\n");
    sf_preset *saved = load(path);
    if (saved) {
        CHECK(values_of(saved, "ramp", "offset")[0] == offset);
        CHECK(values_of(saved, "dots", "mode")[0] == 2);
    }
    free(now);
    sf_preset_free(saved);
    sf_preset_free(preset);
}

/* --- Failures ------------------------------------------------------------------ */

/* (d) Each failure names the file and leaves it as it was. */
static void test_save_failures(void)
{
    char path[4200], folder[4200], expected[9000];
    const float jitter = 0.25f;
    sf_error err = {0};

    /* A folder the temporary file cannot be written to. */
    snprintf(folder, sizeof folder, "%s/read_only", tmp);
    CHECK(mkdir(folder, 0755) == 0);
    if (copy_preset("human.json", "read_only/human.json", path, sizeof path)) {
        char *original = read_text(path);
        sf_preset *preset = load(path);
        if (preset && set_node(preset, "pores.jitter", &jitter, 1)) {
            CHECK(chmod(folder, 0555) == 0);
            if (access(folder, W_OK) == 0) {
                printf("note: running as root, so the read-only folder is writable; "
                       "not checked\n");
            } else {
                CHECK(!sf_preset_save(preset, NULL, &err));
                snprintf(expected, sizeof expected, "%s: cannot write: Permission denied", path);
                check_string(err.message, expected);
            }
            CHECK(chmod(folder, 0755) == 0);
        }
        char *now = read_text(path);
        CHECK(original && now && strcmp(now, original) == 0);
        free(now);
        free(original);
        sf_preset_free(preset);
    }

    /* A node renamed on disk since the preset was loaded. */
    if (copy_preset("human.json", "renamed.json", path, sizeof path)) {
        sf_preset *preset = load(path);
        char *renamed = read_text(path);
        if (preset && renamed && set_node(preset, "pores.jitter", &jitter, 1)) {
            replace_in(&renamed, "\"pores\": {", "\"pits\": {");
            replace_in(&renamed, "\"a\": \"pores\"", "\"a\": \"pits\"");
            CHECK(sf_test_write_file(path, renamed));
            CHECK(!sf_preset_save(preset, NULL, &err));
            snprintf(expected, sizeof expected,
                     "%s: not saved: the file changed since the preset was loaded (node 6 is "
                     "\"pits\" (worley), was \"pores\" (worley)); load it again", path);
            check_string(err.message, expected);
            char *now = read_text(path);
            CHECK(now && strcmp(now, renamed) == 0);
            free(now);
        }
        free(renamed);
        sf_preset_free(preset);
    }

    /* An edit the loader refuses (a negative skin value): the saved text is
     * loaded again before the rename, so the file and its folder stay as
     * they were. */
    if (copy_preset("human.json", "refused.json", path, sizeof path)) {
        char *original = read_text(path);
        sf_preset *preset = load(path);
        if (preset) {
            sf_preset_set_skin(preset, SF_SKIN_AMBIENT, &(float){-1});
            CHECK(!sf_preset_save(preset, NULL, &err));
            snprintf(expected, sizeof expected,
                     "not saved (the edited text would not load): %s:6:", path);
            CHECK_MSG(strncmp(err.message, expected, strlen(expected)) == 0 &&
                          strstr(err.message, "skin.ambient: expected a number >= 0, got -1"),
                      "%s", err.message);
            char *now = read_text(path);
            CHECK(original && now && strcmp(now, original) == 0);
            free(now);
        }
        CHECK(sf_test_count_temporaries(tmp, false) == 0);
        free(original);
        sf_preset_free(preset);
    }
}

/* --- sf_preset_set_node_parameter ---------------------------------------------- */

static void check_set_error(sf_preset *preset, const char *name, const float *values, int count,
                            const char *message)
{
    char expected[2048];
    sf_error err = {0};
    CHECK_MSG(!sf_preset_set_node_parameter(preset, name, values, count, &err),
              "%s was accepted", name);
    snprintf(expected, sizeof expected, "%s: %s", sf_preset_path(preset), message);
    check_string(err.message, expected);
}

static void test_set_node_parameter(void)
{
    char path[4200];
    if (!copy_preset("human.json", "set.json", path, sizeof path))
        return;
    sf_preset *preset = load(path);
    if (!preset)
        return;
    const float one = 1, half = 0.5f, big = 1.5f, three = 3, many = 300, colour[3] = {1.2f, 0, 0};
    check_set_error(preset, "nope.scale", &one, 1,
                    "no node 'nope' (the preset has: tone, skin_tone, mottle, blotches, "
                    "albedo, pores, creases, micro, height, oil, specular, normal, "
                    "thickness, thin, flush_tint, flushed, ao, crease_shade, shaded, curvature, "
                    "convex, shine)");
    check_set_error(preset, "pores.size", &one, 1,
                    "node 'pores' (worley) has no parameter 'size' (it has: cells, jitter, "
                    "mode)");
    check_set_error(preset, "pores", &one, 1,
                    "node 'pores' (worley) has no parameter '' (it has: cells, jitter, mode)");
    check_set_error(preset, "pores.jitter", &big, 1,
                    "pores.jitter: expected a number in [0, 1], got 1.5");
    check_set_error(preset, "pores.cells", &many, 1,
                    "pores.cells: expected an integer in [1, 256], got 300");
    check_set_error(preset, "pores.mode", &three, 1,
                    "pores.mode: expected a choice index in [0, 2] (f1, f2, f2_minus_f1), "
                    "got 3");
    check_set_error(preset, "skin_tone.colour_0", colour, 3,
                    "skin_tone.colour_0: expected a number in [0, 1], got 1.2");
    check_set_error(preset, "skin_tone.colour_0", &half, 1,
                    "skin_tone.colour_0: expected 3 numbers, got 1");
    check_set_error(preset, "tone.out_low", &half, 1,
                    "tone.out_low is driven by parameter 'skin_tone' (set that instead)");
    /* Refused values change nothing. */
    CHECK(values_of(preset, "pores", "jitter")[0] == 1.0f);
    CHECK(values_of(preset, "pores", "cells")[0] == 220);
    CHECK(values_of(preset, "skin_tone", "colour_0")[0] == 0.96f);

    /* Integers and choices are rounded. */
    const float cells = 99.6f, mode = 1.2f;
    CHECK(set_node(preset, "pores.cells", &cells, 1));
    CHECK(values_of(preset, "pores", "cells")[0] == 100);
    CHECK(set_node(preset, "pores.mode", &mode, 1));
    CHECK(values_of(preset, "pores", "mode")[0] == 1);
    sf_preset_free(preset);
}

/* --- sf_json_find_span ------------------------------------------------------------ */

/* The span of the path's value must be the first occurrence of `value` in
 * text, found to `depth` steps. */
static void check_span(const char *text, const sf_json_path *path, const char *value, int depth)
{
    sf_json_span span = {0};
    const char *at = strstr(text, value);
    CHECK(at);
    CHECK(sf_json_find_span(text, path, &span));
    CHECK_MSG(at && span.start == (size_t)(at - text) && span.end == span.start + strlen(value),
              "span [%zu, %zu) for '%s'", span.start, span.end, value);
    CHECK_MSG(span.depth == depth, "depth %d for '%s', expected %d", span.depth, value, depth);
}

static void test_find_span(void)
{
    const char *text =
        "{\"a\": {\"b\": [10, {\"c\": true}, \"s\"], \"d\": \"x\"},\n \"e\": -1.5e3 }";
    sf_json_path root = {0};
    sf_json_path a = sf_json_path_key(&root, "a");
    sf_json_path b = sf_json_path_key(&a, "b");
    sf_json_path b1 = sf_json_path_index(&b, 1);
    sf_json_path b1c = sf_json_path_key(&b1, "c");
    sf_json_path b2 = sf_json_path_index(&b, 2);
    sf_json_path e = sf_json_path_key(&root, "e");
    check_span(text, &root, text, 0);
    check_span(text, &b1c, "true", 4);                       /* a nested member */
    check_span(text, &b1, "{\"c\": true}", 3);               /* an array element */
    check_span(text, &b2, "\"s\"", 3);
    check_span(text, &b, "[10, {\"c\": true}, \"s\"]", 2);
    check_span(text, &e, "-1.5e3", 1);
    /* Missing steps: the container they are missing from, and how far the
     * path got. */
    sf_json_path missing = sf_json_path_key(&a, "zz");
    check_span(text, &missing, "{\"b\": [10, {\"c\": true}, \"s\"], \"d\": \"x\"}", 1);
    sf_json_span span;
    sf_json_path far = sf_json_path_key(&missing, "yy");
    CHECK(sf_json_find_span(text, &far, &span) && span.depth == 1);
    sf_json_path past = sf_json_path_index(&b, 5);
    check_span(text, &past, "[10, {\"c\": true}, \"s\"]", 2);
    sf_json_path d = sf_json_path_key(&a, "d");
    sf_json_path into_string = sf_json_path_key(&d, "x");
    check_span(text, &into_string, "\"x\"", 2);
    sf_json_path top = sf_json_path_key(&root, "zz");
    check_span(text, &top, text, 0);
    CHECK(!sf_json_find_span(" \n\t", &root, &span));
}

/* The built-in default skin (sf_preset_load_builtin) has no file: saving it
 * without a name is refused, saving it under one writes its embedded text
 * with the edit, which loads back as the same preset. */
static void test_save_builtin(void)
{
    sf_error err = {0};
    sf_preset *preset = sf_preset_load_builtin("human", &err);
    CHECK_MSG(preset, "%s", err.message);
    if (!preset)
        return;
    CHECK(sf_preset_path(preset) == NULL);
    sf_preset_set_skin(preset, SF_SKIN_ROUGHNESS, &(float){0.4f});
    CHECK(!sf_preset_save(preset, NULL, &err) && strstr(err.message, "built-in preset has no file"));
    char path[4200];
    snprintf(path, sizeof path, "%s/my-human.json", tmp);
    remove(path);
    if (save(preset, path)) {
        sf_preset *saved = load(path);
        sf_texture_set set = {0};
        if (saved) {
            sf_preset_skin(saved, &set);
            check_string(sf_preset_name(saved), "human");
            CHECK(set.skin[SF_SKIN_ROUGHNESS][0] == 0.4f);
            CHECK(sf_preset_node_count(saved) == sf_preset_node_count(preset));
        }
        sf_preset_free(saved);
    }
    sf_preset_free(preset);
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("preset_save"));
    test_save_edits();
    test_save_unedited();
    test_insertions();
    test_save_failures();
    test_save_into_other_folder();
    test_relative_paths();
    test_set_node_parameter();
    test_find_span();
    test_save_builtin();
    return sf_test_finish("test_preset_save");
}
