/* wrinkles: fine parallel creases (knuckles, elephant and lizard skin). */
#include "sf_node.h"

const sf_node_type sf_node_wrinkles = {
    .name = "wrinkles",
    .shader = "node_wrinkles.glsl",
    .description = "Tileable anisotropic ridged noise: sharp creases running along a direction, in [0, 1].",
    .params = {
        {.name = "angle", .kind = SF_PARAM_NUMBER, .min = -360.0f, .max = 360.0f,
         .default_value = {0.0f},
         .description = "Direction the creases run in, degrees from +u toward +v"},
        {.name = "scale", .kind = SF_PARAM_NUMBER, .min = 1.0f, .max = 256.0f,
         .default_value = {24.0f},
         .description = "Creases per UV across the direction (first octave)"},
        {.name = "anisotropy", .kind = SF_PARAM_NUMBER, .min = 1.0f, .max = 16.0f,
         .default_value = {4.0f},
         .description = "How many times longer a crease is than the spacing between creases"},
        {.name = "octaves", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 6.0f,
         .default_value = {3.0f},
         .description = "Octaves of finer creases, each twice as dense and half as strong"},
    },
};
