/* The generator end to end (generator/preset.c, generator/generator.c,
 * cli/command_generate.c), from preset files:
 *  - every preset error, as the whole "FILE:LINE:COLUMN: PATH: message"
 *    (lines and columns counted by hand in the comments beside each text);
 *  - determinism: the same preset and seed give bit-identical textures from
 *    two fresh generators; another seed changes every noise-fed output;
 *  - resolution independence: 256 texels box-filtered to 64 match 64;
 *  - the cache: a first run evaluates every node, an unchanged one none, an
 *    edit exactly the edited node and those downstream of it, and the
 *    incremental result equals a fresh evaluation; a failed run leaves the
 *    caller's set as it was and the cache intact; with no budget for
 *    intermediates only the outputs stay, and an edit runs what is
 *    upstream of it again;
 *  - skinforge generate: exactly the files the outputs name plus
 *    textures.json, their sample types, and nothing written on a failure;
 *  - the image node's colour: one linear colour as an 8-bit sRGB PNG and
 *    as a float EXR reads back as that colour from both;
 *  - every shipped preset (presets/NAME.json) loads, generates at 64 and
 *    validates against presets/schema.json, whose node_type enum is the
 *    registry's list of types. */
#include "sf_colour.h"
#include "sf_generator.h"
#include "sf_gl.h"
#include "sf_gl_context.h"
#include "sf_image.h"
#include "test_util.h"

#include <dirent.h>
#include <jansson.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>

static char tmp[4096];           /* this test's directory */
static sf_colour_config *colour;

static void check_string(const char *got, const char *expected)
{
    CHECK_MSG(got && strcmp(got, expected) == 0, "\n  got      '%s'\n  expected '%s'",
              got ? got : "(null)", expected);
}

/* tmp/NAME into out. */
static void tmp_path(const char *name, char *out, size_t size)
{
    snprintf(out, size, "%s/%s", tmp, name);
}

static void write_preset(const char *path, const char *text)
{
    CHECK_MSG(sf_test_write_file(path, text), "cannot write %s", path);
}

/* --- Preset errors ---------------------------------------------------------- */

/* Writes text to tmp/NAME; loading it must fail with "PATH:" + message. */
static void check_load_error(const char *name, const char *text, const char *message)
{
    char path[4200], expected[8192];
    tmp_path(name, path, sizeof path);
    write_preset(path, text);
    snprintf(expected, sizeof expected, "%s:%s", path, message);
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    CHECK_MSG(!preset, "%s was accepted", name);
    sf_preset_free(preset);
    check_string(err.message, expected);
}

static void test_preset_errors(void)
{
    /* Unknown type. Line 5 is `    "n": {"type": "noise"}`: four spaces,
     * "n" at 5-7, ':' 8, ' ' 9, '{' 10, "type" 11-16, ':' 17, ' ' 18, the
     * value "noise" at 19. The message lists the registry's types. */
    char known[2048] = "";
    for (int i = 0; i < sf_node_type_count(); i++)
        snprintf(known + strlen(known), sizeof known - strlen(known), "%s%s", i ? ", " : "",
                 sf_node_type_at(i)->name);
    CHECK(strstr(known, "fbm") && strstr(known, "worley") && strstr(known, "blend"));
    char message[8600];
    snprintf(message, sizeof message,
             "5:19: nodes.n.type: unknown node type \"noise\" (expected one of: %s)", known);
    check_load_error("unknown_type.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"n\": {\"type\": \"noise\"}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\"}\n"
                     "}\n",
                     message);

    /* A cycle a -> b -> a: the walk from a meets a again; located at a's
     * object, line 5 column 10 (the '{' after `    "a": `). */
    check_load_error("cycle.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"a\": {\"type\": \"levels\", \"inputs\": {\"in\": \"b\"}},\n"
                     "    \"b\": {\"type\": \"levels\", \"inputs\": {\"in\": \"a\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\"}\n"
                     "}\n",
                     "5:10: nodes.a: node \"a\" is part of a cycle (a node's inputs must not "
                     "lead back to it)");
    /* A node that is its own input is the shortest cycle. */
    check_load_error("self_cycle.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"a\": {\"type\": \"blur\", \"inputs\": {\"in\": \"a\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\"}\n"
                     "}\n",
                     "5:10: nodes.a: node \"a\" is part of a cycle (a node's inputs must not "
                     "lead back to it)");

    /* A blend without its required input b (mask is optional): at the
     * node's object, 5:10. */
    check_load_error("missing_input.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"m\": {\"type\": \"blend\", \"inputs\": {\"a\": \"s\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"m\"}\n"
                     "}\n",
                     "5:10: nodes.m: node \"m\" (blend) needs input \"b\"");

    /* An unknown input name, located at the key. Line 5:
     * `    "l": {"type": "levels", "inputs": {"in": "s", "inn": "s"}}`
     * '{' 10, "type" 11-16, ':' 17, ' ' 18, "levels" 19-26, ',' 27, ' ' 28,
     * "inputs" 29-36, ':' 37, ' ' 38, '{' 39, "in" 40-43, ':' 44, ' ' 45,
     * "s" 46-48, ',' 49, ' ' 50, "inn" 51. */
    check_load_error("unknown_input.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"l\": {\"type\": \"levels\", \"inputs\": {\"in\": \"s\", \"inn\": \"s\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"l\"}\n"
                     "}\n",
                     "5:51: nodes.l.inputs: unknown key 'inn' (expected one of: in)");

    /* An input naming no node: the value, at 46 as "s" above. */
    check_load_error("input_missing_node.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"l\": {\"type\": \"levels\", \"inputs\": {\"in\": \"ghost\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"l\"}\n"
                     "}\n",
                     "5:46: nodes.l.inputs.in: no node \"ghost\" in this preset");

    /* Outputs, line 6: `  "outputs": {"albedo": "s", "height": "ghost"}`:
     * "outputs" 3-11, ':' 12, ' ' 13, '{' 14, "albedo" 15-22, ':' 23,
     * ' ' 24, "s" 25-27, ',' 28, ' ' 29, "height" 30-37, ':' 38, ' ' 39,
     * "ghost" 40. */
    check_load_error("output_missing_node.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\", \"height\": \"ghost\"}\n"
                     "}\n",
                     "6:40: outputs.height: no node \"ghost\" in this preset");
    /* An unknown channel: the key, at 30 as "height" above. */
    check_load_error("unknown_channel.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\", \"colour\": \"s\"}\n"
                     "}\n",
                     "6:30: outputs: unknown key 'colour' (expected one of: albedo, height, "
                     "normal, reflectivity, specular, roughness)");

    /* A string for a number. Line 5:
     * `    "f": {"type": "fbm", "params": {"gain": "high"}}`: "fbm" 19-23,
     * ',' 24, ' ' 25, "params" 26-33, ':' 34, ' ' 35, '{' 36, "gain" 37-42,
     * ':' 43, ' ' 44, "high" 45. */
    check_load_error("mistyped_param.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"f\": {\"type\": \"fbm\", \"params\": {\"gain\": \"high\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"f\"}\n"
                     "}\n",
                     "5:45: nodes.f.params.gain: expected a number in [0, 1], got \"high\"");
    /* An unknown parameter: the key, at 37 as "gain" above. */
    check_load_error("unknown_param.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"f\": {\"type\": \"fbm\", \"params\": {\"octave\": 3}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"f\"}\n"
                     "}\n",
                     "5:37: nodes.f.params: unknown key 'octave' (expected one of: basis, "
                     "scale, octaves, gain)");

    /* Out of range. Line 5:
     * `    "w": {"type": "worley", "params": {"jitter": 1.5}}`: "worley"
     * 19-26, ',' 27, ' ' 28, "params" 29-36, ':' 37, ' ' 38, '{' 39,
     * "jitter" 40-47, ':' 48, ' ' 49, 1.5 at 50. */
    check_load_error("out_of_range.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"w\": {\"type\": \"worley\", \"params\": {\"jitter\": 1.5}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"w\"}\n"
                     "}\n",
                     "5:50: nodes.w.params.jitter: expected a number in [0, 1], got 1.5");
    /* An integer parameter: "cells" 40-46, ':' 47, ' ' 48, the value at 49;
     * too large, then not whole. */
    check_load_error("out_of_range_integer.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"w\": {\"type\": \"worley\", \"params\": {\"cells\": 300}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"w\"}\n"
                     "}\n",
                     "5:49: nodes.w.params.cells: expected an integer in [1, 256], got 300");
    check_load_error("fractional_integer.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"w\": {\"type\": \"worley\", \"params\": {\"cells\": 2.5}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"w\"}\n"
                     "}\n",
                     "5:49: nodes.w.params.cells: expected an integer in [1, 256], got 2.5");
    /* A colour channel past 1. Line 5: `    "c": {"type": "solid", "params":
     * {"colour": [0.5, 2, 0.5]}}`: "solid" 19-25, ',' 26, ' ' 27, "params"
     * 28-35, ':' 36, ' ' 37, '{' 38, "colour" 39-46, ':' 47, ' ' 48, '[' 49,
     * 0.5 50-52, ',' 53, ' ' 54, 2 at 55. */
    check_load_error("colour_range.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"c\": {\"type\": \"solid\", \"params\": {\"colour\": [0.5, 2, 0.5]}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"c\"}\n"
                     "}\n",
                     "5:55: nodes.c.params.colour[1]: expected a number in [0, 1], got 2");

    /* An unknown choice: "mode" 40-45, ':' 46, ' ' 47, "f3" at 48. */
    check_load_error("unknown_choice.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"w\": {\"type\": \"worley\", \"params\": {\"mode\": \"f3\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"w\"}\n"
                     "}\n",
                     "5:48: nodes.w.params.mode: expected one of: f1, f2, f2_minus_f1; got \"f3\"");

    /* An image file that does not exist, resolved against the preset's
     * folder. Line 5: `    "i": {"type": "image", "params": {"file":
     * "missing.png"}}`: "image" 19-25, ',' 26, ' ' 27, "params" 28-35,
     * ':' 36, ' ' 37, '{' 38, "file" 39-44, ':' 45, ' ' 46, the value 47. */
    snprintf(message, sizeof message,
             "5:47: nodes.i.params.file: %s/missing.png: cannot read image: "
             "No such file or directory", tmp);
    check_load_error("missing_image.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"i\": {\"type\": \"image\", \"params\": {\"file\": \"missing.png\"}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"i\"}\n"
                     "}\n",
                     message);

    /* An image node needs its file: without one it would sample whatever
     * texture an earlier pass left bound. At the params object ('{' at 38,
     * as above), or at the node's object (5:10) when it has no params. */
    check_load_error("image_without_file.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"i\": {\"type\": \"image\", \"params\": {\"scale\": 2}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"i\"}\n"
                     "}\n",
                     "5:38: nodes.i.params: missing key 'file'");
    check_load_error("image_without_params.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"i\": {\"type\": \"image\"}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"i\"}\n"
                     "}\n",
                     "5:10: nodes.i.params: missing key 'file'");

    /* A node without a type: at the node's object, 5:10. */
    check_load_error("missing_type.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "    \"t\": {\"params\": {}}\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\"}\n"
                     "}\n",
                     "5:10: nodes.t: missing key 'type'");

    /* No "nodes": at the root, 1:1, without a path. */
    check_load_error("missing_nodes.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "1:1: missing key 'nodes'");
    /* A misspelt top-level key: the key, line 3 column 3. */
    check_load_error("unknown_key.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"resolutoin\": 512,\n"
                     "  \"nodes\": {\"s\": {\"type\": \"solid\"}},\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "3:3: unknown key 'resolutoin' (expected one of: name, description, "
                     "resolution, seed, shading, skin, profile, parameters, nodes, outputs)");
    /* A negative skin parameter. Line 3: `  "skin": {"bumpiness": -1},`:
     * "skin" 3-8, ':' 9, ' ' 10, '{' 11, "bumpiness" 12-22, ':' 23, ' ' 24,
     * -1 at 25. */
    check_load_error("skin_range.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"skin\": {\"bumpiness\": -1},\n"
                     "  \"nodes\": {\"s\": {\"type\": \"solid\"}},\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "3:25: skin.bumpiness: expected a number >= 0, got -1");

    /* Skin mode's ranges: roughness is at most 1 (25 as above). */
    check_load_error("roughness_range.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"skin\": {\"roughness\": 2},\n"
                     "  \"nodes\": {\"s\": {\"type\": \"solid\"}},\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "3:25: skin.roughness: expected a number in [0, 1], got 2");
    /* A profile whose red weights sum to 0.9 would lose light: located at
     * the array (line 3, after `  "profile": `, column 14). */
    check_load_error("profile_sum.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"profile\": [{\"variance_mm2\": 0.1, \"weight\": [0.4, 0.5, 0.5]},\n"
                     "              {\"variance_mm2\": 1, \"weight\": [0.5, 0.5, 0.5]}],\n"
                     "  \"nodes\": {\"s\": {\"type\": \"solid\"}},\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "3:14: profile: the R weights sum to 0.9, expected 1");
    /* Each Gaussian is the last one blurred further, so variances grow:
     * the second's value, line 4 column 32. */
    check_load_error("profile_order.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"profile\": [{\"variance_mm2\": 1, \"weight\": [0.5, 0.5, 0.5]},\n"
                     "              {\"variance_mm2\": 0.5, \"weight\": [0.5, 0.5, 0.5]}],\n"
                     "  \"nodes\": {\"s\": {\"type\": \"solid\"}},\n"
                     "  \"outputs\": {}\n"
                     "}\n",
                     "4:32: profile[1].variance_mm2: expected a variance above the previous "
                     "Gaussian's (1 mm^2): each is the last one blurred further");

    /* A syntax error, as jansson reports it: the trailing comma on line 4
     * leaves '}' (line 5 column 3) where a key should be. */
    check_load_error("syntax.json",
                     "{\n"
                     "  \"name\": \"bad\",\n"
                     "  \"nodes\": {\n"
                     "    \"s\": {\"type\": \"solid\"},\n"
                     "  },\n"
                     "  \"outputs\": {\"albedo\": \"s\"}\n"
                     "}\n",
                     "5:3: string or '}' expected near '}'");
    /* A duplicate node id is refused by the parser (jansson's message). */
    char path[4200];
    tmp_path("duplicate.json", path, sizeof path);
    write_preset(path, "{\"name\": \"bad\", \"nodes\": {\"s\": {\"type\": \"solid\"},\n"
                       "\"s\": {\"type\": \"fbm\"}}, \"outputs\": {}}\n");
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    CHECK(!preset);
    sf_preset_free(preset);
    snprintf(message, sizeof message, "%s:2:", path);
    CHECK_MSG(strncmp(err.message, message, strlen(message)) == 0 &&
                  strstr(err.message, "duplicate object key"),
              "%s", err.message);
}

/* --- Reading back ----------------------------------------------------------- */

static uint64_t fnv(uint64_t hash, const void *data, size_t size)
{
    const unsigned char *bytes = data;
    for (size_t i = 0; i < size; i++)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

/* A texture's level 0 as RGBA floats, size * size * 4, row 0 at v = 0. */
static float *read_texture(unsigned texture, int size)
{
    size_t bytes = (size_t)size * (size_t)size * 4 * sizeof(float);
    float *pixels = calloc(1, bytes);
    if (pixels)
        glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, (GLsizei)bytes, pixels);
    return pixels;
}

static int texture_width(unsigned texture)
{
    GLint width = 0;
    glGetTextureLevelParameteriv(texture, 0, GL_TEXTURE_WIDTH, &width);
    return (int)width;
}

/* The FNV-1a hash of each channel's float pixels; 0 where the set has no
 * texture. */
static void hash_set(const sf_texture_set *set, int size, uint64_t hashes[SF_CHANNEL_COUNT])
{
    for (int c = 0; c < SF_CHANNEL_COUNT; c++) {
        hashes[c] = 0;
        if (!set->textures[c])
            continue;
        CHECK_MSG(texture_width(set->textures[c]) == size, "%s is %d texels wide, not %d",
                  sf_channel_name((sf_channel)c), texture_width(set->textures[c]), size);
        float *pixels = read_texture(set->textures[c], size);
        if (pixels)
            hashes[c] = fnv(0xcbf29ce484222325ull, pixels,
                            (size_t)size * (size_t)size * 4 * sizeof(float));
        free(pixels);
    }
}

static sf_preset *load(const char *path)
{
    sf_error err = {0};
    sf_preset *preset = sf_preset_load(path, &err);
    CHECK_MSG(preset, "%s", err.message);
    return preset;
}

static bool run(sf_generator *generator, const sf_preset *preset, int size, uint32_t seed,
                sf_texture_set *set, sf_generate_stats *stats)
{
    sf_error err = {0};
    sf_generate_desc desc = {.size = size, .seed = seed};
    bool ok = sf_generator_run(generator, preset, &desc, set, stats, &err);
    CHECK_MSG(ok, "%s", err.message);
    return ok;
}

static sf_generator *new_generator(void)
{
    sf_error err = {0};
    sf_generator *generator = sf_generator_create(colour, &err);
    CHECK_MSG(generator, "%s", err.message);
    return generator;
}

/* The hashes of a preset's set from a generator of its own (nothing cached). */
static bool fresh_hashes(const char *path, int size, uint32_t seed,
                         uint64_t hashes[SF_CHANNEL_COUNT])
{
    memset(hashes, 0, sizeof(uint64_t) * SF_CHANNEL_COUNT);
    sf_preset *preset = load(path);
    sf_generator *generator = new_generator();
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    sf_generate_stats stats = {0};
    bool ok = preset && generator && run(generator, preset, size, seed, &set, &stats);
    if (ok) {
        CHECK(stats.passes_run == stats.nodes);
        hash_set(&set, size, hashes);
    }
    sf_generator_destroy(generator);
    sf_preset_free(preset);
    return ok;
}

/* --- The test graph ----------------------------------------------------------
 * Six nodes, a diamond and a fork:
 *
 *   noise (fbm) ---\
 *                   mixed (blend) -- shaped (levels) --+-- tint (colour_ramp)  -> albedo
 *   cells (worley) /                         -> height +-- bumps (height_to_normal) -> normal
 *
 * Downstream of shaped: shaped, tint, bumps (3); of cells: cells, mixed,
 * shaped, tint, bumps (5). */
enum { GRAPH_NODES = 6, GRAPH_SEED = 5, GRAPH_RESOLUTION = 32 };

static void write_graph(const char *path, int cells, double gamma)
{
    char text[4096];
    snprintf(text, sizeof text,
             "{\n"
             "  \"name\": \"test skin\",\n"
             "  \"description\": \"six nodes for test_generator\",\n"
             "  \"resolution\": %d,\n"
             "  \"seed\": %d,\n"
             "  \"skin\": {\"bumpiness\": 0.75, \"specular_exponent\": 40},\n"
             "  \"nodes\": {\n"
             "    \"noise\": {\"type\": \"fbm\", \"params\": {\"scale\": 4, \"octaves\": 3}},\n"
             "    \"cells\": {\"type\": \"worley\", \"params\": {\"cells\": %d, \"mode\": \"f1\"}},\n"
             "    \"mixed\": {\"type\": \"blend\", \"inputs\": {\"a\": \"noise\", \"b\": \"cells\"},\n"
             "              \"params\": {\"mode\": \"mix\", \"opacity\": 0.5}},\n"
             "    \"shaped\": {\"type\": \"levels\", \"inputs\": {\"in\": \"mixed\"},\n"
             "               \"params\": {\"gamma\": %g}},\n"
             "    \"tint\": {\"type\": \"colour_ramp\", \"inputs\": {\"in\": \"shaped\"},\n"
             "             \"params\": {\"colour_0\": [0.35, 0.2, 0.15], \"colour_1\": [0.9, 0.7, 0.6]}},\n"
             "    \"bumps\": {\"type\": \"height_to_normal\", \"inputs\": {\"height\": \"shaped\"}}\n"
             "  },\n"
             "  \"outputs\": {\"albedo\": \"tint\", \"height\": \"shaped\", \"normal\": \"bumps\"}\n"
             "}\n",
             GRAPH_RESOLUTION, GRAPH_SEED, cells, gamma);
    write_preset(path, text);
}

static const sf_channel graph_channels[] = {SF_CHANNEL_ALBEDO, SF_CHANNEL_HEIGHT,
                                            SF_CHANNEL_NORMAL};

/* --- Determinism -------------------------------------------------------------- */

static void test_determinism(const char *graph)
{
    enum { SIZE = 48 };
    uint64_t first[SF_CHANNEL_COUNT], second[SF_CHANNEL_COUNT], explicit_seed[SF_CHANNEL_COUNT],
        other_seed[SF_CHANNEL_COUNT];
    if (!fresh_hashes(graph, SIZE, 0, first) || !fresh_hashes(graph, SIZE, 0, second) ||
        !fresh_hashes(graph, SIZE, GRAPH_SEED, explicit_seed) ||
        !fresh_hashes(graph, SIZE, GRAPH_SEED + 1, other_seed))
        return;
    for (size_t i = 0; i < sizeof graph_channels / sizeof graph_channels[0]; i++) {
        sf_channel c = graph_channels[i];
        printf("determinism: %-6s seed %d: %016llx, again %016llx; seed %d: %016llx\n",
               sf_channel_name(c), GRAPH_SEED, (unsigned long long)first[c],
               (unsigned long long)second[c], GRAPH_SEED + 1, (unsigned long long)other_seed[c]);
        CHECK_MSG(first[c] != 0, "%s missing", sf_channel_name(c));
        CHECK_MSG(first[c] == second[c], "%s differs between two runs", sf_channel_name(c));
        /* Seed 0 in the desc is the preset's seed. */
        CHECK_MSG(first[c] == explicit_seed[c], "%s: seed 0 is not the preset's seed",
                  sf_channel_name(c));
        CHECK_MSG(first[c] != other_seed[c], "%s ignores the seed", sf_channel_name(c));
    }
    /* Channels the outputs do not name stay constants. */
    CHECK(first[SF_CHANNEL_REFLECTIVITY] == 0 && first[SF_CHANNEL_SPECULAR] == 0);
}

/* --- Resolution independence ---------------------------------------------------
 * Patterns are defined in UV units (sf_node.h), so 256 texels box-filtered
 * 4x4 down to 64 match the 64-texel set, though not exactly: a 64 texel
 * point-samples the pattern at its centre while the filtered one averages
 * 16 samples over its footprint, so they differ by the pattern's variation
 * within a texel (the finest fbm octave here, 16 features per UV, and the
 * worley distance's slope, one cell in 64/6 texels), plus half-float
 * rounding. The bound: mean |difference| < 0.005 per channel (llvmpipe
 * measures ~0.0006 for albedo, ~0.0012 for height), against 0.06 to 0.14
 * between two seeds at the same size. */
static double mean_abs_difference(const float *a, const float *b, int size, int channels)
{
    double sum = 0.0;
    for (size_t i = 0; i < (size_t)size * (size_t)size; i++)
        for (int c = 0; c < channels; c++)
            sum += fabs((double)a[i * 4 + (size_t)c] - (double)b[i * 4 + (size_t)c]);
    return sum / ((double)size * size * channels);
}

static float *box_downsample(const float *pixels, int size, int factor)
{
    int small = size / factor;
    float *out = calloc((size_t)small * (size_t)small * 4, sizeof(float));
    if (!out)
        return NULL;
    for (int y = 0; y < small; y++)
        for (int x = 0; x < small; x++)
            for (int c = 0; c < 4; c++) {
                double sum = 0.0;
                for (int j = 0; j < factor; j++)
                    for (int i = 0; i < factor; i++)
                        sum += pixels[(((size_t)y * factor + (size_t)j) * (size_t)size +
                                       (size_t)x * factor + (size_t)i) * 4 + (size_t)c];
                out[((size_t)y * small + (size_t)x) * 4 + (size_t)c] =
                    (float)(sum / (factor * factor));
            }
    return out;
}

/* Albedo (rgb) and height (r) at 256 filtered to 64 against 64, and 64 of
 * another seed against 64. */
static void compare_resolutions(sf_generator *generator, const sf_preset *preset)
{
    enum { LARGE = 256, SMALL = 64 };
    const double tolerance = 0.005;
    const sf_channel channels[] = {SF_CHANNEL_ALBEDO, SF_CHANNEL_HEIGHT};
    const int channel_count[] = {3, 1};
    float *large[2] = {NULL}, *small[2] = {NULL}, *other[2] = {NULL};
    sf_texture_set set;
    sf_generate_stats stats;
    if (run(generator, preset, LARGE, 0, &set, &stats))
        for (int i = 0; i < 2; i++)
            large[i] = read_texture(set.textures[channels[i]], LARGE);
    if (run(generator, preset, SMALL, 0, &set, &stats))
        for (int i = 0; i < 2; i++)
            small[i] = read_texture(set.textures[channels[i]], SMALL);
    if (run(generator, preset, SMALL, GRAPH_SEED + 1, &set, &stats))
        for (int i = 0; i < 2; i++)
            other[i] = read_texture(set.textures[channels[i]], SMALL);
    for (int i = 0; i < 2; i++) {
        float *filtered = large[i] ? box_downsample(large[i], LARGE, LARGE / SMALL) : NULL;
        CHECK_MSG(filtered && small[i] && other[i], "%s not read back",
                  sf_channel_name(channels[i]));
        if (filtered && small[i] && other[i]) {
            double mad = mean_abs_difference(filtered, small[i], SMALL, channel_count[i]);
            double unrelated = mean_abs_difference(other[i], small[i], SMALL, channel_count[i]);
            printf("resolution: %s at %d filtered to %d vs %d: mean |difference| %.5f "
                   "(bound %.3f; another seed: %.5f)\n",
                   sf_channel_name(channels[i]), LARGE, SMALL, SMALL, mad, tolerance, unrelated);
            CHECK(mad < tolerance);
            CHECK(unrelated > 8 * tolerance); /* the bound tells patterns apart */
        }
        free(filtered);
        free(large[i]);
        free(small[i]);
        free(other[i]);
    }
}

static void test_resolution_independence(const char *graph)
{
    sf_preset *preset = load(graph);
    sf_generator *generator = new_generator();
    if (preset && generator)
        compare_resolutions(generator, preset);
    sf_generator_destroy(generator);
    sf_preset_free(preset);
}

/* --- The cache ------------------------------------------------------------------ */

static int passes(sf_generator *generator, const char *path, int size, uint32_t seed,
                  sf_texture_set *set)
{
    sf_preset *preset = load(path);
    sf_generate_stats stats = {.nodes = -1, .passes_run = -1, .gpu_ms = -1.0, .kept_mib = -1.0};
    bool ok = preset && run(generator, preset, size, seed, set, &stats);
    sf_preset_free(preset);
    if (!ok)
        return -1;
    CHECK(stats.nodes == GRAPH_NODES);
    CHECK(stats.gpu_ms >= 0.0);
    return stats.passes_run;
}

/* The incrementally evaluated set equals a fresh evaluation of the same
 * preset. */
static void check_same_as_fresh(const char *what, const char *path, const sf_texture_set *set,
                                int size)
{
    uint64_t cached[SF_CHANNEL_COUNT], fresh[SF_CHANNEL_COUNT];
    hash_set(set, size, cached);
    if (!fresh_hashes(path, size, 0, fresh))
        return;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        CHECK_MSG(cached[c] == fresh[c], "%s: %s from the cache differs from a fresh run", what,
                  sf_channel_name((sf_channel)c));
}

static void test_cache(const char *graph)
{
    enum { SIZE = 32 };
    sf_generator *generator = new_generator();
    if (!generator)
        return;
    sf_texture_set set;
    sf_texture_set_defaults(&set);
    write_graph(graph, 6, 1.0);
    int first = passes(generator, graph, SIZE, 0, &set);
    int unchanged = passes(generator, graph, SIZE, 0, &set);
    printf("cache: first run %d passes, unchanged %d", first, unchanged);
    CHECK(first == GRAPH_NODES);
    CHECK(unchanged == 0);
    /* The skin parameters the preset gives travel with the set. */
    CHECK(set.skin_set == (1u << SF_SKIN_BUMPINESS | 1u << SF_SKIN_SPECULAR_EXPONENT));
    CHECK(set.skin[SF_SKIN_BUMPINESS][0] == 0.75f && set.skin[SF_SKIN_SPECULAR_EXPONENT][0] == 40.0f);
    CHECK(set.owns_textures == 0);
    CHECK(set.textures[SF_CHANNEL_REFLECTIVITY] == 0 && set.textures[SF_CHANNEL_SPECULAR] == 0);
    CHECK(set.textures[SF_CHANNEL_HEIGHT] != 0 &&
          set.textures[SF_CHANNEL_HEIGHT] != set.textures[SF_CHANNEL_ALBEDO]);

    /* shaped's gamma: shaped, tint and bumps run again. */
    write_graph(graph, 6, 1.5);
    int gamma_edit = passes(generator, graph, SIZE, 0, &set);
    check_same_as_fresh("after the gamma edit", graph, &set, SIZE);
    /* cells' cell count: all but noise. */
    write_graph(graph, 7, 1.5);
    int cells_edit = passes(generator, graph, SIZE, 0, &set);
    check_same_as_fresh("after the cells edit", graph, &set, SIZE);
    int again = passes(generator, graph, SIZE, 0, &set);
    /* Another size or seed changes every node's texture. */
    int resized = passes(generator, graph, SIZE * 2, 0, &set);
    int reseeded = passes(generator, graph, SIZE * 2, GRAPH_SEED + 1, &set);
    /* The default size is the preset's resolution. */
    int by_default = passes(generator, graph, 0, 0, &set);
    CHECK(texture_width(set.textures[SF_CHANNEL_ALBEDO]) == GRAPH_RESOLUTION);
    printf(", gamma edit %d, cells edit %d, again %d, resized %d, reseeded %d, "
           "preset's size %d\n",
           gamma_edit, cells_edit, again, resized, reseeded, by_default);
    CHECK(gamma_edit == 3);
    CHECK(cells_edit == 5);
    CHECK(again == 0);
    CHECK(resized == GRAPH_NODES);
    CHECK(reseeded == GRAPH_NODES);
    CHECK(by_default == GRAPH_NODES);

    /* A failed run leaves the set as it was: an impossible size... */
    sf_preset *preset = load(graph);
    GLint max_size = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_size);
    sf_texture_set before;
    memcpy(&before, &set, sizeof set);
    int bad_sizes[] = {8, 15, (int)max_size + 1};
    for (size_t i = 0; preset && i < sizeof bad_sizes / sizeof bad_sizes[0]; i++) {
        sf_error err = {0};
        sf_generate_desc desc = {.size = bad_sizes[i]};
        sf_generate_stats stats = {0};
        CHECK_MSG(!sf_generator_run(generator, preset, &desc, &set, &stats, &err),
                  "size %d accepted", bad_sizes[i]);
        CHECK_MSG(memcmp(&before, &set, sizeof set) == 0, "size %d changed the set",
                  bad_sizes[i]);
        char expected[8192];
        if (bad_sizes[i] < 16)
            snprintf(expected, sizeof expected, "%s: size %d: expected 16 or more", graph,
                     bad_sizes[i]);
        else
            snprintf(expected, sizeof expected,
                     "%s: a node texture is %dx%d, past this GPU's texture limit of %d a side "
                     "(GL_MAX_TEXTURE_SIZE)", graph, bad_sizes[i], bad_sizes[i], (int)max_size);
        check_string(err.message, expected);
    }
    /* ...and a node that fails (an image file that is no image). */
    char bad_image[4200], image_preset[4200];
    tmp_path("not_an_image.png", bad_image, sizeof bad_image);
    CHECK(sf_test_write_file(bad_image, "this is not a PNG file\n"));
    tmp_path("bad_image.json", image_preset, sizeof image_preset);
    write_preset(image_preset,
                 "{\"name\": \"bad image\", \"nodes\": {\n"
                 "  \"picture\": {\"type\": \"image\", \"params\": {\"file\": \"not_an_image.png\"}}\n"
                 "}, \"outputs\": {\"albedo\": \"picture\"}}\n");
    sf_preset *broken = load(image_preset); /* the file exists: it loads */
    if (broken) {
        sf_error err = {0};
        sf_generate_desc desc = {.size = SIZE};
        CHECK(!sf_generator_run(generator, broken, &desc, &set, NULL, &err));
        CHECK(memcmp(&before, &set, sizeof set) == 0);
        char expected[8400];
        snprintf(expected, sizeof expected, "%s: node \"picture\": ", image_preset);
        CHECK_MSG(strncmp(err.message, expected, strlen(expected)) == 0 &&
                      strstr(err.message, "not_an_image.png"),
                  "%s", err.message);
        printf("cache: failed node: %s\n", err.message);
    }
    sf_preset_free(broken);
    /* Neither failure cost the cache anything. */
    sf_generate_stats stats = {0};
    if (preset && run(generator, preset, 0, 0, &set, &stats))
        CHECK_MSG(stats.passes_run == 0, "%d passes after the failed runs", stats.passes_run);
    sf_preset_free(preset);
    sf_generator_destroy(generator);
}

/* The budget for intermediates (sf_generate_desc.cache_mib) on the graph,
 * whose noise, cells and mixed are intermediates and shaped, tint and bumps
 * outputs. Without a budget only the outputs stay: an unchanged run still
 * runs nothing, but an edit of shaped runs everything upstream of it again;
 * with room for one 256x256 intermediate, the first done with (noise, read
 * by mixed before cells) stays, and the edit runs cells and mixed again.
 * Every result equals a fresh evaluation, and kept_mib counts what stays. */
static int budget_passes(sf_generator *generator, const char *path, int size, int cache_mib,
                         sf_texture_set *set, double *kept_mib)
{
    sf_preset *preset = load(path);
    sf_error err = {0};
    sf_generate_desc desc = {.size = size, .cache_mib = cache_mib};
    sf_generate_stats stats = {0};
    bool ok = preset && sf_generator_run(generator, preset, &desc, set, &stats, &err);
    CHECK_MSG(ok, "%s", err.message);
    sf_preset_free(preset);
    if (ok)
        check_same_as_fresh("with a cache budget", path, set, size);
    *kept_mib = stats.kept_mib;
    return ok ? stats.passes_run : -1;
}

static void test_cache_budget(const char *graph)
{
    /* One node texture with its mipmaps, in MiB. */
    double node_mib[2] = {0, 0};
    for (int s = 32; s >= 1; s /= 2)
        node_mib[0] += s * s * 8 / 1048576.0;
    for (int s = 256; s >= 1; s /= 2)
        node_mib[1] += s * s * 8 / 1048576.0;
    sf_generator *none = new_generator(), *all = new_generator(), *one = new_generator();
    sf_texture_set set;
    double kept[7];
    int passes_run[7];
    /* No budget, at 32: first, unchanged, gamma edit. */
    write_graph(graph, 6, 1.0);
    passes_run[0] = budget_passes(none, graph, 32, -1, &set, &kept[0]);
    passes_run[1] = budget_passes(none, graph, 32, -1, &set, &kept[1]);
    write_graph(graph, 6, 1.5);
    passes_run[2] = budget_passes(none, graph, 32, -1, &set, &kept[2]);
    /* 1 MiB at 32: room for every intermediate. */
    write_graph(graph, 6, 1.0);
    passes_run[3] = budget_passes(all, graph, 32, 1, &set, &kept[3]);
    write_graph(graph, 6, 1.5);
    passes_run[4] = budget_passes(all, graph, 32, 1, &set, &kept[4]);
    /* 1 MiB at 256: room for one (a node is 0.67 MiB). */
    write_graph(graph, 6, 1.0);
    passes_run[5] = budget_passes(one, graph, 256, 1, &set, &kept[5]);
    write_graph(graph, 6, 1.5);
    passes_run[6] = budget_passes(one, graph, 256, 1, &set, &kept[6]);
    write_graph(graph, 6, 1.0);
    printf("cache budget: none: passes %d, unchanged %d, gamma edit %d, kept %.3f MiB; "
           "room for all: %d, gamma edit %d, kept %.3f MiB; room for one: %d, gamma edit %d, "
           "kept %.3f MiB\n",
           passes_run[0], passes_run[1], passes_run[2], kept[2], passes_run[3], passes_run[4],
           kept[4], passes_run[5], passes_run[6], kept[6]);
    static const int expected[7] = {GRAPH_NODES, 0, GRAPH_NODES, GRAPH_NODES, 3,
                                    GRAPH_NODES, 5};
    const double expected_kept[7] = {3 * node_mib[0], 3 * node_mib[0], 3 * node_mib[0],
                                     6 * node_mib[0], 6 * node_mib[0], 4 * node_mib[1],
                                     4 * node_mib[1]};
    for (int i = 0; i < 7; i++) {
        CHECK_MSG(passes_run[i] == expected[i], "run %d: %d passes, expected %d", i,
                  passes_run[i], expected[i]);
        CHECK_NEAR(kept[i], expected_kept[i], 1e-9);
    }
    sf_generator_destroy(none);
    sf_generator_destroy(all);
    sf_generator_destroy(one);
}

/* --- skinforge generate --------------------------------------------------------- */

/* The names in a folder, sorted, comma-separated ("" when empty; "-" when
 * it cannot be read). */
static int compare_names(const void *a, const void *b)
{
    return strcmp(*(char *const *)a, *(char *const *)b);
}

static void list_folder(const char *path, char *out, size_t size)
{
    char *names[64];
    int count = 0;
    DIR *dir = opendir(path);
    snprintf(out, size, "%s", dir ? "" : "-");
    if (!dir)
        return;
    struct dirent *entry;
    while ((entry = readdir(dir)) && count < 64)
        if (strcmp(entry->d_name, ".") != 0 && strcmp(entry->d_name, "..") != 0)
            names[count++] = strdup(entry->d_name);
    closedir(dir);
    qsort(names, (size_t)count, sizeof names[0], compare_names);
    for (int i = 0; i < count; i++) {
        snprintf(out + strlen(out), size - strlen(out), "%s%s", i ? "," : "", names[i]);
        free(names[i]);
    }
}

static void check_image(const char *path, int channels, sf_pixel_type type)
{
    sf_image image = {0};
    sf_error err = {0};
    CHECK_MSG(sf_image_read(path, &image, &err), "%s", err.message);
    CHECK_MSG(image.width == 64 && image.height == 64 && image.channels == channels &&
                  image.type == type,
              "%s: %dx%d, %d channels, type %d; expected 64x64, %d, type %d", path, image.width,
              image.height, image.channels, (int)image.type, channels, (int)type);
    sf_image_free(&image);
}

static void test_cli(const char *graph)
{
    static char output[16384];
    char out[4200], arguments[9000], listing[4096], path[8400];
    write_graph(graph, 6, 1.0);

    tmp_path("cli_set", out, sizeof out);
    snprintf(arguments, sizeof arguments, "generate '%s' --out '%s' --size 64 --seed 9", graph,
             out);
    int status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0, "generate exited %d:\n%s", status, output);
    const char *summary = "generated test skin at 64x64: 6 nodes, 6 passes, ";
    CHECK_MSG(strncmp(output, summary, strlen(summary)) == 0, "printed '%s', expected '%s...'",
              output, summary);
    list_folder(out, listing, sizeof listing);
    check_string(listing, "albedo.png,height.png,normal.png,textures.json");
    CHECK(sf_test_count_temporaries(out, false) == 0);

    snprintf(path, sizeof path, "%s/textures.json", out);
    json_error_t error;
    json_t *sidecar = json_load_file(path, 0, &error);
    CHECK_MSG(sidecar, "%s:%d:%d: %s", path, error.line, error.column, error.text);
    if (sidecar) {
        json_t *channels = json_object_get(sidecar, "channels");
        CHECK(json_integer_value(json_object_get(sidecar, "size")) == 64);
        CHECK(json_integer_value(json_object_get(sidecar, "seed")) == 9);
        check_string(json_string_value(json_object_get(sidecar, "preset")), "test skin");
        CHECK(json_object_size(channels) == 3);
        check_string(json_string_value(json_object_get(json_object_get(channels, "albedo"),
                                                       "file")),
                     "albedo.png");
        check_string(json_string_value(json_object_get(json_object_get(channels, "height"),
                                                       "file")),
                     "height.png");
        check_string(json_string_value(json_object_get(json_object_get(channels, "normal"),
                                                       "file")),
                     "normal.png");
        json_decref(sidecar);
    }
    snprintf(path, sizeof path, "%s/albedo.png", out);
    check_image(path, 3, SF_PIXEL_U8);
    snprintf(path, sizeof path, "%s/height.png", out);
    check_image(path, 1, SF_PIXEL_U16);
    snprintf(path, sizeof path, "%s/normal.png", out);
    check_image(path, 3, SF_PIXEL_U16);

    /* Without --seed the sidecar records the preset's. */
    tmp_path("cli_default_seed", out, sizeof out);
    snprintf(arguments, sizeof arguments, "generate '%s' --out '%s' --size 64", graph, out);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 0, "generate exited %d:\n%s", status, output);
    snprintf(path, sizeof path, "%s/textures.json", out);
    sidecar = json_load_file(path, 0, &error);
    CHECK_MSG(sidecar && json_integer_value(json_object_get(sidecar, "seed")) == GRAPH_SEED,
              "%s: no seed %d", path, GRAPH_SEED);
    json_decref(sidecar);

    /* A bad preset: one line naming the place, exit 1, and nothing written,
     * neither into an empty folder nor as a new folder. */
    char bad[4200], message[8400];
    tmp_path("cli_bad.json", bad, sizeof bad);
    /* Line 3: `  "nodes": {"s": {"type": "solid", "params": {"colour": 2}}},`:
     * "nodes" 3-9, ':' 10, ' ' 11, '{' 12, "s" 13-15, ':' 16, ' ' 17, '{' 18,
     * "type" 19-24, ':' 25, ' ' 26, "solid" 27-33, ',' 34, ' ' 35, "params"
     * 36-43, ':' 44, ' ' 45, '{' 46, "colour" 47-54, ':' 55, ' ' 56, 2 at 57. */
    write_preset(bad, "{\n"
                      "  \"name\": \"bad\",\n"
                      "  \"nodes\": {\"s\": {\"type\": \"solid\", \"params\": {\"colour\": 2}}},\n"
                      "  \"outputs\": {\"albedo\": \"s\"}\n"
                      "}\n");
    snprintf(message, sizeof message,
             "skinforge: error: %s:3:57: nodes.s.params.colour: expected an array of 3 numbers, "
             "got 2\n",
             bad);
    tmp_path("cli_empty", out, sizeof out);
    CHECK(mkdir(out, 0755) == 0);
    snprintf(arguments, sizeof arguments, "generate '%s' --out '%s' --size 64", bad, out);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 1, "bad generate exited %d", status);
    check_string(output, message);
    list_folder(out, listing, sizeof listing);
    check_string(listing, "");
    tmp_path("cli_never", out, sizeof out);
    snprintf(arguments, sizeof arguments, "generate '%s' --out '%s'", bad, out);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 1, "bad generate exited %d", status);
    check_string(output, message);
    CHECK_MSG(!sf_test_file_exists(out), "%s was created", out);
    /* Refused arguments write nothing either. */
    snprintf(arguments, sizeof arguments, "generate '%s' --out '%s' --size 8", graph, out);
    status = sf_test_run_cli(arguments, output, sizeof output);
    CHECK_MSG(status == 1 && strncmp(output, "skinforge: error: --size", 24) == 0,
              "exited %d: %s", status, output);
    CHECK(!sf_test_file_exists(out));
}

/* --- Shipped presets and the schema ---------------------------------------------- */

static bool have_jsonschema(void)
{
    int status = system("/usr/bin/python3 -c 'import jsonschema' >/dev/null 2>&1");
    return status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

/* Exit status of validating the preset against the schema (0: valid). */
static int validate(const char *preset, const char *schema, bool quiet)
{
    char command[9000];
    snprintf(command, sizeof command,
             "/usr/bin/python3 -c \"import json,jsonschema,sys; "
             "jsonschema.validate(json.load(open(sys.argv[1])), json.load(open(sys.argv[2])))\" "
             "'%s' '%s'%s",
             preset, schema, quiet ? " >/dev/null 2>&1" : "");
    int status = system(command);
    return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* The schema's enums against the registry and the channel and skin names. */
static void test_schema(const char *schema_path)
{
    json_error_t error;
    json_t *schema = json_load_file(schema_path, 0, &error);
    CHECK_MSG(schema, "%s:%d:%d: %s", schema_path, error.line, error.column, error.text);
    if (!schema)
        return;
    json_t *types = json_object_get(json_object_get(json_object_get(schema, "$defs"),
                                                    "node_type"),
                                    "enum");
    CHECK_MSG(json_is_array(types), "%s: no $defs.node_type.enum", schema_path);
    size_t index;
    json_t *value;
    json_array_foreach(types, index, value) {
        const char *name = json_string_value(value);
        CHECK_MSG(name && sf_node_type_find(name), "%s lists node type '%s', not registered",
                  schema_path, name ? name : "(not a string)");
        for (size_t j = 0; name && j < index; j++) {
            const char *earlier = json_string_value(json_array_get(types, j));
            CHECK_MSG(!earlier || strcmp(name, earlier) != 0, "%s lists '%s' twice",
                      schema_path, name);
        }
    }
    for (int i = 0; i < sf_node_type_count(); i++) {
        const char *name = sf_node_type_at(i)->name;
        bool listed = false;
        json_array_foreach(types, index, value) {
            const char *entry = json_string_value(value);
            if (entry && strcmp(entry, name) == 0)
                listed = true;
        }
        CHECK_MSG(listed, "%s: $defs.node_type.enum lacks the registered type '%s'",
                  schema_path, name);
    }
    CHECK_MSG(json_array_size(types) == (size_t)sf_node_type_count(),
              "%s: %zu node types, the registry has %d", schema_path, json_array_size(types),
              sf_node_type_count());
    printf("schema: node_type enum lists %zu types, the registry %d\n", json_array_size(types),
           sf_node_type_count());

    /* The outputs' channels and the skin keys, likewise. */
    json_t *properties = json_object_get(schema, "properties");
    json_t *outputs = json_object_get(json_object_get(properties, "outputs"), "properties");
    json_t *skin = json_object_get(json_object_get(properties, "skin"), "properties");
    CHECK(json_object_size(outputs) == SF_CHANNEL_COUNT);
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        CHECK_MSG(json_object_get(outputs, sf_channel_name((sf_channel)c)),
                  "%s: outputs lacks %s", schema_path, sf_channel_name((sf_channel)c));
    CHECK(json_object_size(skin) == SF_SKIN_KEY_COUNT);
    for (int k = 0; k < SF_SKIN_KEY_COUNT; k++)
        CHECK_MSG(json_object_get(skin, sf_skin_key_name((sf_skin_key)k)), "%s: skin lacks %s",
                  schema_path, sf_skin_key_name((sf_skin_key)k));
    json_decref(schema);
}

static void test_shipped_presets(const char *graph)
{
    char folder[4200], schema[4300];
    snprintf(folder, sizeof folder, "%s/presets", SKINFORGE_SOURCE_DIR);
    snprintf(schema, sizeof schema, "%s/schema.json", folder);
    test_schema(schema);

    bool python = have_jsonschema();
    if (!python)
        printf("SKIP: schema validation: /usr/bin/python3 cannot import jsonschema "
               "(scripts/install-deps.sh installs python3-jsonschema)\n");
    else {
        /* The validator can fail: this test's own graph passes, an unknown
         * node type does not. */
        CHECK_MSG(validate(graph, schema, false) == 0, "%s does not validate", graph);
        char bad[4200];
        tmp_path("unknown_type.json", bad, sizeof bad);
        CHECK_MSG(validate(bad, schema, true) == 1, "%s validates", bad);
    }

    char *names[256];
    int count = 0;
    DIR *dir = opendir(folder);
    CHECK_MSG(dir, "cannot open %s", folder);
    struct dirent *entry;
    while (dir && (entry = readdir(dir)) && count < 256) {
        size_t length = strlen(entry->d_name);
        if (length > 5 && strcmp(entry->d_name + length - 5, ".json") == 0 &&
            strcmp(entry->d_name, "schema.json") != 0 && entry->d_name[0] != '.')
            names[count++] = strdup(entry->d_name);
    }
    if (dir)
        closedir(dir);
    qsort(names, (size_t)count, sizeof names[0], compare_names);

    sf_generator *generator = new_generator();
    for (int i = 0; generator && i < count; i++) {
        char path[4500];
        snprintf(path, sizeof path, "%s/%s", folder, names[i]);
        sf_error err = {0};
        sf_preset *preset = sf_preset_load(path, &err);
        CHECK_MSG(preset, "%s", err.message);
        sf_texture_set set;
        sf_texture_set_defaults(&set);
        sf_generate_stats stats = {0};
        bool ok = preset && run(generator, preset, 64, 0, &set, &stats);
        if (ok) {
            CHECK_MSG(set.textures[SF_CHANNEL_ALBEDO] && set.textures[SF_CHANNEL_HEIGHT],
                      "%s: sets no albedo or no height", names[i]);
            CHECK(stats.passes_run <= stats.nodes && stats.nodes > 0);
        }
        int valid = python ? validate(path, schema, false) : 0;
        CHECK_MSG(valid == 0, "%s does not validate against %s", path, schema);
        printf("preset %s: \"%s\", %d nodes, %s%s\n", names[i],
               preset ? sf_preset_name(preset) : "?", ok ? stats.nodes : 0,
               ok ? "generated at 64" : "FAILED",
               !python ? "" : valid == 0 ? ", valid" : ", INVALID");
        sf_preset_free(preset);
    }
    printf("shipped presets: %d in %s\n", count, folder);
    for (int i = 0; i < count; i++)
        free(names[i]);
    sf_generator_destroy(generator);
}

/* A preset's named parameters (human's skin_tone) drive its nodes: a darker
 * tone gives a darker albedo; out-of-range values and unknown names are
 * refused with what the preset has. */
static void test_parameters(void)
{
    char path[4400];
    snprintf(path, sizeof path, "%s/presets/human.json", SKINFORGE_SOURCE_DIR);
    sf_preset *preset = load(path);
    sf_generator *generator = new_generator();
    if (!preset || !generator)
        return;
    double mean[2] = {0, 0};
    const float tones[2] = {0.0f, 1.0f};
    for (int i = 0; i < 2; i++) {
        sf_error err = {0};
        CHECK_MSG(sf_preset_set_parameter(preset, "skin_tone", tones[i], &err), "%s",
                  err.message);
        sf_texture_set set;
        if (!run(generator, preset, 32, 0, &set, NULL))
            break;
        float *pixels = read_texture(set.textures[SF_CHANNEL_ALBEDO], 32);
        for (int k = 0; pixels && k < 32 * 32; k++)
            mean[i] += (pixels[4 * k] + pixels[4 * k + 1] + pixels[4 * k + 2]) / (3.0 * 32 * 32);
        free(pixels);
    }
    printf("parameters: human albedo mean at skin_tone 0: %.4f, at 1: %.4f\n", mean[0], mean[1]);
    CHECK(mean[0] > 3 * mean[1]);
    sf_error err = {0};
    CHECK(!sf_preset_set_parameter(preset, "skin_tone", 1.5f, &err));
    char expected[4600];
    snprintf(expected, sizeof expected,
             "%s: parameter skin_tone: expected a number in [0, 1], got 1.5", path);
    CHECK_MSG(strcmp(err.message, expected) == 0, "%s", err.message);
    CHECK(!sf_preset_set_parameter(preset, "tone", 0.5f, &err));
    snprintf(expected, sizeof expected, "%s: no parameter 'tone' (the preset has: skin_tone)",
             path);
    CHECK_MSG(strcmp(err.message, expected) == 0, "%s", err.message);
    sf_generator_destroy(generator);
    sf_preset_free(preset);
}

/* The image node's colour: the same linear colour written as an 8-bit
 * sRGB PNG and as a float EXR reads back as that colour from both (the PNG
 * decoded from sRGB, the EXR taken as scene-linear), within the PNG's
 * quantisation; decoding the EXR as well would give about a quarter of it. */
static void test_image_colour(void)
{
    const float linear[3] = {0.2f, 0.5f, 0.05f};
    static const char *const files[] = {"colour.png", "colour.exr"};
    for (int f = 0; f < 2; f++) {
        char image_path[4400], preset_path[4500], text[8192];
        tmp_path(files[f], image_path, sizeof image_path);
        sf_image image = {0};
        sf_error err = {0};
        bool ok = sf_image_alloc(&image, 4, 4, 3, f ? SF_PIXEL_FLOAT : SF_PIXEL_U8, &err);
        for (int i = 0; ok && i < 16 * 3; i++) {
            double v = linear[i % 3]; /* the sRGB transfer function, IEC 61966-2-1 */
            double encoded = v <= 0.0031308 ? 12.92 * v : 1.055 * pow(v, 1 / 2.4) - 0.055;
            if (f)
                ((float *)image.pixels)[i] = (float)v;
            else
                ((unsigned char *)image.pixels)[i] = (unsigned char)lround(255 * encoded);
        }
        ok = ok && sf_image_write(image_path, &image, NULL, &err);
        CHECK_MSG(ok, "%s", err.message);
        sf_image_free(&image);
        snprintf(text, sizeof text,
                 "{\"name\": \"image colour\", \"resolution\": 16,\n"
                 " \"nodes\": {\"picture\": {\"type\": \"image\", \"params\": {\"file\": \"%s\"}}},\n"
                 " \"outputs\": {\"albedo\": \"picture\"}}\n",
                 files[f]);
        snprintf(preset_path, sizeof preset_path, "%s.json", image_path);
        write_preset(preset_path, text);
        sf_preset *preset = load(preset_path);
        sf_generator *generator = new_generator();
        sf_texture_set set;
        if (preset && generator && run(generator, preset, 16, 0, &set, NULL)) {
            float *pixels = read_texture(set.textures[SF_CHANNEL_ALBEDO], 16);
            double worst = 0;
            for (int i = 0; pixels && i < 16 * 16; i++)
                for (int c = 0; c < 3; c++)
                    worst = fmax(worst, fabs(pixels[4 * i + c] - linear[c]));
            printf("image node from %s: worst difference from the linear colour %.4f\n",
                   files[f], worst);
            CHECK_MSG(pixels && worst < 0.004, "%s: worst difference %.4f", files[f], worst);
            free(pixels);
        }
        sf_generator_destroy(generator);
        sf_preset_free(preset);
    }
}

int main(void)
{
    snprintf(tmp, sizeof tmp, "%s", sf_test_tmpdir("generator"));
    sf_error err = {0};
    sf_gl_context *context = sf_gl_context_create(NULL, &err);
    if (!context)
        sf_test_skip("no GL context: %s", err.message);
    printf("GL: %s\n", sf_gl_context_description(context));
    colour = sf_colour_config_load(&err);
    CHECK_MSG(colour, "%s", err.message);

    test_preset_errors();
    char graph[4200];
    tmp_path("graph.json", graph, sizeof graph);
    write_graph(graph, 6, 1.0);
    if (colour) {
        test_determinism(graph);
        test_resolution_independence(graph);
        test_cache(graph);
        test_cache_budget(graph);
        test_cli(graph);
        test_shipped_presets(graph);
        test_parameters();
        test_image_colour();
    }
    sf_colour_config_free(colour);
    sf_gl_context_destroy(context);
    return sf_test_finish("test_generator");
}
