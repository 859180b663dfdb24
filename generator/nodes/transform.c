/* transform: scale, rotation, offset and tiling of the input
 * (shaders/node_transform.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_transform = {
    .name = "transform",
    .shader = "node_transform.glsl",
    .description = "Scales and rotates the input about its centre, moves it, and repeats "
                   "it tile_count times across UV",
    .inputs = {{"in", false}},
    .params = {
        {"scale", SF_PARAM_VECTOR2, 0.05f, 20, {1, 1}, NULL,
         "Size of the image in u and v (2: twice as large)"},
        {"offset", SF_PARAM_VECTOR2, -1, 1, {0, 0}, NULL, "Movement in UV units of one tile"},
        {"rotation", SF_PARAM_NUMBER, -360, 360, {0}, NULL,
         "Counter-clockwise rotation in degrees about the centre"},
        {"tile_count", SF_PARAM_INTEGER, 1, 64, {1}, NULL,
         "How many times the image repeats across UV, in u and in v"},
    },
};
