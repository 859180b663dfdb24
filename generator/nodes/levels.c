/* levels: Photoshop-style input and output levels with a midtone gamma,
 * the same for each of r, g and b (shaders/node_levels.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_levels = {
    .name = "levels",
    .shader = "node_levels.glsl",
    .description = "Remaps [in_low, in_high] to [out_low, out_high] per rgb channel, "
                   "with a midtone gamma",
    .inputs = {{"in", false}},
    .params = {
        {"in_low", SF_PARAM_NUMBER, 0, 1, {0}, NULL,
         "Input value that becomes out_low (below it: clamped)"},
        {"in_high", SF_PARAM_NUMBER, 0, 1, {1}, NULL,
         "Input value that becomes out_high (above it: clamped)"},
        {"gamma", SF_PARAM_NUMBER, 0.1f, 10, {1}, NULL,
         "Midtone gamma: above 1 brightens, below 1 darkens"},
        {"out_low", SF_PARAM_NUMBER, 0, 1, {0}, NULL, "Output value for in_low and below"},
        {"out_high", SF_PARAM_NUMBER, 0, 1, {1}, NULL, "Output value for in_high and above"},
    },
};
