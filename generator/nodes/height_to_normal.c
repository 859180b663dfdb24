/* height_to_normal: a tangent-space normal map from a height map, matching
 * the renderer's bump mapping (shaders/node_height_to_normal.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_height_to_normal = {
    .name = "height_to_normal",
    .shader = "node_height_to_normal.glsl",
    .description = "Tangent-space normal map (OpenGL, +Y = +v) of the height's red "
                   "channel, encoded n * 0.5 + 0.5",
    .inputs = {{"height", false}},
    .params = {
        {"strength", SF_PARAM_NUMBER, 0, 16, {1}, NULL,
         "Slope scale; 1 matches bump mapping the same height at bumpiness 1"},
    },
};
