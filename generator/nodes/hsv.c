/* hsv: hue shift and saturation and value multipliers (shaders/node_hsv.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_hsv = {
    .name = "hsv",
    .shader = "node_hsv.glsl",
    .description = "Shifts the hue and scales the saturation and value of the input",
    .inputs = {{"in", false}},
    .params = {
        {"hue_shift", SF_PARAM_NUMBER, -360, 360, {0}, NULL,
         "Hue rotation in degrees (360: none)"},
        {"saturation", SF_PARAM_NUMBER, 0, 4, {1}, NULL,
         "Saturation multiplier (the result is kept at most 1)"},
        {"value", SF_PARAM_NUMBER, 0, 4, {1}, NULL, "Value (brightest channel) multiplier"},
    },
};
