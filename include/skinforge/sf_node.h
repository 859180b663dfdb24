/* sf_node: one node type of the generator's graph. Each type is one C
 * descriptor (generator/nodes/NAME.c: `const sf_node_type sf_node_NAME`)
 * and one compute shader (shaders/node_NAME.glsl); CMake gathers the
 * descriptors into the registry (cmake/node_registry.cmake), so adding a
 * node touches nothing else.
 *
 * The shader contract (shaders/node_common.glsl): the shader defines
 * `vec4 evaluate(vec2 uv)`, returning the node's RGBA at a UV point in
 * [0,1]^2 (colour scene-linear, scalar maps as grey in rgb, alpha 1 unless
 * it means something). Patterns are defined in UV units, so a node looks the
 * same at any resolution. Each parameter is a uniform of the same name
 * (number: float, integer and choice: int, colour: vec3 scene-linear,
 * vector2: vec2); inputs are `sampler2D input_NAME` with `bool
 * has_input_NAME`; `node_seed` (uint) and `node_size` (int, texels per
 * side) are always there. */
#ifndef SF_NODE_H
#define SF_NODE_H

#include "sf_api.h"

#include <stdbool.h>

enum { SF_NODE_MAX_INPUTS = 4, SF_NODE_MAX_PARAMS = 12 };

typedef enum sf_param_kind {
    SF_PARAM_NUMBER = 1,  /* float in [min, max] */
    SF_PARAM_INTEGER,     /* whole number in [min, max] */
    SF_PARAM_COLOUR,      /* [r, g, b] authored in sRGB, 0..1; the shader gets linear */
    SF_PARAM_VECTOR2,     /* [x, y], each in [min, max] */
    SF_PARAM_CHOICE,      /* one of `choices`; the shader gets its index */
    SF_PARAM_FILE,        /* an image file (the image node); relative to the preset */
} sf_param_kind;

typedef struct sf_node_param {
    const char *name;
    sf_param_kind kind;
    float min, max;
    float default_value[4];
    const char *const *choices;    /* SF_PARAM_CHOICE: NULL-terminated */
    const char *description;
} sf_node_param;

typedef struct sf_node_input {
    const char *name;
    bool optional;                 /* e.g. a blend's mask */
} sf_node_input;

/* Which of a model's bakes (include/skinforge/sf_mesh_maps.h) a node reads. The
 * framework gives such a node's shader both bake textures, `mesh_occlusion`
 * (unit 8) and `mesh_surface` (unit 9), and `bool has_mesh_maps`, false
 * when there is no model: the node then gives its documented constant
 * (shaders/node_mesh_maps.glsl). Its cache key includes the bakes' key, so it
 * runs again when the model changes and other nodes stay cached. */
typedef enum sf_node_mesh_map {
    SF_NODE_MESH_NONE,
    SF_NODE_MESH_AO,
    SF_NODE_MESH_THICKNESS,
    SF_NODE_MESH_CURVATURE,
} sf_node_mesh_map;

typedef struct sf_node_type {
    const char *name;              /* as presets name it: "worley" */
    const char *shader;            /* "node_worley.glsl" */
    const char *description;
    sf_node_input inputs[SF_NODE_MAX_INPUTS];     /* name NULL ends the list */
    sf_node_param params[SF_NODE_MAX_PARAMS];     /* name NULL ends the list */
    sf_node_mesh_map mesh_map;                    /* the bake it reads, or none */
} sf_node_type;

SF_API_BEGIN

/* The registry: every node type built in. */
int sf_node_type_count(void);
const sf_node_type *sf_node_type_at(int index);
const sf_node_type *sf_node_type_find(const char *name);

SF_API_END

#endif
