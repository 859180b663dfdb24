/* voronoi: flat per-cell values (scales, scutes, patches of pigment). */
#include "sf_node.h"

#include <stddef.h>

static const char *const mode_choices[] = {"colour", "height", NULL};

const sf_node_type sf_node_voronoi = {
    .name = "voronoi",
    .shader = "node_voronoi.glsl",
    .description = "Tileable Voronoi cells, each a random colour or height, edges optionally darkened.",
    .params = {
        {.name = "cells", .kind = SF_PARAM_INTEGER, .min = 1.0f, .max = 256.0f,
         .default_value = {12.0f},
         .description = "Cells per UV side"},
        {.name = "jitter", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.8f},
         .description = "How irregular the cells are (0: a square grid)"},
        {.name = "mode", .kind = SF_PARAM_CHOICE, .default_value = {0.0f},
         .choices = mode_choices,
         .description = "colour: between colour_a and colour_b; height: grey in [height_min, height_max]"},
        {.name = "colour_a", .kind = SF_PARAM_COLOUR, .min = 0.0f, .max = 1.0f,
         .default_value = {0.35f, 0.4f, 0.25f},
         .description = "One end of the per-cell colours (sRGB)"},
        {.name = "colour_b", .kind = SF_PARAM_COLOUR, .min = 0.0f, .max = 1.0f,
         .default_value = {0.6f, 0.6f, 0.4f},
         .description = "The other end of the per-cell colours (sRGB)"},
        {.name = "height_min", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {0.5f},
         .description = "Lowest per-cell height"},
        {.name = "height_max", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 1.0f,
         .default_value = {1.0f},
         .description = "Highest per-cell height"},
        {.name = "edge_width", .kind = SF_PARAM_NUMBER, .min = 0.0f, .max = 0.5f,
         .default_value = {0.05f},
         .description = "Width, in cells, over which values darken to 0 at cell edges (0: none)"},
    },
};
