/* curvature: a cavity map from the Laplacian of a height map
 * (shaders/node_curvature.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_curvature = {
    .name = "curvature",
    .shader = "node_curvature.glsl",
    .description = "Cavity map from the height's Laplacian: 0.5 where flat, lower in "
                   "cavities, higher on ridges",
    .inputs = {{"height", false}},
    .params = {
        {"radius", SF_PARAM_NUMBER, 0, 0.05f, {0.005f}, NULL,
         "Distance of the neighbour samples in UV units (the feature size)"},
        {"strength", SF_PARAM_NUMBER, 0, 64, {4}, NULL,
         "Gain on the height difference to the neighbours' mean"},
    },
};
