/* solid: one colour everywhere (a base albedo, a constant height). */
#include "sf_node.h"

const sf_node_type sf_node_solid = {
    .name = "solid",
    .shader = "node_solid.glsl",
    .description = "One colour over the whole texture.",
    .params = {
        {.name = "colour", .kind = SF_PARAM_COLOUR, .min = 0.0f, .max = 1.0f,
         .default_value = {0.8f, 0.6f, 0.5f},
         .description = "The colour (sRGB); grey for scalar maps"},
    },
};
