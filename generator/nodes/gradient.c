/* gradient: a linear ramp between two colours (e.g. darker toward a limb's
 * underside). Not tileable by nature. */
#include "sf_node.h"

const sf_node_type sf_node_gradient = {
    .name = "gradient",
    .shader = "node_gradient.glsl",
    .description = "A linear ramp from colour_a to colour_b across the UV square.",
    .params = {
        {.name = "colour_a", .kind = SF_PARAM_COLOUR, .min = 0.0f, .max = 1.0f,
         .default_value = {0.0f, 0.0f, 0.0f},
         .description = "The colour at the start of the ramp (sRGB)"},
        {.name = "colour_b", .kind = SF_PARAM_COLOUR, .min = 0.0f, .max = 1.0f,
         .default_value = {1.0f, 1.0f, 1.0f},
         .description = "The colour at the end of the ramp (sRGB)"},
        {.name = "angle", .kind = SF_PARAM_NUMBER, .min = -360.0f, .max = 360.0f,
         .default_value = {0.0f},
         .description = "Direction the ramp rises in, degrees from +u toward +v"},
        {.name = "offset", .kind = SF_PARAM_NUMBER, .min = -1.0f, .max = 1.0f,
         .default_value = {0.0f},
         .description = "Shifts the ramp along its direction, in ramp lengths"},
    },
};
