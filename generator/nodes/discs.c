/* discs: scattered round features (suckers, spots, freckles, warts). */
#include "sf_node.h"

#include <stddef.h>

static const char *const shape_choices[] = {"flat", "dome", "ring", NULL};

const sf_node_type sf_node_discs = {
    .name = "discs",
    .shader = "node_discs.glsl",
    .description = "Tileable scattered discs, at most one per cell of a grid: a grey mask or height.",
    .params = {
        {.name = "cells", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 256.0f,
         .default_value = {16.0f},
         .description = "Grid cells per UV side; density = cells^2 * probability discs per UV"},
        {.name = "radius", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.3f},
         .description = "Disc radius as a fraction of a cell"},
        {.name = "radius_jitter", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.3f},
         .description = "Random shrink of each disc's radius (0: all the same size)"},
        {.name = "probability", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.7f},
         .description = "Fraction of cells that get a disc"},
        {.name = "softness", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.2f},
         .description = "Width of the soft edge as a fraction of the radius (0: hard)"},
        {.name = "shape", .kind = SF_PARAM_CHOICE, .default_value = {0.0f},
         .choices = shape_choices,
         .description = "flat: a mask; dome: a hemisphere; ring: a raised rim round a cup (sucker)"},
    },
};
