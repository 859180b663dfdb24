/* sf_generator: preset descriptions to skin texture sets on the GPU (the
 * thesis's future work, chapter 7). A preset (JSON, docs/presets.md) is a
 * graph of nodes (include/skinforge/sf_node.h); the generator evaluates it in
 * topological order, each node a compute pass into a float texture, and
 * binds the outputs the preset names to the channels of an sf_texture_set
 * (include/skinforge/sf_texture_set.h), which the renderer takes as it is.
 *
 * Every node's texture is cached under a hash of its type, parameters,
 * inputs' hashes, size and seed: evaluating an edited preset again re-runs
 * only the nodes downstream of the change. */
#ifndef SF_GENERATOR_H
#define SF_GENERATOR_H

#include "sf_api.h"
#include "sf_colour.h"
#include "sf_error.h"
#include "sf_mesh_maps.h"
#include "sf_node.h"
#include "sf_texture_set.h"

#include <stdint.h>

SF_API_BEGIN

typedef struct sf_preset sf_preset;

/* Reads and checks a preset: every error names the file, line and column
 * and what was expected (unknown type, cycle, missing or unknown input,
 * out-of-range value, ...). */
sf_preset *sf_preset_load(const char *path, sf_error *err);
/* One of the presets compiled into the binary ("human", "octopus": the
 * default skins), without a file: sf_preset_path gives NULL. */
sf_preset *sf_preset_load_builtin(const char *name, sf_error *err);
void sf_preset_free(sf_preset *preset);
const char *sf_preset_name(const sf_preset *preset);
int sf_preset_resolution(const sf_preset *preset); /* its default size */
uint32_t sf_preset_seed(const sf_preset *preset);
/* Sets one of the preset's named parameters (its "parameters" section, e.g.
 * human's skin_tone); the nodes it drives change with it. Errors name the
 * parameters the preset has, or the range. */
bool sf_preset_set_parameter(sf_preset *preset, const char *name, float value,
                             sf_error *err);

/* Copies the skin parameters the preset gives into set->skin / skin_set. */
void sf_preset_skin(const sf_preset *preset, sf_texture_set *set);

/* --- Editing a preset live (the preview's panel) and saving it back ------ */

/* The preset's named parameters (its "parameters" section). */
int sf_preset_parameter_count(const sf_preset *preset);
typedef struct sf_preset_parameter_info {
    const char *name;
    float value, min, max;
} sf_preset_parameter_info;
sf_preset_parameter_info sf_preset_parameter_at(const sf_preset *preset, int index);
/* Its nodes, in file order: id, type, and the parameter values (4 floats each,
 * in the type's descriptor order; colours as authored sRGB, choices and
 * integers as floats). The pointer is writable: a panel edits values in
 * place, and the next sf_generator_run re-runs only what changed. A value a
 * named parameter drives comes from that parameter (saving skips it). */
int sf_preset_node_count(const sf_preset *preset);
const char *sf_preset_node_id(const sf_preset *preset, int node);
const sf_node_type *sf_preset_node_type(const sf_preset *preset, int node);
float *sf_preset_node_values(sf_preset *preset, int node, int param);
/* Sets "NODE.PARAM" (as a script names it) from up to 4 numbers, range-checked
 * against the descriptor (integers rounded, choices by index, colours 0..1);
 * errors name the nodes or parameters that exist, and refuse a parameter a
 * named parameter drives (naming that one). */
bool sf_preset_set_node_parameter(sf_preset *preset, const char *node_dot_param,
                                  const float *values, int count, sf_error *err);
/* Gives one of the renderer's skin parameters (sf_preset_skin then reports
 * it, with its skin_set bit). */
void sf_preset_set_skin(sf_preset *preset, sf_skin_key key, const float *value);
const char *sf_preset_path(const sf_preset *preset);
/* Writes the preset back to `path` (NULL = the file it was loaded from; a
 * path that does not exist yet starts as a copy of that file): reads that
 * file as it is now, loads it, and changes in its text only the
 * values that differ from `preset` (node parameters, named parameters'
 * "value", skin values); every other byte (order, formatting, indentation,
 * other keys, descriptions) stays as it was. A value the file did not have
 * is inserted into its object (creating "params" or "skin" if needed),
 * following the indentation of the neighbouring members. The write is
 * atomic (sf_file.h), and the result is loaded again to check it before the
 * rename (a value the loader refuses, such as a negative skin value, fails
 * the save); on any error the file is untouched, and a preset the file
 * already matches is not written at all. Files of a preset whose node ids
 * or types (or parameter names) changed on disk are refused with a
 * message. */
bool sf_preset_save(const sf_preset *preset, const char *path, sf_error *err);

typedef struct sf_generator sf_generator;

/* Needs a current GL 4.5 context. The colour config decodes sRGB colour
 * parameters and image files. */
sf_generator *sf_generator_create(const sf_colour_config *colour, sf_error *err);
void sf_generator_destroy(sf_generator *generator);

/* The generator keeps every node's texture of the last run, so that an edit
 * re-runs only the nodes downstream of it, within a budget for the nodes
 * that are not outputs (an output is the set's texture and always stays):
 * once a node's last consumer has run and the kept ones would exceed the
 * budget, its texture goes (upstream nodes, which every downstream edit
 * needs, are kept first). The default, 2 GiB, keeps every intermediate of
 * a shipped preset up to 2048 (octopus: 21 of 43 MiB each, mipmaps
 * included), 11 of them at 4096 (171 MiB each); at 16384 a node's texture
 * alone is 2.7 GiB, and none is kept. */
enum { SF_GENERATE_DEFAULT_CACHE_MIB = 2048 };

typedef struct sf_generate_desc {
    int size;          /* texels per side; 0 = the preset's resolution */
    uint32_t seed;     /* 0 = the preset's seed */
    int cache_mib;     /* intermediates kept, MiB; 0 = the default, < 0 = none */
    const sf_mesh_maps *mesh_maps; /* the model's bakes the mesh_* nodes read;
                                    * NULL = no model: they give their constants */
} sf_generate_desc;

typedef struct sf_generate_stats {
    int nodes;         /* in the graph */
    int passes_run;    /* nodes evaluated this time (the rest came from the cache) */
    double gpu_ms;     /* GL timer query over the passes run */
    double kept_mib;   /* node textures the generator holds after the run, outputs too */
    char note[4400];   /* "" or one line for the user, naming the preset: it
                        * reads a model's bakes and was given none */
} sf_generate_stats;

/* Whether the maps the preset's outputs need read a model's bakes (a
 * mesh_* node): then a caller with a model bakes it (sf_mesh_bake) and
 * passes the maps in sf_generate_desc.mesh_maps. */
bool sf_preset_uses_mesh_maps(const sf_preset *preset);

/* Evaluates the preset into *set: the channels its outputs name (textures
 * owned by the generator, valid until the next run or destroy;
 * set->owns_textures = 0) and the skin parameters it gives. On an error
 * the set is left as it was, so the last good skin stays in use. */
bool sf_generator_run(sf_generator *generator, const sf_preset *preset,
                      const sf_generate_desc *desc, sf_texture_set *set,
                      sf_generate_stats *stats, sf_error *err);

/* One node on its own (tests): `params` holds each parameter of the type as
 * 4 floats in descriptor order (choices and integers as floats), inputs are
 * GL textures (0 = not connected). Returns a new RGBA16F texture the caller
 * deletes, or 0 with err. */
unsigned sf_generator_evaluate_node(sf_generator *generator, const sf_node_type *type,
                                    const float params[][4], const unsigned *inputs,
                                    int size, uint32_t seed, sf_error *err);

SF_API_END
#endif
