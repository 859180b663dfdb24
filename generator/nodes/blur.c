/* blur: a wrapping Gaussian blur in UV units (shaders/node_blur.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_blur = {
    .name = "blur",
    .shader = "node_blur.glsl",
    .description = "Gaussian blur (sigma = radius / 3) that wraps around, keeping tiling",
    .inputs = {{"in", false}},
    .params = {
        {"radius", SF_PARAM_NUMBER, 0, 0.05f, {0.005f}, NULL,
         "Where the kernel ends (three sigma), in UV units"},
    },
};
