/* A parsed preset (generator/preset.c), as the evaluator (generator.c)
 * walks it. Private to generator/. */
#ifndef SF_PRESET_INTERNAL_H
#define SF_PRESET_INTERNAL_H

#include "sf_generator.h"
#include "sf_json.h"

enum { SF_PRESET_MAX_NODES = 128, SF_PRESET_MAX_PARAMETERS = 16, SF_PARAMETER_MAX_TARGETS = 8 };

typedef struct sf_preset_node {
    char id[64];
    const sf_node_type *type;
    float params[SF_NODE_MAX_PARAMS][4];   /* as authored: colours still sRGB */
    char file[4096];                       /* the SF_PARAM_FILE value, resolved */
    int inputs[SF_NODE_MAX_INPUTS];        /* node index, -1 = not connected */
} sf_preset_node;

/* A named control of the preset (human's skin tone): one number that
 * drives parameters of some nodes. */
typedef struct sf_preset_parameter {
    char name[64];
    float value, min, max;
    int target_count;
    struct { int node, param; } targets[SF_PARAMETER_MAX_TARGETS];
} sf_preset_parameter;

struct sf_preset {
    char path[4096];                       /* built in: "presets/NAME.json (built in)" */
    bool builtin;                          /* no file to reload or save into */
    char name[128];
    int resolution;
    uint32_t seed;
    float skin[SF_SKIN_KEY_COUNT][3];
    unsigned skin_set;
    sf_diffusion_profile profile;          /* count 0: none given */
    int shading;                           /* sf_shading, or -1: none given */
    sf_preset_node nodes[SF_PRESET_MAX_NODES];
    int node_count;
    int order[SF_PRESET_MAX_NODES];        /* topological: inputs first */
    int outputs[SF_CHANNEL_COUNT];         /* node index, -1 = the channel's constant */
    sf_preset_parameter parameters[SF_PRESET_MAX_PARAMETERS];
    int parameter_count;
};

/* A preset from a parsed document (doc->path names its file): what
 * sf_preset_load and the saver (preset_save.c) both read through. */
sf_preset *sf_preset_from_doc(const sf_json_doc *doc, sf_error *err);

/* How many of a parameter's 4 floats are its value: 3 for a colour, 2 for
 * a vector2, 1 otherwise. */
int sf_param_components(const sf_node_param *param);

/* The index of the named parameter that drives parameter `param` of node
 * `node`, or -1. */
int sf_preset_driver(const sf_preset *preset, int node, int param);

#endif
