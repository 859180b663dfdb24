/* worley: cellular distance noise (pores, cell walls, cracked skin). */
#include "sf_node.h"

#include <stddef.h>

static const char *const mode_choices[] = {"f1", "f2", "f2_minus_f1", NULL};

const sf_node_type sf_node_worley = {
    .name = "worley",
    .shader = "node_worley.glsl",
    .description = "Tileable Worley noise: distance to the nearest feature points, in cells.",
    .params = {
        {.name = "cells", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 256.0f,
         .default_value = {8.0f},
         .description = "Cells (one feature point each) per UV side"},
        {.name = "jitter", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {1.0f},
         .description = "How far points stray from cell centres (0: a regular grid)"},
        {.name = "mode", .kind = SF_PARAM_CHOICE, .default_value = {0.0f},
         .choices = mode_choices,
         .description = "f1: nearest distance; f2: second nearest; f2_minus_f1: cell borders"},
    },
};
