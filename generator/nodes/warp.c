/* warp: domain distortion by a warp field (shaders/node_warp.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_warp = {
    .name = "warp",
    .shader = "node_warp.glsl",
    .description = "Samples the input displaced by the red and green channels of by "
                   "(0.5: no displacement)",
    .inputs = {{"in", false}, {"by", false}},
    .params = {
        {"strength", SF_PARAM_NUMBER, 0, 0.25f, {0.02f}, NULL,
         "Displacement in UV units where by's channel is 0 or 1"},
    },
};
