/* Evaluating presets on the GPU: each node a compute pass into an RGBA16F
 * texture, in topological order, cached under a hash of everything that
 * determines its pixels. */
#include "preset_internal.h"
#include "sf_gl_compute.h"
#include "sf_gl_program.h"
#include "sf_gpu_limits.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

enum { MAX_CACHED = 256, MAX_TYPES = 64 };

typedef struct cached_texture {
    uint64_t hash;
    GLuint texture;
    bool used;      /* kept by the last run; the rest are freed after it */
} cached_texture;

struct sf_generator {
    const sf_colour_config *colour;
    GLuint programs[MAX_TYPES];   /* by registry index, compiled when first needed */
    cached_texture cache[MAX_CACHED];
    GLuint timer;
};

static uint64_t fnv(uint64_t hash, const void *data, size_t size)
{
    const unsigned char *bytes = data;
    for (size_t i = 0; i < size; i++)
        hash = (hash ^ bytes[i]) * 0x100000001b3ull;
    return hash;
}

sf_generator *sf_generator_create(const sf_colour_config *colour, sf_error *err)
{
    sf_generator *generator = calloc(1, sizeof *generator);
    if (!generator)
        return sf_error_set(err, "out of memory"), NULL;
    generator->colour = colour;
    glCreateQueries(GL_TIME_ELAPSED, 1, &generator->timer);
    return generator;
}

void sf_generator_destroy(sf_generator *generator)
{
    if (!generator)
        return;
    for (int i = 0; i < MAX_TYPES; i++)
        glDeleteProgram(generator->programs[i]);
    for (int i = 0; i < MAX_CACHED; i++)
        glDeleteTextures(1, &generator->cache[i].texture);
    glDeleteQueries(1, &generator->timer);
    free(generator);
}

static int type_index(const sf_node_type *type)
{
    for (int i = 0; i < sf_node_type_count(); i++)
        if (sf_node_type_at(i) == type)
            return i;
    return -1;
}

static GLuint program_for(sf_generator *generator, const sf_node_type *type, sf_error *err)
{
    int index = type_index(type);
    if (index < 0 || index >= MAX_TYPES)
        return sf_error_set(err, "node type %s is not registered", type->name), 0;
    if (!generator->programs[index])
        generator->programs[index] = sf_gl_program_compute(type->shader, NULL, err);
    return generator->programs[index];
}

static GLuint new_texture(int size)
{
    /* Patterns tile: sampling past an edge wraps, as the UV layout does. */
    return sf_gl_texture_2d(GL_RGBA16F, size, size, sf_gpu_mip_levels(size, size), GL_LINEAR,
                            GL_REPEAT);
}

/* Sets the node's parameters as uniforms of the same names (sf_node.h);
 * colours are authored in sRGB and decoded to scene-linear here. */
static bool set_params(const sf_generator *generator, GLuint program, const sf_node_type *type,
                       const float params[][4], sf_error *err)
{
    for (int i = 0; i < SF_NODE_MAX_PARAMS && type->params[i].name; i++) {
        const sf_node_param *param = &type->params[i];
        GLint location = glGetUniformLocation(program, param->name);
        const float *value = params[i];
        switch (param->kind) {
        case SF_PARAM_NUMBER:
            glProgramUniform1f(program, location, value[0]);
            break;
        case SF_PARAM_INTEGER:
        case SF_PARAM_CHOICE:
            glProgramUniform1i(program, location, (int)value[0]);
            break;
        case SF_PARAM_VECTOR2:
            glProgramUniform2fv(program, location, 1, value);
            break;
        case SF_PARAM_COLOUR: {
            float linear[3] = {value[0], value[1], value[2]};
            sf_image pixel = {1, 1, 3, SF_PIXEL_FLOAT, linear};
            if (!sf_colour_to_scene_linear(generator->colour, NULL, &pixel, err))
                return false;
            glProgramUniform3fv(program, location, 1, linear);
            break;
        }
        case SF_PARAM_FILE:
            break; /* the image is bound as input_image */
        }
    }
    return true;
}

/* One pass: binds inputs (units 8 on), an image node's image (unit 8) or a
 * mesh node's bakes (units 8 and 9), parameters and the output image. */
static bool run_node(sf_generator *generator, const sf_node_type *type, const float params[][4],
                     const GLuint *inputs, GLuint image, const sf_mesh_maps *mesh_maps,
                     int size, uint32_t seed, GLuint target, sf_error *err)
{
    GLuint program = program_for(generator, type, err);
    if (!program || !set_params(generator, program, type, params, err))
        return false;
    glUseProgram(program);
    glProgramUniform1i(program, glGetUniformLocation(program, "node_size"), size);
    glProgramUniform1ui(program, glGetUniformLocation(program, "node_seed"), seed);
    int unit = 8;
    for (int i = 0; i < SF_NODE_MAX_INPUTS && type->inputs[i].name; i++, unit++) {
        char name[96];
        snprintf(name, sizeof name, "has_input_%s", type->inputs[i].name);
        glProgramUniform1i(program, glGetUniformLocation(program, name), inputs[i] != 0);
        glBindTextureUnit((GLuint)unit, inputs[i]);
    }
    if (image)
        glBindTextureUnit(8, image);
    if (type->mesh_map) {
        bool baked = mesh_maps && mesh_maps->size;
        glProgramUniform1i(program, glGetUniformLocation(program, "has_mesh_maps"), baked);
        glBindTextureUnit(8, baked ? mesh_maps->occlusion : 0);
        glBindTextureUnit(9, baked ? mesh_maps->surface : 0);
    }
    glBindImageTexture(0, target, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA16F);
    sf_gl_dispatch_2d(size, size, 0);
    return true;
}

unsigned sf_generator_evaluate_node(sf_generator *generator, const sf_node_type *type,
                                    const float params[][4], const unsigned *inputs, int size,
                                    uint32_t seed, sf_error *err)
{
    GLuint no_inputs[SF_NODE_MAX_INPUTS] = {0};
    GLuint target = new_texture(size);
    if (!run_node(generator, type, params, inputs ? inputs : no_inputs, 0, NULL, size, seed,
                  target, err)) {
        glDeleteTextures(1, &target);
        return 0;
    }
    return target;
}

/* A node texture no later node of the run reads: kept while the budget
 * allows. One made by this run goes at once (lowering the run's peak); one
 * from an earlier run only after the run succeeds (its `used` cleared), as
 * it may be in the set still on screen. */
static void keep_or_release(cached_texture *entry, bool made_now, double bytes, double budget,
                            double *kept)
{
    if (*kept + bytes <= budget) {
        *kept += bytes;
        return;
    }
    entry->used = false;
    if (made_now) {
        glDeleteTextures(1, &entry->texture);
        entry->texture = 0;
    }
}

static cached_texture *find_cached(sf_generator *generator, uint64_t hash)
{
    for (int i = 0; i < MAX_CACHED; i++)
        if (generator->cache[i].texture && generator->cache[i].hash == hash)
            return &generator->cache[i];
    return NULL;
}

static cached_texture *free_slot(sf_generator *generator)
{
    for (int i = 0; i < MAX_CACHED; i++)
        if (!generator->cache[i].texture)
            return &generator->cache[i];
    return NULL;
}

/* The most node textures the run holds at once, with no cache to keep
 * more: it makes each node that runs in order, and frees one as the last
 * node reading it runs (or at once when none does), as sf_generator_run's
 * loop does through keep_or_release. Textures cached from an earlier run
 * are held already. */
static int peak_node_textures(const sf_preset *preset, const bool *runs, const int *last_read)
{
    int last[SF_PRESET_MAX_NODES];
    memcpy(last, last_read, sizeof(int) * (size_t)preset->node_count);
    int held = 0, peak = 0;
    for (int k = 0; k < preset->node_count; k++) {
        int index = preset->order[k];
        if (!runs[index])
            continue;
        peak = ++held > peak ? held : peak;
        for (int i = 0; i < SF_NODE_MAX_INPUTS; i++) {
            int input = preset->nodes[index].inputs[i];
            if (input >= 0 && last[input] == k) {
                last[input] = -2;
                held -= runs[input];
            }
        }
        held -= last[index] == -1;
    }
    return peak;
}

/* Everything that decides a node's pixels: its type, parameters, image
 * file (path and modification time), the model's bakes when it reads them
 * (their key; 0 without a model), inputs, size and seed. */
static uint64_t node_hash(const sf_preset_node *node, uint64_t mesh_maps_key,
                          const uint64_t *input_hashes, int size, uint32_t seed)
{
    uint64_t hash = fnv(0xcbf29ce484222325ull, node->type->name, strlen(node->type->name));
    hash = fnv(hash, node->params, sizeof node->params);
    if (node->type->mesh_map)
        hash = fnv(hash, &mesh_maps_key, sizeof mesh_maps_key);
    if (node->file[0]) {
        struct stat info;
        hash = fnv(hash, node->file, strlen(node->file));
        /* A file rewritten within the same second must still count as new. */
        if (stat(node->file, &info) == 0) {
            hash = fnv(hash, &info.st_mtim, sizeof info.st_mtim);
            hash = fnv(hash, &info.st_size, sizeof info.st_size);
        }
    }
    hash = fnv(hash, input_hashes, sizeof(uint64_t) * SF_NODE_MAX_INPUTS);
    hash = fnv(hash, &size, sizeof size);
    return fnv(hash, &seed, sizeof seed);
}

/* Marks the nodes the preset's outputs depend on. */
static void mark_reachable(const sf_preset *preset, bool reachable[SF_PRESET_MAX_NODES])
{
    memset(reachable, 0, sizeof(bool) * SF_PRESET_MAX_NODES);
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (preset->outputs[c] >= 0)
            reachable[preset->outputs[c]] = true;
    for (int k = preset->node_count - 1; k >= 0; k--) {
        int index = preset->order[k];
        for (int i = 0; reachable[index] && i < SF_NODE_MAX_INPUTS; i++)
            if (preset->nodes[index].inputs[i] >= 0)
                reachable[preset->nodes[index].inputs[i]] = true;
    }
}

/* The mesh_* types the outputs depend on, as "mesh_ao and mesh_curvature"
 * into out; how many. */
static int mesh_types_used(const sf_preset *preset, char *out, size_t size)
{
    bool reachable[SF_PRESET_MAX_NODES];
    mark_reachable(preset, reachable);
    const sf_node_type *used[SF_PRESET_MAX_NODES];
    int count = 0;
    for (int n = 0; n < preset->node_count; n++) {
        const sf_node_type *type = preset->nodes[n].type;
        bool seen = false;
        for (int i = 0; i < count; i++)
            seen |= used[i] == type;
        if (reachable[n] && type->mesh_map && !seen)
            used[count++] = type;
    }
    if (out && size)
        out[0] = '\0';
    for (int i = 0; out && i < count; i++) {
        size_t length = strlen(out);
        snprintf(out + length, size - length, "%s%s",
                 i == 0 ? "" : i == count - 1 ? " and " : ", ", used[i]->name);
    }
    return count;
}

bool sf_preset_uses_mesh_maps(const sf_preset *preset)
{
    return mesh_types_used(preset, NULL, 0) > 0;
}

bool sf_generator_run(sf_generator *generator, const sf_preset *preset,
                      const sf_generate_desc *desc, sf_texture_set *set,
                      sf_generate_stats *stats, sf_error *err)
{
    int size = desc && desc->size ? desc->size : preset->resolution;
    uint32_t seed = desc && desc->seed ? desc->seed : preset->seed;
    if (size < 16)
        return sf_error_set(err, "%s: size %d: expected 16 or more", preset->path, size);
    sf_gpu_limits limits = sf_gpu_limits_query();
    if (!sf_gpu_limits_check(&limits, &(sf_gpu_need){"a node texture", size, size, 0, 0},
                             err))
        return sf_error_prefix(err, "%s", preset->path);
    sf_generate_stats counted = {.nodes = preset->node_count};
    const sf_mesh_maps *mesh_maps = desc && desc->mesh_maps && desc->mesh_maps->size
                                        ? desc->mesh_maps
                                        : NULL;
    char mesh_types[128];
    int mesh_type_count = mesh_types_used(preset, mesh_types, sizeof mesh_types);
    if (mesh_type_count && !mesh_maps)
        snprintf(counted.note, sizeof counted.note,
                 "%s: no model to bake, so %s read%s as an open, thick, flat surface (AO 1, "
                 "thickness 1, curvature 0.5)",
                 preset->path, mesh_types, mesh_type_count == 1 ? "s" : "");
    for (int i = 0; i < MAX_CACHED; i++)
        generator->cache[i].used = false;

    /* Programs first: a driver that compiles on first use would otherwise
     * put compile stalls into the GPU time. */
    for (int k = 0; k < preset->node_count; k++)
        if (!program_for(generator, preset->nodes[k].type, err))
            return sf_error_prefix(err, "%s: node \"%s\"", preset->path, preset->nodes[k].id);
    /* What each node's texture would be, known before anything runs: its
     * hash, and the cached texture with that hash. */
    uint64_t hashes[SF_PRESET_MAX_NODES];
    uint32_t node_seeds[SF_PRESET_MAX_NODES];
    cached_texture *entries[SF_PRESET_MAX_NODES];
    for (int k = 0; k < preset->node_count; k++) {
        int index = preset->order[k];
        const sf_preset_node *node = &preset->nodes[index];
        uint64_t input_hashes[SF_NODE_MAX_INPUTS] = {0};
        for (int i = 0; i < SF_NODE_MAX_INPUTS; i++)
            if (node->inputs[i] >= 0)
                input_hashes[i] = hashes[node->inputs[i]];
        /* Each node draws its own random stream: the seed mixed with its id. */
        node_seeds[index] = (uint32_t)fnv(seed * 0x9E3779B9ull, node->id, strlen(node->id));
        hashes[index] = node_hash(node, mesh_maps ? mesh_maps->key : 0, input_hashes, size,
                                  node_seeds[index]);
        entries[index] = find_cached(generator, hashes[index]);
    }
    /* Which nodes run: the outputs that are not cached, and, from the last
     * node back, the uncached inputs of every node that runs (a cached
     * node's inputs need not exist at all); and the order position of the
     * last node that reads each one (-1: none; outputs: never done with). */
    bool runs[SF_PRESET_MAX_NODES] = {0}, needed[SF_PRESET_MAX_NODES] = {0};
    int last_read[SF_PRESET_MAX_NODES];
    for (int n = 0; n < preset->node_count; n++)
        last_read[n] = -1;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (preset->outputs[c] >= 0) {
            needed[preset->outputs[c]] = true;
            last_read[preset->outputs[c]] = preset->node_count;
        }
    for (int k = preset->node_count - 1; k >= 0; k--) {
        int index = preset->order[k];
        runs[index] = needed[index] && !entries[index];
        for (int i = 0; runs[index] && i < SF_NODE_MAX_INPUTS; i++) {
            int input = preset->nodes[index].inputs[i];
            if (input < 0)
                continue;
            needed[input] = true;
            if (last_read[input] == -1) /* going back, the first reader is the last */
                last_read[input] = k;
        }
    }
    double node_bytes =
        sf_gpu_texture_bytes(GL_RGBA16F, size, size, sf_gpu_mip_levels(size, size));
    int at_once = peak_node_textures(preset, runs, last_read);
    char what[96];
    snprintf(what, sizeof what, "generating %d node texture%s of %dx%d at once", at_once,
             at_once == 1 ? "" : "s", size, size);
    if (!sf_gpu_limits_check(&limits, &(sf_gpu_need){what, 0, 0, at_once * node_bytes, 0},
                             err))
        return sf_error_prefix(err, "%s", preset->path);
    int cache_mib = desc && desc->cache_mib ? desc->cache_mib : SF_GENERATE_DEFAULT_CACHE_MIB;
    double budget = cache_mib > 0 ? cache_mib * 1048576.0 : 0, kept = 0;

    GLuint textures[SF_PRESET_MAX_NODES] = {0};
    glBeginQuery(GL_TIME_ELAPSED, generator->timer);
    bool ok = true;
    for (int k = 0; ok && k < preset->node_count; k++) {
        int index = preset->order[k];
        const sf_preset_node *node = &preset->nodes[index];
        if (runs[index]) {
            cached_texture *made = free_slot(generator);
            if (!made) {
                ok = sf_error_set(err, "%s: more than %d node textures", preset->path,
                                  MAX_CACHED);
                break;
            }
            GLuint inputs[SF_NODE_MAX_INPUTS] = {0};
            for (int i = 0; i < SF_NODE_MAX_INPUTS; i++)
                if (node->inputs[i] >= 0)
                    inputs[i] = textures[node->inputs[i]];
            /* The image node's source: colour images to scene-linear
             * (sf_texture_load_image), grey ones (masks, heights) taken as
             * data. */
            GLuint image = node->file[0] ? sf_texture_load_image(node->file, generator->colour,
                                                                 SF_DECODE_COLOUR_IF_RGB, err)
                                         : 0;
            made->texture = new_texture(size);
            made->hash = hashes[index];
            ok = (!node->file[0] || image) &&
                 run_node(generator, node->type, node->params, inputs, image, mesh_maps,
                          size, node_seeds[index], made->texture, err);
            glDeleteTextures(1, &image);
            if (!ok) {
                glDeleteTextures(1, &made->texture);
                made->texture = 0;
                sf_error_prefix(err, "%s: node \"%s\"", preset->path, node->id);
                break;
            }
            counted.passes_run++;
            entries[index] = made;
        } else if (!entries[index]) {
            continue; /* not needed, not cached */
        }
        entries[index]->used = true;
        textures[index] = entries[index]->texture;
        /* The inputs this node was the last to read, and the node itself
         * when no node that runs reads it, are done with. */
        for (int i = 0; runs[index] && i < SF_NODE_MAX_INPUTS; i++) {
            int input = node->inputs[i];
            if (input >= 0 && last_read[input] == k) {
                last_read[input] = -2; /* an input read twice is done once */
                keep_or_release(entries[input], runs[input], node_bytes, budget, &kept);
            }
        }
        if (last_read[index] == -1)
            keep_or_release(entries[index], runs[index], node_bytes, budget, &kept);
    }
    glEndQuery(GL_TIME_ELAPSED);
    /* A failed run frees nothing: the last good set may still be on screen. */
    if (!ok)
        return false;
    /* What this run did not use is no longer reachable. */
    for (int i = 0; i < MAX_CACHED; i++)
        if (!generator->cache[i].used && generator->cache[i].texture) {
            glDeleteTextures(1, &generator->cache[i].texture);
            generator->cache[i].texture = 0;
        }
    GLuint64 elapsed = 0;
    glGetQueryObjectui64v(generator->timer, GL_QUERY_RESULT, &elapsed);
    counted.gpu_ms = (double)elapsed * 1e-6;
    for (int i = 0; i < MAX_CACHED; i++)
        counted.kept_mib += generator->cache[i].texture ? node_bytes / 1048576.0 : 0;

    sf_texture_set result;
    sf_texture_set_defaults(&result);
    result.owns_textures = 0;
    for (int c = 0; c < SF_CHANNEL_COUNT; c++)
        if (preset->outputs[c] >= 0) {
            result.textures[c] = textures[preset->outputs[c]];
            glGenerateTextureMipmap(result.textures[c]); /* the renderer filters them */
        }
    sf_preset_skin(preset, &result);
    *set = result;
    if (stats)
        *stats = counted;
    return true;
}
