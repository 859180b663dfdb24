/* mesh_curvature: the model's baked mean curvature (include/skinforge/sf_mesh_bake.h),
 * so a preset can put wear on ridges and dirt in cavities
 * (shaders/node_mesh_curvature.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_mesh_curvature = {
    .name = "mesh_curvature",
    .shader = "node_mesh_curvature.glsl",
    .description = "The model's baked mean curvature H (1/mm, > 0 convex) as "
                   "0.5 + 0.5 clamp(H radius_mm, -1, 1): above 0.5 convex (ridges, the nose), "
                   "below 0.5 cavities (creases). Without a model: 0.5 (flat)",
    .params = {
        {"radius_mm", SF_PARAM_NUMBER, 0.1f, 1000, {10}, NULL,
         "A sphere of this radius in mm or smaller reads 1 from outside, 0 from inside"},
    },
    .mesh_map = SF_NODE_MESH_CURVATURE,
};
