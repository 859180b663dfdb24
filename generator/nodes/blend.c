/* blend: two inputs combined by a blend mode, faded in by opacity and an
 * optional mask (shaders/node_blend.glsl defines each mode exactly). */
#include "sf_node.h"

#include <stddef.h>

static const char *const modes[] = {
    "mix", "multiply", "screen", "overlay", "add", "subtract", "min", "max",
    "height_blend", NULL,
};

const sf_node_type sf_node_blend = {
    .name = "blend",
    .shader = "node_blend.glsl",
    .description = "Combines a (the base) and b (the layer) by a blend mode, "
                   "faded in by opacity times the mask's red channel",
    .inputs = {{"a", false}, {"b", false}, {"mask", true}},
    .params = {
        {"mode", SF_PARAM_CHOICE, 0, 8, {0}, modes,
         "How b combines with a: mix, multiply, screen, overlay, add, subtract, "
         "min, max or height_blend"},
        {"opacity", SF_PARAM_NUMBER, 0, 1, {1}, NULL,
         "How much of the blended result replaces a (times the mask)"},
        {"contrast", SF_PARAM_NUMBER, 0, 1, {0.5f}, NULL,
         "height_blend only: sharpness of the edge where b's height crosses a's "
         "(1: hard)"},
    },
};
