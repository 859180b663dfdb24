/* mesh_ao: the model's baked ambient occlusion (include/skinforge/sf_mesh_bake.h),
 * so a preset can darken creases (shaders/node_mesh_ao.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_mesh_ao = {
    .name = "mesh_ao",
    .shader = "node_mesh_ao.glsl",
    .description = "The model's baked ambient occlusion (the cosine-weighted open fraction "
                   "of the hemisphere within the bake's AO distance) raised to power: 1 open, "
                   "0 closed. Without a model: 1",
    .params = {
        {"power", SF_PARAM_NUMBER, 0.1f, 10, {1}, NULL,
         "Contrast: AO to this power; 1 = as baked, above 1 darkens creases more"},
    },
    .mesh_map = SF_NODE_MESH_AO,
};
