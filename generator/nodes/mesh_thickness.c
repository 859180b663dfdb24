/* mesh_thickness: the model's baked thickness along the inward normal
 * (include/skinforge/sf_mesh_bake.h), so a preset can redden thin parts
 * (shaders/node_mesh_thickness.glsl). */
#include "sf_node.h"

#include <stddef.h>

const sf_node_type sf_node_mesh_thickness = {
    .name = "mesh_thickness",
    .shader = "node_mesh_thickness.glsl",
    .description = "The model's baked thickness along the inward normal, as "
                   "clamp(thickness / range_mm, 0, 1): 0 thin, 1 at range_mm and thicker. "
                   "Without a model: 1 (thick)",
    .params = {
        {"range_mm", SF_PARAM_NUMBER, 0.1f, 1000, {20}, NULL,
         "Thickness in mm that reads 1 (an ear is a few mm through, a cheek tens)"},
    },
    .mesh_map = SF_NODE_MESH_THICKNESS,
};
